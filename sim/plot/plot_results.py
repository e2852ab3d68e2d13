#!/usr/bin/env python3
"""Figures of `lmsim experiment ... --out DIR` (and `lmsim tune --out DIR`).

Reads DIR/results.json and writes into DIR whichever of these its sections allow:
  error_time.png          lateral error over the first 10 s of the two-curves track, PID vs
                          on-off, RMSE in the legend (the paper's Fig.)
  error_speed.png         tracking error and speed against base PWM (Table V)
  detection_distance.png  detection against distance (Table VI)
  paths_paper_track.png   the robot's path on the paper track, coloured by state
  paths_encounter.png     the obstacle encounter, per configuration
  paths_lineloss.png      the hairpin line loss, per configuration
  power.png               duty per operating mode (Table VIII)
  tune.png                Ziegler-Nichols sweep: period and amplitude against Kp
  robustness.png          completion and tracking error against base PWM, nominal robot and the
                          joint envelope, on the paper track with its box and on curves15

Part of lmsim (GPL-3). Needs python3-matplotlib (Debian).
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Patch, Polygon  # noqa: E402

from lm_plot_style import STATE_COLOURS  # noqa: E402
CONFIG_COLOURS = ["#1565c0", "#c62828", "#2e7d32", "#6a1b9a", "#ef6c00"]
PAPER_COLOUR = "#555555"

# The paper's Fig. (coordinates as printed in its TikZ source).
PAPER_FIG_PID = [(0, 0.2), (1, 0.5), (2, -0.3), (3, 0.6), (4, 0.1), (5, -0.2), (6, 0.4), (7, -0.1), (8, 0.2),
                 (9, 0.0), (10, 0.1)]
PAPER_FIG_ONOFF = [(0, 0.5), (1, 1.8), (2, -2.2), (3, 2.5), (4, -1.8), (5, 2.1), (6, -1.9), (7, 1.5), (8, -2.0),
                   (9, 1.8), (10, -1.6)]
PAPER_SPEED = [(100, 0.25, 0.80, 0.27), (125, 0.32, 0.96, 0.30), (150, 0.40, 1.18, 0.34), (175, 0.47, 1.52, 0.41),
               (200, 0.55, 1.89, 0.49)]
PAPER_DETECTION = [(10, 99.2), (20, 98.5), (30, 95.7), (40, 89.6)]
PAPER_DUTY = [60, 25, 8, 5, 2]


def colour(i):
    return CONFIG_COLOURS[i % len(CONFIG_COLOURS)]


def save(fig, out_dir, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, name), dpi=110)
    plt.close(fig)


def error_time(res, out_dir):
    configs = [c for c, v in res.get("tracking", {}).items() if "figure" in v and "trace" in v["figure"].get("pid", {})]
    if not configs:
        return
    fig, axes = plt.subplots(len(configs), 1, figsize=(8, 3.2 * len(configs)), squeeze=False)
    for ax, c in zip(axes[:, 0], configs):
        fg = res["tracking"][c]["figure"]
        for key, style, label in (("pid", "-", "PID"), ("onoff", "--", "on-off")):
            g = fg.get(key, {})
            if "trace" not in g:
                continue
            tr = g["trace"]
            col = "#1565c0" if key == "pid" else "#c62828"
            # Following (the error the RMSE counts) in colour; anything else (SEARCH...) thin grey.
            t, e, st = tr["t_s"], tr["lateral_cm"], tr["state"]
            first = True
            start = 0
            for i in range(1, len(t) + 1):
                follow = st[start] in ("FOLLOW", "DETECT")
                if i < len(t) and (st[i] in ("FOLLOW", "DETECT")) == follow and t[i] <= 10:
                    continue
                seg_t, seg_e = t[start:i + 1], e[start:i + 1]
                if follow:
                    ax.plot(seg_t, seg_e, style, linewidth=1.2, color=col,
                            label=f"twin {label} (RMSE={g['trace_rmse_cm']:.2f} cm)" if first else None)
                    first = False
                else:
                    ax.plot(seg_t, seg_e, style, linewidth=0.6, color="#9e9e9e",
                            label=f"twin {label}, not following ({st[start]})" if st[start] != "IDLE" else None)
                start = i
                if i < len(t) and t[i] > 10:
                    break
        ax.plot(*zip(*PAPER_FIG_PID), ":", color="#90caf9", label="paper PID (RMSE=0.32)")
        ax.plot(*zip(*PAPER_FIG_ONOFF), ":", color="#ef9a9a", label="paper on-off (RMSE=1.84)")
        ax.set_xlim(0, 10)
        ax.set_xlabel("time since go (s)")
        ax.set_ylabel("lateral error (cm)")
        ax.set_title(f"{c}: two 90 degree curves (R 30 cm), base PWM 150")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    save(fig, out_dir, "error_time.png")


def error_speed(res, out_dir):
    speed = res.get("speed")
    if not speed:
        return
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    a.errorbar([p[0] for p in PAPER_SPEED], [p[2] for p in PAPER_SPEED], yerr=[p[3] for p in PAPER_SPEED],
               color=PAPER_COLOUR, marker="s", capsize=3, label="paper")
    b.plot([p[0] for p in PAPER_SPEED], [p[1] for p in PAPER_SPEED], color=PAPER_COLOUR, marker="s", label="paper")
    for i, (c, rows) in enumerate(speed.items()):
        pwm = [r["pwm"] for r in rows if r["error_cm"].get("n", 0) > 0]
        mean = [r["error_cm"]["mean"] for r in rows if r["error_cm"].get("n", 0) > 0]
        sd = [r["error_cm"]["sd"] for r in rows if r["error_cm"].get("n", 0) > 0]
        a.errorbar(pwm, mean, yerr=sd, color=colour(i), marker="o", capsize=3, label=f"twin {c}")
        for r in rows:
            a.annotate(f"{100 * r['completion']:.0f}%", (r["pwm"], r["error_cm"].get("mean", 0)),
                       textcoords="offset points", xytext=(4, 6), fontsize=6, color=colour(i))
        st = [(r["pwm"], r["straight_speed_m_s"]["mean"]) for r in rows if r["straight_speed_m_s"].get("n", 0) > 0]
        if st:
            b.plot(*zip(*st), color=colour(i), marker="o", label=f"twin {c}, 5 m straight")
        co = [(r["pwm"], r["course_speed_m_s"]["mean"]) for r in rows if r["course_speed_m_s"].get("n", 0) > 0]
        b.plot(*zip(*co), color=colour(i), marker="x", linestyle="--", label=f"twin {c}, whole course")
    a.set_xlabel("base PWM")
    a.set_ylabel("mean |lateral error| per trial (cm), +- SD")
    a.set_title("error vs speed (labels: completed %)")
    a.set_yscale("log")
    a.grid(True, alpha=0.3)
    a.legend(fontsize=7)
    b.set_xlabel("base PWM")
    b.set_ylabel("speed (m/s)")
    b.set_title("speed vs base PWM")
    b.grid(True, alpha=0.3)
    b.legend(fontsize=7)
    save(fig, out_dir, "error_speed.png")


def detection_distance(res, out_dir):
    obs = res.get("obstacle")
    if not obs:
        return
    fig, ax = plt.subplots(figsize=(6.5, 4))
    ax.plot(*zip(*PAPER_DETECTION), color=PAPER_COLOUR, marker="s", label="paper: detection")
    for i, (c, v) in enumerate(obs.items()):
        rows = v["rows"]
        d = [r["distance_cm"] for r in rows]
        ax.plot(d, [r["detection_pct"] for r in rows], color=colour(i), marker="o",
                label=f"twin {c}: pings ranged correctly")
        ax.plot(d, [r["recognized_pct"] for r in rows], color=colour(i), marker="x", linestyle="--",
                label=f"twin {c}: FSM entered DETECT")
    ax.set_xlabel("distance to the box (cm)")
    ax.set_ylabel("%")
    ax.set_ylim(-5, 105)
    ax.set_xticks([10, 20, 30, 40])
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="center left")
    ax.set_title("obstacle detection vs distance (held robot, 2 s each)")
    save(fig, out_dir, "detection_distance.png")


def bounds(pic, margin_m=0.15):
    xs = [x / 100 for x in pic["x_cm"]] + [p[0] / 100 for b in pic["track"]["obstacles"] for p in b]
    ys = [y / 100 for y in pic["y_cm"]] + [p[1] / 100 for b in pic["track"]["obstacles"] for p in b]
    return (min(xs) - margin_m, max(xs) + margin_m, min(ys) - margin_m, max(ys) + margin_m)


def draw_path(ax, pic, zoom=None):
    tr = pic["track"]
    line = tr["line"]
    ax.plot([p[0] / 100 for p in line], [p[1] / 100 for p in line], color="black", linewidth=2.5,
            solid_capstyle="round", zorder=1)
    for box in tr["obstacles"]:
        ax.add_patch(Polygon([(p[0] / 100, p[1] / 100) for p in box], closed=True, facecolor="#b0bec5",
                             edgecolor="#37474f", zorder=2))
    xs, ys, st = pic["x_cm"], pic["y_cm"], pic["state"]
    seen = set()
    start = 0
    for i in range(1, len(st) + 1):
        if i == len(st) or st[i] != st[start]:
            ax.plot([x / 100 for x in xs[start:i + 1]], [y / 100 for y in ys[start:i + 1]],
                    color=STATE_COLOURS.get(st[start], "blue"), linewidth=1.3, zorder=3)
            seen.add(st[start])
            start = i
    if xs:
        ax.plot(xs[0] / 100, ys[0] / 100, "o", color="black", markersize=4, zorder=4)
    if zoom and pic["x_cm"]:
        x0, x1, y0, y1 = bounds(pic)
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    return seen


def paths(res, out_dir, variant, name, zoom=None, vertical=False):
    pics = [(k.split("/")[0], v) for k, v in res.get("pictures", {}).items() if k.endswith("/" + variant)]
    if not pics:
        return
    if vertical:
        fig, axes = plt.subplots(len(pics), 1, figsize=(9, 2.6 * len(pics) + 0.6), squeeze=False)
        axes = axes[:, 0]
    else:
        fig, axes = plt.subplots(1, len(pics), figsize=(5 * len(pics), 5), squeeze=False)
        axes = axes[0]
    seen = set()
    for ax, (c, pic) in zip(axes, pics):
        seen |= draw_path(ax, pic, zoom)
        ax.set_title(f"{c}: {pic['end_reason']}", fontsize=8)
    handles = [Patch(color=STATE_COLOURS[s], label=s) for s in STATE_COLOURS if s in seen]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.savefig(os.path.join(out_dir, name), dpi=110)
    plt.close(fig)


def power(res, out_dir):
    pw = res.get("power")
    if not pw:
        return
    modes = ["straight", "curves", "avoidance", "search", "idle"]
    fig, ax = plt.subplots(figsize=(7, 3.8))
    n = len(pw) + 1
    w = 0.8 / n
    ax.bar([i - 0.4 + w / 2 for i in range(5)], PAPER_DUTY, w, color=PAPER_COLOUR, label="paper (412 mA)")
    for k, (c, v) in enumerate(pw.items()):
        ax.bar([i - 0.4 + w / 2 + (k + 1) * w for i in range(5)], [m["duty_pct"] for m in v["modes"]], w,
               color=colour(k), label=f"twin {c} ({v['weighted_ma']:.0f} mA)")
    ax.set_xticks(range(5))
    ax.set_xticklabels(modes)
    ax.set_ylabel("duty (%)")
    ax.set_title("time per operating mode on the paper track")
    ax.legend(fontsize=7)
    ax.grid(True, axis="y", alpha=0.3)
    save(fig, out_dir, "power.png")


def tune(res, out_dir):
    t = res.get("tune")
    if not t:
        return
    pts = t["points"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    marks = {"sustained": ("o", "#2e7d32"), "lost the line": ("x", "#c62828")}
    for p in pts:
        m, c = marks.get(p["verdict"], ("^", "#ef6c00"))
        if p["on_line"] > 0:
            a.plot(p["kp"], p["period_s"], m, color=c)
            b.plot(p["kp"], p["amplitude_cm"], m, color=c)
        else:
            a.plot(p["kp"], 0, m, color=c)
            b.plot(p["kp"], 0, m, color=c)
    a.axhline(t["paper"]["tu_s"], color=PAPER_COLOUR, linestyle=":", label="paper T_u = 0.4 s")
    a.axvline(t["paper"]["ku"], color=PAPER_COLOUR, linestyle="--", label="paper K_u = 8.5")
    if t["found"]:
        a.axvline(t["ku_first"], color="#1565c0", linestyle="--", label=f"twin first sustained Kp {t['ku_first']:g}")
        if t["ku_edge"] != t["ku_first"]:
            a.axvline(t["ku_edge"], color="#6a1b9a", linestyle="--", label=f"twin stability edge Kp {t['ku_edge']:g}")
    for ax in (a, b):
        ax.set_xscale("log")
        ax.set_xlabel("Kp (PWM per unit error)")
        ax.grid(True, alpha=0.3)
    a.set_ylabel("oscillation period (s)")
    b.set_ylabel("amplitude, half peak-to-peak (cm)")
    a.set_title("Ki = Kd = 0: period (x = lost the line, ^ = not sustained)")
    b.set_title("amplitude")
    a.legend(fontsize=7)
    save(fig, out_dir, "tune.png")


def robustness(res, out_dir):
    rob = res.get("robustness", {})
    if not rob:
        return
    configs = list(rob)
    fig, axes = plt.subplots(len(configs), 2, figsize=(10, 3.6 * len(configs)), squeeze=False)
    for row, c in zip(axes, configs):
        r = rob[c]
        a, b = row
        for i, track in enumerate(r["tracks"]):
            for kind, style, marker, label in (("nominal", "-", "o", "nominal"), ("joint", "--", "^", "joint envelope")):
                cells = [x for x in r[kind] if x["track"] == track and x["trials"] > 0]
                if not cells:
                    continue
                pwm = [x["pwm"] for x in cells]
                done = [100.0 * x["completed"] / x["trials"] for x in cells]
                a.plot(pwm, done, style, marker=marker, color=colour(i), label=f"{label}, {track}")
                err = [(x["pwm"], x["error_cm"]["mean"]) for x in cells if x["error_cm"]["n"] > 0]
                if err:
                    b.plot([p for p, _ in err], [e for _, e in err], style, marker=marker, color=colour(i),
                           label=f"{label}, {track}")
        b.plot([p for p, *_ in PAPER_SPEED], [e for _, _, e, _ in PAPER_SPEED], ":", marker="s", color=PAPER_COLOUR,
               label="paper Table V")
        a.set_ylim(-5, 105)
        a.set_ylabel("completed (%)")
        b.set_ylabel("mean |lateral error| (cm)")
        a.set_title(f"{c}: completion ({r['nominal_n']} nominal, {r['joint_n']} envelope robots)")
        b.set_title(f"{c}: tracking error")
        for ax in (a, b):
            ax.set_xlabel("base PWM")
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=7)
    save(fig, out_dir, "robustness.png")


def main(out_dir):
    with open(os.path.join(out_dir, "results.json")) as f:
        res = json.load(f)
    error_time(res, out_dir)
    error_speed(res, out_dir)
    detection_distance(res, out_dir)
    paths(res, out_dir, "paper-track", "paths_paper_track.png")
    paths(res, out_dir, "encounter", "paths_encounter.png", zoom=True, vertical=True)
    paths(res, out_dir, "lineloss", "paths_lineloss.png", zoom=True)
    power(res, out_dir)
    tune(res, out_dir)
    robustness(res, out_dir)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_results.py DIR")
    main(sys.argv[1])
