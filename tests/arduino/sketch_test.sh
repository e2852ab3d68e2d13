#!/bin/bash
# sketch_test.sh MODE ...: the Arduino IDE sketch (docs/arduino.md) against the make build.
#
#   compile SOURCE_DIR SKETCH_DIR OUT MAKE_ELF
#       arduino/verify.sh compiles the sketch as the IDE's Verify does (board
#       arduino:avr:nano) twice: OUT/stock with the core as installed, and
#       OUT/local with arduino/platform.local.txt beside its platform.txt (what
#       docs/arduino.md tells users to do). Passes when both compile and link
#       (a sketch that is only too big passes here; `fits` judges that; the
#       stock build may also be too big for the chip's 32 KB, which the linker
#       refuses: reported, not failed), the
#       local build really used the file's flags, none of the Arduino core is
#       linked (no setup/loop, Serial, millis or Timer0 interrupt of its own)
#       and the interrupt vectors are those of MAKE_ELF.
#   fits OUT
#       the IDE's verdict on OUT/local: flash and static RAM against the
#       board's maximum (30 720 B flash on the Nano with either bootloader,
#       2048 B RAM), as Verify and Upload report it; prints OUT/stock's too.
#   replay OUT LMSIM MAKE_ELF TRACE[=RC]...
#       every TRACE through `lmsim replay` with MAKE_ELF and with OUT/local's
#       ELF (recorded .log traces with --expect-match): exit status, report,
#       per-tick decisions (--out CSV) and everything the firmware printed
#       (--serial-log) must be identical; with =RC the sketch's run must also
#       exit RC (0: it matches the recording, 1: a tampered trace is caught).
#   upload OUT LMSIM OPTIBOOT_HEX
#       OUT/local's hex uploaded by the IDE's avrdude command (the core's
#       upload pattern, protocol and speed for the Nano) into `lmsim board`
#       running Optiboot; the firmware must boot and answer `status` sent
#       with CRLF, as the Serial Monitor's "Both NL & CR" sends it.
#
# Exit 77 (ctest: skipped) when arduino-builder (or, for upload, avrdude) is not installed; make test
# installs it first (toolchain/install-deps.sh), so that means it could not.
set -u
mode=$1
shift
skip_without_builder() {
  if ! command -v arduino-builder >/dev/null 2>&1; then
    echo "SKIP: arduino-builder is not installed (apt-get install arduino-builder, or toolchain/install-deps.sh)"
    exit 77
  fi
}
fail() { echo "FAIL: $*"; exit 1; }

# The interrupt handlers an ELF defines (strong __vector_N symbols).
vectors() { avr-nm "$1" | awk '$2 == "T" && $3 ~ /^__vector_[0-9]+$/ { print $3 }' | sort -V | paste -sd' '; }
flash_bytes() { avr-size "$1" | awk 'NR == 2 { print $1 + $2 }'; }
ide_report() { grep -E '^(Sketch uses|Global variables use|Sketch too big)' "$1/verify.log"; }

case $mode in
compile)
  src=$1 sketch=$2 out=$3 make_elf=$4
  skip_without_builder
  [ -f "$sketch/LineMaster.ino" ] || fail "$sketch/LineMaster.ino missing (make avr writes it)"
  [ -f "$make_elf" ] || fail "$make_elf missing (make avr)"
  rm -rf "$out"
  echo "make build:   $(flash_bytes "$make_elf") B flash (text + data)"
  for build in stock local; do
    local_file=
    [ $build = local ] && local_file=$src/arduino/platform.local.txt
    echo "--- IDE build '$build'${local_file:+ (with arduino/platform.local.txt)}:"
    "$src/arduino/verify.sh" "$sketch" "$out/$build" atmega328 $local_file
    elf=$out/$build/LineMaster.ino.elf
    over=$(sed -nE "s/.*region .text' overflowed by ([0-9]+) bytes.*/\1/p" "$out/$build/verify.log" | head -1)
    if [ ! -f "$elf" ] && [ $build = stock ] && [ -n "$over" ]; then
      # Too big even for the chip's 32 KB: the IDE says so and refuses, as it refuses one over
      # the Nano's 30 720 B ("Sketch too big"). What users do about it is the local build.
      echo "too big:      $over B over the ATmega328P's 32 768 B, so the linker refuses it (the IDE: 'Error compiling')"
      continue
    fi
    if [ ! -f "$elf" ]; then
      grep -E 'error:|undefined reference|multiple definition' "$out/$build/verify.log" | head -40
      fail "the sketch did not compile ($build; log: $out/$build/verify.log)"
    fi
    # Symbols only the Arduino core defines: main.cpp (setup/loop callers),
    # wiring.c (init, millis and its Timer0 overflow counter), HardwareSerial.
    core=$(avr-nm -C "$elf" | awk '{ print $NF }' |
           grep -E '^(setup|loop|init|initVariant|serialEventRun|timer0_millis|timer0_overflow_count|millis|micros|delay|Serial)$|HardwareSerial')
    [ -z "$core" ] || fail "the Arduino core is linked into the sketch ($build): $(echo $core)"
    a=$(vectors "$make_elf") b=$(vectors "$elf")
    [ "$a" = "$b" ] || fail "interrupt vectors differ: make build [$a], sketch $build [$b]"
    echo "interrupts:   $b"
  done
  grep -E '"?[^ ]*avr-gcc"? .*-o "?[^ ]*LineMaster\.ino\.elf' "$out/local/verify.log" | grep -q -- '-mcall-prologues' ||
    fail "the local build's link line has no -mcall-prologues: platform.local.txt was not read"
  ;;
