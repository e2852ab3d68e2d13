#!/bin/sh
# run.sh FUZZ_DIR SECONDS [NAME...]: runs each libFuzzer harness built in
# FUZZ_DIR (all of FUZZ_DIR/fuzzers.txt when no NAME is given) for SECONDS:
# first every input of its corpus (tests/fuzz/corpus/NAME, its seed folders,
# and what earlier runs kept in FUZZ_DIR/corpus/NAME), then new ones.
# A crash, leak, undefined behaviour or an input taking over a second stops
# the harness, leaves the input in FUZZ_DIR/artifacts/ and makes the exit
# status 1. Prints executions and their rate per harness.
set -u
dir=$1 seconds=$2
shift 2
top=$(cd "$(dirname "$0")/../.." && pwd)
list="$dir/fuzzers.txt"
[ -f "$list" ] || { echo "run.sh: $list missing: build the fuzz tree first" >&2; exit 2; }
[ $# -gt 0 ] || set -- $(cut -d' ' -f1 "$list")
status=0
for name in "$@"; do
  seeds=$(grep "^$name " "$list" | cut -d' ' -f2-)
  [ -n "$(grep "^$name\( \|$\)" "$list")" ] || { echo "run.sh: no harness $name in $list" >&2; exit 2; }
  mkdir -p "$dir/corpus/$name" "$dir/artifacts"
  folders="$dir/corpus/$name $top/tests/fuzz/corpus/$name"
  for s in $seeds; do folders="$folders $top/$s"; done
  log="$dir/artifacts/$name.log"
  # shellcheck disable=SC2086
  "$dir/bin/$name" -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="$dir/artifacts/$name-" $folders >"$log" 2>&1
  rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  kept=$(ls "$dir/corpus/$name" | wc -l)
  if [ "$rc" -ne 0 ]; then
    tail -n 40 "$log"
    echo "fuzz $name: FAILED (exit $rc) after ${runs:-?} executions; input in $dir/artifacts/" >&2
    status=1
  else
    echo "fuzz $name: ${runs:-?} executions in ${seconds} s (${rate:-?}/s), 0 crashes, 0 leaks, 0 timeouts; $kept new inputs kept"
  fi
done
exit $status
