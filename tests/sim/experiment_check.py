#!/usr/bin/env python3
"""Runs `lmsim experiment all --quick --out DIR` and checks the results.

  experiment_check.py LMSIM DIR

Shape: every section of results.json is there with the groups it should have;
every rate is within 0..100 % (or 0..1); the report DIR.md and its figures were
written. Sanity, on the default (tuned) configuration: PID's mean tracking error
is below on-off's, most tracking trials complete, the FSM recognises a box at
10 cm at least as often as one at 40 cm and ranges it at least as well (within
the model's dropout noise), the reaction takes at least a tick and at most
100 ms, the detect-to-avoid time includes the 300 ms stop, and the duty
of the operating modes adds up to 100 %. Exit 0 when all hold.
"""
import json
import os
import subprocess
import sys
import time

failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def within(v, lo, hi):
    return v is not None and lo <= v <= hi


def main(lmsim, out_dir):
    t0 = time.time()
    run = subprocess.run([lmsim, "experiment", "all", "--quick", "--quiet", "--out", out_dir],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.time() - t0
    print(run.stdout[-3000:])
    check(run.returncode == 0, f"lmsim exited {run.returncode}")
    with open(os.path.join(out_dir, "results.json")) as f:
        r = json.load(f)
    print(f"wall time {wall:.0f} s, {r['meta']['cpu_time_s']:.0f} s CPU")
    check(r["meta"]["run"]["trials_failed"] == 0, "every trial ran")
    if r["meta"]["run"]["trials_failed"]:
        print("\n".join(r["meta"]["run"]["failures"]))
        return 1
    for section in ("tracking", "speed", "obstacle", "fsm", "power", "ablation", "tune", "pictures", "paper_checks"):
        check(section in r, f"section {section}")
    for c in ("paper", "tuned"):
        for section in ("tracking", "speed", "obstacle", "fsm", "power"):
            check(c in r.get(section, {}), f"{section}/{c}")

    # rates
    for c, t in r["tracking"].items():
        for ctl in ("pid", "onoff"):
            check(within(t[ctl]["completion"], 0, 1), f"tracking {c} {ctl} completion in [0, 1]")
    for c, rows in r["speed"].items():
        check([row["pwm"] for row in rows] == [100, 125, 150, 175, 200], f"speed {c}: five PWMs")
        for row in rows:
            check(within(row["completion"], 0, 1), f"speed {c} {row['pwm']} completion in [0, 1]")
    for c, o in r["obstacle"].items():
        check([row["distance_cm"] for row in o["rows"]] == [10, 20, 30, 40], f"obstacle {c}: four distances")
        for row in o["rows"]:
            for k in ("detection_pct", "debounced_pct", "recognized_pct", "braked_pct"):
                check(within(row[k], 0, 100), f"obstacle {c} {row['distance_cm']} cm {k} in [0, 100]")
        check(within(o["false_positives"]["false_positive_pct"], 0, 100), f"obstacle {c} false positives in [0, 100]")
    for c, f in r["fsm"].items():
        for k in ("detect_to_avoid", "avoid_completion", "reacquisition", "recovery"):
            check(within(f[k]["success_pct"], 0, 100), f"fsm {c} {k} success in [0, 100]")
    for c, p in r["power"].items():
        check(abs(sum(m["duty_pct"] for m in p["modes"]) - 100) < 0.01, f"power {c}: duty adds up to 100 %")
        check(within(p["weighted_ma"], 85, 520), f"power {c}: weighted current within the modes' currents")

    # sanity on the default
    t = r["tracking"]["tuned"]
    pid, onoff = t["pid"]["error_cm"].get("mean", 1e9), t["onoff"]["error_cm"].get("mean", -1)
    check(pid < onoff, f"tuned: PID beats on-off ({pid:.2f} < {onoff:.2f} cm)")
    check(t["pid"]["completion"] >= 0.75, f"tuned: PID completes most tracking trials ({t['pid']['completion']:.2f})")
    check(r["tracking"]["paper"]["pid"]["completion"] <= t["pid"]["completion"], "paper completes no more than tuned")
    rows = r["obstacle"]["tuned"]["rows"]
    check(rows[0]["recognized_pct"] >= rows[3]["recognized_pct"],
          f"tuned: DETECT at 10 cm >= at 40 cm ({rows[0]['recognized_pct']:.0f} >= {rows[3]['recognized_pct']:.0f} %)")
    check(rows[0]["detection_pct"] >= rows[3]["detection_pct"] - 3,
          f"tuned: ranging at 10 cm >= at 40 cm within 3 points ({rows[0]['detection_pct']:.1f}, {rows[3]['detection_pct']:.1f} %)")
    check(all(row["detection_pct"] >= 90 for row in rows), "tuned: >= 90 % of pings range the box at every distance")
    react = rows[0]["reaction_ms"]
    # tuned: detect 1 + confirm 1 at a 30 ms ping: the brake a ping or so after the first near
    # reading, no sooner than one 20 ms tick, within the 100 ms of issue 13.
    check(react.get("n", 0) > 0 and 15 <= react["mean"] <= 100,
          f"tuned: reaction within one tick .. 100 ms ({react.get('mean', -1):.1f} ms)")
    f = r["fsm"]["tuned"]
    check(f["reached"] >= 1, "tuned: the robot reaches the box")
    d2a = f["detect_to_avoid"]["s"]
    check(d2a.get("n", 0) > 0 and within(d2a["mean"], 0.3, 0.5),
          f"tuned: detect to avoid includes the 300 ms stop ({d2a.get('mean', -1):.2f} s)")
    sp = r["speed"]["tuned"]
    check(sp[0]["error_cm"].get("mean", 1e9) < sp[4]["error_cm"].get("mean", -1), "tuned: error at PWM 100 < at PWM 200")
    check(len(r["tune"]["points"]) > 0 and len(r["tune"]["gains"]) >= 3, "tune: a sweep and gain sets")

    # files
    md = out_dir.rstrip("/") + ".md"
    check(os.path.exists(md), f"{md} written")
    if os.path.exists(md):
        with open(md) as fh:
            text = fh.read()
        for h in ("Table IV", "Table V", "Table VI", "Table VII", "Table VIII", "Closing note"):
            check(h in text, f"report has {h}")
    try:
        import matplotlib  # noqa: F401
        for png in ("error_time.png", "error_speed.png", "detection_distance.png", "paths_encounter.png", "tune.png"):
            check(os.path.exists(os.path.join(out_dir, png)), f"figure {png}")
    except ImportError:
        print("matplotlib missing: figures not checked")
    if failures:
        print(f"{len(failures)} checks failed")
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
