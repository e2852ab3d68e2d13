#!/bin/bash
# flash_test.sh LMSIM SOURCE_DIR AVR_BIN_DIR
# `make flash` end to end against a simulated Nano (lmsim board, docs/flashing.md):
#  1. `make flash PORT=<board>` writes and verifies linemaster.hex through Optiboot;
#  2. the flashed firmware boots and answers `status` on the same port;
#  3. flashing again over the running firmware works;
#  4. verifying against a different hex fails with avrdude's non-zero status;
#  5. the flash lmsim dumps at exit holds linemaster.hex byte for byte.
# Exit 77 (ctest: skipped) when avrdude is not installed. Every avrdude runs
# under `timeout`: it can hang if the other end of the pty dies.
set -u
lmsim=$1 src=$2 bin=$3
hex=$bin/linemaster.hex boot=$bin/optiboot_atmega328.hex

if ! command -v avrdude >/dev/null 2>&1; then
  echo "SKIP: avrdude is not installed (apt-get install avrdude, or toolchain/install-deps.sh)"
  exit 77
fi
for f in "$lmsim" "$hex" "$boot"; do
  [ -e "$f" ] || { echo "FAIL: $f missing (build both trees: make avr host)"; exit 1; }
done

tmp=$(mktemp -d)
port=$tmp/nano  # unique per run: parallel runs never share a link
board_pid=
cleanup() {
  exec 3>&- 2>/dev/null
  [ -n "$board_pid" ] && kill "$board_pid" 2>/dev/null && wait "$board_pid" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; echo "--- lmsim board:"; cat "$tmp/board.err"; exit 1; }
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }

"$lmsim" board --bootloader "$boot" --link "$port" --dump-flash "$tmp/flash.hex" --exit-after-s 600 \
  >"$tmp/board.out" 2>"$tmp/board.err" &
board_pid=$!
for _ in $(seq 100); do [ -L "$port" ] && break; sleep 0.1; done
[ -L "$port" ] || fail "lmsim board made no link at $port"
echo "board: $(head -1 "$tmp/board.out") (link $port)"

# The user's command, in a clean make environment (no MAKEFLAGS from `make test`).
flash() {
  local t0 rc
  t0=$(now)
  env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL timeout 120 make -C "$src" --no-print-directory flash PORT="$port" \
    >"$tmp/flash.log" 2>&1
  rc=$?
  echo "$1: make flash exit $rc after $(since "$t0") s; avrdude:" \
    "$(grep -E '^(Writing|Reading) \|' "$tmp/flash.log" | sed 's/|[ #]*|//' | tr -s ' ' | paste -sd ';')"
  [ $rc -eq 0 ] || { cat "$tmp/flash.log"; fail "$1: make flash exited $rc"; }
  grep -q "bytes of flash verified" "$tmp/flash.log" || { cat "$tmp/flash.log"; fail "$1: avrdude did not verify"; }
}

# Opening the port resets the board: Optiboot waits ~1.4 s, then the firmware boots.
expect_status() {
  local line booted=
  exec 3<>"$port" || fail "$1: cannot open $port"
  while IFS= read -r -t 10 line <&3; do
    case $line in "# eeprom"*) booted=1; break ;; esac
  done
  [ -n "$booted" ] || fail "$1: the firmware printed no boot lines within 10 s of opening the port"
  printf 'status\n' >&3
  local reply=
  while IFS= read -r -t 5 line <&3; do
    case $line in OK* | ERR*) reply=$line; break ;; esac  # skip anything else the firmware prints
  done
  exec 3>&-
  case $reply in "OK state="*) echo "$1: status -> $reply" ;; *) fail "$1: 'status' got '$reply'" ;; esac
}

flash "first flash (blank application)"
expect_status "after the first flash"
flash "second flash (over the running firmware)"
expect_status "after the second flash"

# A 4-byte image that differs from the firmware's first bytes (its reset vector).
printf ':0400000001020304F2\n:00000001FF\n' >"$tmp/other.hex"
timeout 60 avrdude -p m328p -c arduino -P "$port" -b 115200 -D -U "flash:v:$tmp/other.hex:i" >"$tmp/verify.log" 2>&1
rc=$?
[ $rc -ne 124 ] || fail "avrdude verify against other.hex timed out"
[ $rc -ne 0 ] || { cat "$tmp/verify.log"; fail "verify against a different hex exited 0"; }
grep -qi "mismatch" "$tmp/verify.log" || { cat "$tmp/verify.log"; fail "verify failed, but not on a mismatch"; }
echo "verify against other.hex: exit $rc ($(grep -i -m1 mismatch "$tmp/verify.log" | sed 's/^avrdude[^:]*: //'))"

kill -TERM "$board_pid"
wait "$board_pid"
rc=$?
board_pid=
[ $rc -eq 0 ] || fail "lmsim board exited $rc"
[ ! -e "$port" ] || fail "lmsim board left its link behind"
avr-objcopy -I ihex -O binary "$hex" "$tmp/app.bin" &&
  avr-objcopy -I ihex -O binary --gap-fill 0xff "$tmp/flash.hex" "$tmp/flash.bin" || fail "avr-objcopy failed"
cmp -n "$(stat -c %s "$tmp/app.bin")" "$tmp/app.bin" "$tmp/flash.bin" || fail "dumped flash differs from $hex"
echo "dumped flash holds linemaster.hex ($(stat -c %s "$tmp/app.bin") bytes)"
echo "--- lmsim board:"
cat "$tmp/board.err"
echo PASS
