#!/usr/bin/env python3
"""Pictures of one digital-twin run (lmsim run --out DIR).

  path.png   the track, the obstacles and the robot's path coloured by the
             firmware's state
  error.png  lateral error of the chassis centre over time, state bands behind

Reads DIR/path.csv, DIR/track_line.csv, DIR/obstacles.csv, DIR/summary.json.
Part of lmsim (GPL-3). Needs python3-matplotlib (Debian).
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon, Patch  # noqa: E402

from lm_plot_style import STATE_COLOURS  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(out_dir):
    path = read_csv(os.path.join(out_dir, "path.csv"))
    line = read_csv(os.path.join(out_dir, "track_line.csv"))
    obstacles = read_csv(os.path.join(out_dir, "obstacles.csv"))
    with open(os.path.join(out_dir, "summary.json")) as f:
        summary = json.load(f)
    err = summary["tracking_error_cm"]
    title = (f"{summary['track']} / {summary['config']}: "
             f"{'completed' if summary['completed'] else 'not completed'}, "
             f"error mean {err['mean']:.2f} cm, max {err['max']:.2f} cm")

    fig, ax = plt.subplots(figsize=(8, 8))
    ax.plot([float(p["x_cm"]) / 100 for p in line], [float(p["y_cm"]) / 100 for p in line],
            color="black", linewidth=3, solid_capstyle="round", zorder=1, label="line (2 cm tape)")
    for o in obstacles:
        pts = [(float(o[f"x{i}"]) / 100, float(o[f"y{i}"]) / 100) for i in range(4)]
        ax.add_patch(Polygon(pts, closed=True, facecolor="#b0bec5", edgecolor="#37474f", zorder=2))
    # the path, one colour per run of the same state
    run_x, run_y, run_state = [], [], None
    seen = set()

    def flush():
        if run_x and run_state:
            ax.plot(run_x, run_y, color=STATE_COLOURS.get(run_state, "blue"), linewidth=1.4, zorder=3)
            seen.add(run_state)

    for p in path:
        st = p["state"]
        x, y = float(p["x_cm"]) / 100, float(p["y_cm"]) / 100
        if st != run_state:
            flush()
            run_x, run_y = ([run_x[-1]] if run_x else []), ([run_y[-1]] if run_y else [])
            run_state = st
        run_x.append(x)
        run_y.append(y)
    flush()
    if path:
        ax.plot(float(path[0]["x_cm"]) / 100, float(path[0]["y_cm"]) / 100, "o", color="black", zorder=4)
    handles = [Patch(color=STATE_COLOURS[s], label=s) for s in STATE_COLOURS if s in seen]
    handles.append(Patch(color="black", label="line"))
    if obstacles:
        handles.append(Patch(color="#b0bec5", label="obstacle"))
    ax.legend(handles=handles, loc="best", fontsize=8)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, linewidth=0.3)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "path.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(10, 3.6))
    t = [float(p["t_s"]) for p in path]
    lat = [float(p["lateral_cm"]) for p in path]
    start = 0
    for i in range(1, len(path) + 1):
        if i == len(path) or path[i]["state"] != path[start]["state"]:
            ax.axvspan(t[start], t[i - 1], color=STATE_COLOURS.get(path[start]["state"], "white"), alpha=0.12,
                       linewidth=0)
            start = i
    ax.plot(t, lat, color="#1565c0", linewidth=0.8)
    ax.axhline(0, color="black", linewidth=0.5)
    # The scale is the line following's: AVOID, RECOVER and SEARCH leave the
    # line on purpose (the bypass goes ~30 cm aside); say how far, off scale.
    following = [abs(v) for v, p in zip(lat, path) if p["state"] in ("FOLLOW", "DETECT")]
    limit = max(6.0, 1.2 * max(following)) if following else 6.0
    ax.set_ylim(-limit, limit)
    away = [abs(v) for v, p in zip(lat, path) if p["state"] not in ("FOLLOW", "DETECT", "IDLE")]
    if away and max(away) > limit:
        ax.text(0.01, 0.04, f"off scale while avoiding or searching: up to {max(away):.0f} cm from the line",
                transform=ax.transAxes, fontsize=7, color="#555")
    ax.set_xlabel("simulated time [s]")
    ax.set_ylabel("lateral error [cm] (+ left)")
    ax.set_title("Lateral error of the chassis centre (240 Hz camera); bands: firmware state", fontsize=10,
                 loc="left")
    ax.legend(handles=[Patch(color=STATE_COLOURS[s], alpha=0.3, label=s) for s in STATE_COLOURS if s in seen],
              loc="lower right", bbox_to_anchor=(1.0, 1.0), fontsize=7, ncol=6, frameon=False)
    ax.grid(True, linewidth=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "error.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_run.py OUT_DIR")
    main(sys.argv[1])
