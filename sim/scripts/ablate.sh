#!/bin/bash
# Ablation of the tuned configuration: each difference from the paper's
# configuration is put back to the paper's value, one at a time, and the twin
# is run on TRACKS with SEEDS randomized robots. Prints one line per variant:
#   variant track completed/runs mean_error_cm max_error_cm collisions
# The figures in docs/configurations.md come from this script.
#
#   sim/scripts/ablate.sh [LMSIM] [SEEDS] [JOBS]
set -euo pipefail
LMSIM=${1:-build/host/bin/lmsim}
SEEDS=${2:-6}
JOBS=${3:-$(nproc)}
TRACKS="paper curves15"

# name | firmware commands that put the paper's value back
VARIANTS=(
  "tuned|"
  "samples=1|set samples 1"
  "line_mode=binary|set line_mode binary"
  "steer=0|set steer 0"
  "paper_gains|set kp 4.8;set ki 22;set kd 0.18"
  "cond_int=0|set cond_int 0"
  "turn_slow=0|set turn_slow 0"
  "obstacle_mm=200|set obstacle_mm 200"
  "forgive=0|set forgive 0"
  "bypass=paper|set forward_ms 400;set return_ms 0;set pass_ms 0"
  "spiral=paper|set spiral0_mm 50;set spiral_mm 300"
  "search_ms=0|set search_ms 0"
  "paper|defaults paper"
)

run_one() {  # variant-index track seed
  local spec=${VARIANTS[$1]} track=$2 seed=$3
  local name=${spec%%|*} cmds=${spec#*|}
  local args=()
  if [ "$name" = paper ]; then args=(--config paper)
  elif [ -n "$cmds" ]; then IFS=';' read -ra list <<<"$cmds"; for c in "${list[@]}"; do args+=(--set "$c"); done; fi
  # One echo per run: a single write, so lines of parallel runs never interleave.
  local line
  line=$("$LMSIM" run --track "$track" --seed "$seed" --randomize --quiet --json --max-time-s 180 "${args[@]}" |
    python3 -c 'import json,sys; d=json.load(sys.stdin); e=d["tracking_error_cm"]; print(sys.argv[1], sys.argv[2], int(bool(d["completed"])), e["mean"], e["max"], d.get("collisions",0))' "$name" "$track")
  echo "$line"
}
export -f run_one; export LMSIM; export VARIANTS_STR=$(printf '%s\n' "${VARIANTS[@]}")

for i in "${!VARIANTS[@]}"; do for t in $TRACKS; do for s in $(seq 1 "$SEEDS"); do echo "$i $t $s"; done; done; done |
  xargs -P "$JOBS" -L 1 bash -c 'mapfile -t VARIANTS <<<"$VARIANTS_STR"; run_one "$@"' _ |
  awk '{k=$1" "$2; if(!(k in n)) order[++m]=k; n[k]++; c[k]+=$3; s[k]+=$4; if($5>mx[k]) mx[k]=$5; col[k]+=$6}
       END{for(i=1;i<=m;i++){k=order[i]; printf "%-18s %-9s %2d/%-2d %6.2f %6.2f %d\n", substr(k,1,index(k," ")-1), substr(k,index(k," ")+1), c[k], n[k], s[k]/n[k], mx[k], col[k]}}' | sort -s -k1,1
