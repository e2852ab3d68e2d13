#!/usr/bin/env python3
"""lmsim faults --quick --json: the shape of every cell, and no unsafe cell
in the tuned configuration (the paper's are reported, not required to pass)."""
import json
import subprocess
import sys

OUTCOMES = {"completed", "stopped", "unsafe"}
KEYS = {"unit", "mode", "during", "outcome", "detected_ms", "stopped_ms", "message"}


def main():
    lmsim = sys.argv[1]
    out = subprocess.run([lmsim, "faults", "--quick", "--json", "--jobs", "2"], check=True, capture_output=True,
                         text=True, timeout=300).stdout
    m = json.loads(out)
    errors = []
    if set(m) != {"tuned", "paper"}:
        errors.append(f"configurations {sorted(m)}, expected tuned and paper")
    for config, cells in m.items():
        if not cells:
            errors.append(f"{config}: no cells")
        for c in cells:
            missing = KEYS - set(c)
            if missing:
                errors.append(f"{config}: cell {c} lacks {sorted(missing)}")
                continue
            if c["outcome"] not in OUTCOMES or c["during"] not in ("FOLLOW", "AVOID"):
                errors.append(f"{config}: bad outcome or phase in {c}")
            for k in ("detected_ms", "stopped_ms"):
                if c[k] is not None and (not isinstance(c[k], (int, float)) or c[k] < 0):
                    errors.append(f"{config}: {k} {c[k]!r} in {c}")
            if c["outcome"] == "stopped" and (c["stopped_ms"] is None or not c["message"].startswith("#")):
                errors.append(f"{config}: a stopped cell needs stopped_ms and the firmware's line: {c}")
            if config == "tuned" and c["outcome"] == "unsafe":
                errors.append(f"tuned: unsafe cell {c['unit']} {c['mode']} {c['during']}: {c['message']}")
    for e in errors:
        print(e)
    print(f"{sum(len(c) for c in m.values())} cells, {len(errors)} problems")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
