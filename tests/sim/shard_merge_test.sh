#!/bin/sh
# shard_merge_test.sh LMSIM PARALLEL DIR: one small experiment run whole
# (--shard 1/1 keeps its records) and in two shards side by side with GNU
# parallel; the shards' records together must equal the whole run's, and
# merging them with --from must give the whole run's results.
set -eu
lmsim=$1 parallel=$2 dir=$3
rm -rf "$dir"
mkdir -p "$dir"
exp="robustness --quick --trials 1 --quiet"
# shellcheck disable=SC2086
"$lmsim" experiment $exp --jobs 1 --shard 1/1 --out "$dir/whole" >/dev/null
# shellcheck disable=SC2086
"$parallel" --halt now,fail=1 "$lmsim" experiment $exp --jobs 1 --shard {}/2 --out "$dir/parts" ::: 1 2 >/dev/null
"$lmsim" experiment robustness --from "$dir/parts/part-1-of-2.json" --from "$dir/parts/part-2-of-2.json" --json \
  >"$dir/merged.json"
"$lmsim" experiment robustness --from "$dir/whole/part-1-of-1.json" --json >"$dir/whole.json"
python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
def load(p):
    with open(f"{d}/{p}") as f:
        return json.load(f)
def records(parts):
    out = {}
    for p in parts:
        for r in load(p)["records"]:
            rec = dict(r["record"])
            rec.pop("wall_time_s", None)  # the only field that depends on the machine
            assert r["index"] not in out, f"trial {r['index']} in two parts"
            out[r["index"]] = rec
    return out
whole = records(["whole/part-1-of-1.json"])
shards = records(["parts/part-1-of-2.json", "parts/part-2-of-2.json"])
assert len(whole) > 0
assert sorted(whole) == sorted(shards), f"trials {sorted(whole)} vs {sorted(shards)}"
for i in whole:
    assert whole[i] == shards[i], f"trial {i} differs"
a, b = load("whole.json"), load("merged.json")
for r in (a, b):
    r.pop("meta")
assert a == b, "merged results differ from the whole run's"
assert a["robustness"]["tuned"]["nominal"][0]["trials"] == 1
print(f"shard_merge_test: {len(whole)} trials, the two shards' records and results equal the whole run's")
PY