fits)
  out=$1
  skip_without_builder
  for build in stock local; do
    [ -f "$out/$build/verify.log" ] || fail "$out/$build/verify.log missing (the test arduino_sketch_compiles writes it)"
  done
  echo "--- the IDE as installed:"
  ide_report "$out/stock"
  grep -E "region .text' overflowed by" "$out/stock/verify.log" | sed 's/.*ld: //' | head -1
  grep -qE "^Sketch too big|region .text' overflowed" "$out/stock/verify.log" &&
    echo "NOTE: with the IDE's own flags the sketch is too big; docs/arduino.md has users add arduino/platform.local.txt"
  echo "--- with arduino/platform.local.txt:"
  ide_report "$out/local"
  log=$out/local/verify.log
  used=$(sed -nE 's/^Sketch uses ([0-9]+) bytes.*Maximum is ([0-9]+) bytes.*/\1 \2/p' "$log")
  ram=$(sed -nE 's/^Global variables use ([0-9]+) bytes.*Maximum is ([0-9]+) bytes.*/\1 \2/p' "$log")
  [ -n "$used" ] && [ -n "$ram" ] || fail "no size report in $log"
  set -- $used $ram
  [ "$2" -eq 30720 ] || fail "the IDE's Nano maximum is $2 B, expected 30720 (boards.txt changed?)"
  grep -q '^Sketch too big' "$log" && fail "the IDE refuses the sketch: $1 B, $(( $1 - $2 )) B over the Nano's $2 B"
  [ "$1" -le "$2" ] || fail "flash $1 B over the maximum $2 B"
  [ "$3" -le "$4" ] || fail "static RAM $3 B over the maximum $4 B"
  echo "fits: $1 of $2 B flash ($(( $2 - $1 )) B free), $3 of $4 B static RAM"
  ;;
replay)
  out=$1 lmsim=$2 make_elf=$3
  shift 3
  skip_without_builder
  elf=$out/local/LineMaster.ino.elf
  [ -f "$elf" ] || fail "$elf missing (the test arduino_sketch_compiles writes it)"
  [ -x "$lmsim" ] || fail "$lmsim missing (make host)"
  dir=$out/replay
  rm -rf "$dir" && mkdir -p "$dir"
  bad=0
  for arg in "$@"; do
    trace=${arg%=*} want=
    [ "$trace" != "$arg" ] && want=${arg##*=}
    t=$(basename "$trace")
    opts=()
    case $t in *.log) opts=(--expect-match) ;; esac
    for side in make sketch; do
      e=$make_elf
      [ $side = sketch ] && e=$elf
      ASAN_OPTIONS=detect_leaks=0 "$lmsim" replay "$trace" "${opts[@]}" --elf "$e" --out "$dir/$t.$side.csv" \
        --serial-log "$dir/$t.$side.serial" >"$dir/$t.$side.stdout" 2>"$dir/$t.$side.stderr"
      echo $? >"$dir/$t.$side.rc"
    done
    ticks=$(($(wc -l <"$dir/$t.make.csv") - 1))
    rc=$(cat "$dir/$t.sketch.rc")
    same=yes
    for k in rc stdout csv serial; do
      if ! cmp -s "$dir/$t.make.$k" "$dir/$t.sketch.$k"; then
        same=no
        echo "--- $t: $k differs (make build < > sketch):"
        diff "$dir/$t.make.$k" "$dir/$t.sketch.$k" | head -10
      fi
    done
    [ "$ticks" -gt 0 ] || { same=no; echo "--- $t: no ticks (stderr: $(head -3 "$dir/$t.sketch.stderr"))"; }
    verdict=
    if [ -n "$want" ] && [ "$rc" != "$want" ]; then
      same=no
      verdict=", expected exit $want"
      head -5 "$dir/$t.sketch.stdout"
    fi
    echo "$t: ${opts[*]:+${opts[*]}, }$ticks ticks, exit $rc$verdict, same decisions and output as the make build: $same"
    [ $same = yes ] || bad=$((bad + 1))
  done
  [ $bad -eq 0 ] || fail "$bad of $# traces differ (files in $dir)"
  ;;
