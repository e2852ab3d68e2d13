#!/bin/bash
# sketch_test.sh MODE ...: the Arduino IDE sketch (docs/arduino.md) against the make build.
#
#   compile SOURCE_DIR SKETCH_DIR OUT MAKE_ELF
#       arduino/verify.sh compiles the sketch as the IDE's Verify does (board
#       arduino:avr:nano) into OUT. Passes when it compiles and links (a sketch
#       that is only too big passes here; `fits` judges that), none of the
#       Arduino core is linked (no setup/loop, Serial, millis or Timer0
#       interrupt of its own) and the interrupt vectors are those of MAKE_ELF.
#   fits OUT
#       the IDE's verdict: the size against the board's maximum (30 720 B on
#       the Nano, both bootloaders), as Verify and Upload report it.
#   replay OUT LMSIM MAKE_ELF TRACE...
#       every TRACE through `lmsim replay` with MAKE_ELF and with the sketch's
#       ELF: the per-tick decisions (--out CSV), everything the firmware
#       printed (--serial-log) and lmsim's verdict must be identical.
#
# Exit 77 (ctest: skipped) when arduino-builder is not installed; make test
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

case $mode in
compile)
  src=$1 sketch=$2 out=$3 make_elf=$4
  skip_without_builder
  [ -f "$sketch/LineMaster.ino" ] || fail "$sketch/LineMaster.ino missing (make avr writes it)"
  [ -f "$make_elf" ] || fail "$make_elf missing (make avr)"
  rm -rf "$out"
  "$src/arduino/verify.sh" "$sketch" "$out"
  elf=$out/LineMaster.ino.elf
  if [ ! -f "$elf" ]; then
    grep -E 'error|undefined|multiple definition' "$out/verify.log" | head -40
    fail "the sketch did not compile (log: $out/verify.log)"
  fi
  echo "make build:   $(avr-size -A "$make_elf" | awk '/^\.(text|data)/ { f += $2 } /^\.(data|bss|noinit)/ { r += $2 } END { print f " B flash, " r " B static RAM" }')"
  # Symbols only the Arduino core defines: main.cpp (setup/loop callers),
  # wiring.c (init, millis and its Timer0 overflow counter), HardwareSerial.
  core=$(avr-nm -C "$elf" | awk '{ print $NF }' |
         grep -E '^(setup|loop|init|initVariant|serialEventRun|timer0_millis|timer0_overflow_count|millis|micros|delay|Serial)$|HardwareSerial')
  [ -z "$core" ] || fail "the Arduino core is linked into the sketch: $(echo $core)"
  a=$(vectors "$make_elf") b=$(vectors "$elf")
  echo "interrupts:   $b"
  [ "$a" = "$b" ] || fail "interrupt vectors differ: make build [$a], sketch [$b]"
  ;;
fits)
  out=$1
  skip_without_builder
  [ -f "$out/verify.log" ] || fail "$out/verify.log missing (the test arduino_sketch_compiles writes it)"
  grep -E '^(Sketch uses|Global variables use)' "$out/verify.log"
  if grep -q '^Sketch too big' "$out/verify.log"; then
    used=$(sed -nE 's/^Sketch uses ([0-9]+) bytes.*Maximum is ([0-9]+) bytes.*/\1 - \2/p' "$out/verify.log")
    fail "the IDE refuses the sketch: $(( used )) B over the Nano's maximum; Verify and Upload stop here"
  fi
  ;;
replay)
  out=$1 lmsim=$2 make_elf=$3
  shift 3
  skip_without_builder
  elf=$out/LineMaster.ino.elf
  [ -f "$elf" ] || fail "$elf missing (the test arduino_sketch_compiles writes it)"
  [ -x "$lmsim" ] || fail "$lmsim missing (make host)"
  dir=$out/replay
  rm -rf "$dir" && mkdir -p "$dir"
  bad=0
  for trace in "$@"; do
    t=$(basename "$trace")
    for side in make sketch; do
      e=$make_elf
      [ $side = sketch ] && e=$elf
      ASAN_OPTIONS=detect_leaks=0 "$lmsim" replay "$trace" --elf "$e" --out "$dir/$t.$side.csv" \
        --serial-log "$dir/$t.$side.serial" >"$dir/$t.$side.stdout" 2>"$dir/$t.$side.stderr"
      echo $? >"$dir/$t.$side.rc"
    done
    ticks=$(($(wc -l <"$dir/$t.make.csv") - 1))
    same=yes
    for k in rc stdout csv serial; do
      if ! cmp -s "$dir/$t.make.$k" "$dir/$t.sketch.$k"; then
        same=no
        echo "--- $t: $k differs (make build < > sketch):"
        diff "$dir/$t.make.$k" "$dir/$t.sketch.$k" | head -10
      fi
    done
    echo "$t: $ticks ticks, exit $(cat "$dir/$t.make.rc"), same decisions and output: $same"
    [ $same = yes ] || bad=$((bad + 1))
  done
  [ $bad -eq 0 ] || fail "$bad of $# traces differ between the make build and the sketch (files in $dir)"
  ;;
*)
  echo "sketch_test.sh: unknown mode '$mode'" >&2
  exit 2
  ;;
esac
echo "PASS"
