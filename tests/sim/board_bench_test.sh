#!/bin/bash
# board_bench_test.sh LMSIM AVR_BIN_DIR
# `lmsim board` as a bench (issue 15), without avrdude:
#  1. --flash-file: a board started from linemaster.hex boots the firmware;
#  2. D8 reads released: `go` is not followed by `# button: stop`;
#  3. the IR inputs: --ir-mv puts the left sensor on the line's edge, so `go`
#     follows; `ir 700 700` (white floor) and `cal white` reads 143 counts;
#  4. stdin: `ir 0 0` (a pulled wire) makes `cal white` refuse; a bad stdin
#     line is reported with its number and changes nothing; `button down`
#     stops a run; `distance 10` makes the running robot see an obstacle;
#  5. the flash file is written back at exit.
set -u
lmsim=$1 bin=$2
hex=$bin/linemaster.hex boot=$bin/optiboot_atmega328.hex
tmp=$(mktemp -d)
port=$tmp/nano
board_pid=
cleanup() {
  exec 3>&- 4>&- 2>/dev/null
  [ -n "$board_pid" ] && kill "$board_pid" 2>/dev/null && wait "$board_pid" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; echo "--- serial:"; cat "$tmp/serial.log" 2>/dev/null; echo "--- lmsim board:"; cat "$tmp/board.err"; exit 1; }

cp "$hex" "$tmp/flash.hex"
mkfifo "$tmp/in"
"$lmsim" board --bootloader "$boot" --link "$port" --flash-file "$tmp/flash.hex" --exit-after-s 120 \
  --ir-mv 2300,700 <"$tmp/in" >"$tmp/board.out" 2>"$tmp/board.err" &
board_pid=$!
exec 4>"$tmp/in"  # the bench's stdin stays open
for _ in $(seq 100); do [ -L "$port" ] && break; sleep 0.1; done
[ -L "$port" ] || fail "lmsim board made no link at $port"

exec 3<>"$port" || fail "cannot open $port"
: >"$tmp/serial.log"
# read_until PATTERN SECONDS: serial lines into serial.log until one matches.
read_until() {
  local line end=$((SECONDS + $2))
  while [ $SECONDS -le $end ]; do
    IFS= read -r -t 1 line <&3 || continue
    line=${line%$'\r'}
    echo "$line" >>"$tmp/serial.log"
    case $line in $1) return 0 ;; esac
  done
  return 1
}
say() { printf '%s\r\n' "$1" >&3; }

read_until "# eeprom*" 15 || fail "the firmware from --flash-file did not boot"
say "go"
read_until "OK go*" 5 || fail "no reply to go"
sleep 1
say "status"
read_until "OK state=*" 5 || fail "no status"
grep -q "# button: stop" "$tmp/serial.log" && fail "D8 floats: 'go' was stopped by the button"
grep -q "OK state=IDLE" "$tmp/serial.log" && fail "the robot stopped by itself"
echo "D8 released: go runs ($(grep 'OK state=' "$tmp/serial.log" | tail -1))"

echo "distance 10" >&4
read_until "OK state=IDLE*" 0 || true
sleep 1
say "status"
read_until "OK state=*" 5 || fail "no status"
tail -1 "$tmp/serial.log" | grep -q "state=FOLLOW" && fail "an obstacle at 10 cm was not seen: $(tail -1 "$tmp/serial.log")"
echo "distance 10: $(tail -1 "$tmp/serial.log")"
echo "distance none" >&4
# On the bench the box never leaves the sonar while the robot turns away:
# the firmware calls that a stuck sonar and stops (docs/faults.md). Go again.
grep -q "# fault: sonar stuck near" "$tmp/serial.log" && echo "distance 10 held: $(grep '# fault' "$tmp/serial.log" | tail -1)"
sleep 0.2
say "go"
read_until "OK go*" 5 || fail "no reply to go after the obstacle"
echo "button down" >&4
read_until "# button: stop*" 5 || fail "'button down' on stdin did not stop the robot"
echo "button up" >&4
echo "ir 700 700" >&4
sleep 0.3

say "cal white"
read_until "OK cal white*" 5 || fail "cal white at 700 mV refused"
grep -q "OK cal white l=143 " "$tmp/serial.log" || fail "700 mV should read 143 counts"
echo "$(grep 'OK cal white' "$tmp/serial.log")"
say "stop"
read_until "OK stop*" 5 || fail "no reply to stop"

echo "ir 0" >&4        # a bad line: reported, nothing changes
echo "ir 0 0" >&4      # a pulled-out wire
sleep 0.5
grep -q "stdin line 6 'ir 0': expected ir LEFT_MV RIGHT_MV" "$tmp/board.err" || fail "a bad stdin line was not reported with its number"
say "cal white"
read_until "ERR cal*" 5 || fail "cal white on 0 mV inputs was accepted: $(tail -1 "$tmp/serial.log")"
echo "ir 0 0: $(tail -1 "$tmp/serial.log")"

exec 3>&-
kill -TERM "$board_pid"
wait "$board_pid"
rc=$?
board_pid=
[ $rc -eq 0 ] || fail "lmsim board exited $rc"
grep -q "flash written to $tmp/flash.hex" "$tmp/board.err" || fail "the flash file was not written back"
echo PASS