upload)
  # The IDE's Upload (tools.avrdude.upload.pattern of the installed core with
  # the Nano's upload.protocol and upload.speed) into a simulated Nano running
  # Optiboot (lmsim board, docs/flashing.md), then the Serial Monitor's "Both
  # NL & CR": `status` sent with CRLF after the boot lines must get `OK state=`.
  out=$1 lmsim=$2 boot=$3
  skip_without_builder
  command -v avrdude >/dev/null 2>&1 || { echo "SKIP: avrdude is not installed"; exit 77; }
  hex=$out/local/LineMaster.ino.hex
  for f in "$hex" "$lmsim" "$boot"; do [ -e "$f" ] || fail "$f missing (arduino_sketch_compiles, make avr host)"; done
  boards=/usr/share/arduino/hardware/arduino/avr
  pattern=$(sed -n 's/^tools\.avrdude\.upload\.pattern=//p' "$boards/platform.txt")
  protocol=$(sed -n 's/^nano\.upload\.protocol=//p' "$boards/boards.txt")
  speed=$(sed -n 's/^nano\.menu\.cpu\.atmega328\.upload\.speed=//p' "$boards/boards.txt")
  [ -n "$pattern" ] && [ "$protocol" = arduino ] && [ "$speed" = 115200 ] ||
    fail "unexpected upload settings in $boards: protocol '$protocol', speed '$speed', pattern '$pattern'"
  tmp=$(mktemp -d)
  port=$tmp/nano board_pid=
  trap 'exec 3>&- 2>/dev/null; [ -n "$board_pid" ] && kill "$board_pid" 2>/dev/null && wait "$board_pid" 2>/dev/null; rm -rf "$tmp"' EXIT
  "$lmsim" board --bootloader "$boot" --link "$port" --exit-after-s 300 >"$tmp/board.out" 2>"$tmp/board.err" &
  board_pid=$!
  for _ in $(seq 100); do [ -L "$port" ] && break; sleep 0.1; done
  [ -L "$port" ] || fail "lmsim board made no link at $port: $(cat "$tmp/board.err")"
  # The pattern with the IDE's values (upload.verbose empty, upload.verify empty: it verifies).
  cmd=$(printf '%s' "$pattern" | sed -e 's|{cmd.path}|/usr/bin/avrdude|' -e 's|{config.path}|/etc/avrdude.conf|' \
        -e 's|{upload.verbose}||' -e 's|{upload.verify}||' -e 's|{build.mcu}|atmega328p|' \
        -e "s|{upload.protocol}|$protocol|" -e "s|{serial.port}|$port|" -e "s|{upload.speed}|$speed|" \
        -e "s|{build.path}/{build.project_name}.hex|$hex|")
  echo "upload: $cmd"
  eval "timeout 120 $cmd" >"$tmp/upload.log" 2>&1
  rc=$?
  grep -E 'bytes of flash (written|verified)' "$tmp/upload.log"
  [ $rc -eq 0 ] || { cat "$tmp/upload.log"; fail "the IDE's upload command exited $rc"; }
  grep -q 'bytes of flash verified' "$tmp/upload.log" || { cat "$tmp/upload.log"; fail "avrdude did not verify"; }
  exec 3<>"$port" || fail "cannot open $port"
  booted=
  while IFS= read -r -t 10 line <&3; do
    case $line in "# eeprom"*) booted=1; break ;; esac
  done
  [ -n "$booted" ] || fail "no boot lines within 10 s of opening the port"
  printf 'status\r\n' >&3
  reply=
  while IFS= read -r -t 5 line <&3; do
    case $line in OK* | ERR*) reply=${line%$'\r'}; break ;; esac
  done
  case $reply in "OK state="*) echo "Serial Monitor (Both NL & CR): status -> $reply" ;;
                 *) fail "'status' got '$reply'" ;; esac
  ;;
*)
  echo "sketch_test.sh: unknown mode '$mode'" >&2
  exit 2
  ;;
esac
echo "PASS"
