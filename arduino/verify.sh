#!/bin/sh
# arduino/verify.sh SKETCH_DIR BUILD_DIR [CPU]
# Compiles the sketch as the Arduino IDE's Verify button does, with Debian 12's
# arduino-builder (packages arduino-builder, arduino-core-avr): board Arduino
# Nano, CPU atmega328 (Optiboot, the default) or atmega328old, -Os -flto and
# the rest of the IDE's flags from the installed platform.txt. Writes
# BUILD_DIR/LineMaster.ino.elf and .hex and BUILD_DIR/verify.log; prints the
# IDE's two size lines. Exits as arduino-builder does: 1 when the sketch does
# not compile or is larger than the board allows ("Sketch too big").
#
# Two settings the IDE from arduino.cc does not need (docs/arduino.md): Debian's
# core fails in WString.cpp without DECIMAL_DIG with avr-gcc 5.4, and Debian's
# arduino-builder keeps its ctags recipe in /usr/share/arduino-builder.
set -u
sketch=$1 out=$2 cpu=${3:-atmega328}
name=$(basename "$sketch")
if ! command -v arduino-builder >/dev/null 2>&1; then
  echo "arduino/verify.sh: arduino-builder is not installed (toolchain/install-deps.sh installs it)" >&2
  exit 127
fi
[ -f "$sketch/$name.ino" ] || { echo "arduino/verify.sh: no $sketch/$name.ino (make arduino writes it)" >&2; exit 2; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
arduino-builder -hardware /usr/share/arduino/hardware -hardware /usr/share/arduino-builder \
  -tools /usr/share/arduino-builder -fqbn "arduino:avr:nano:cpu=$cpu" \
  -prefs "compiler.cpp.extra_flags=-DDECIMAL_DIG=17" \
  -build-path "$out" -compile "$sketch/$name.ino" >"$out/verify.log" 2>&1
rc=$?
grep -E '^(Sketch uses|Global variables use|Sketch too big)' "$out/verify.log"
[ $rc -eq 0 ] || grep -E 'error' "$out/verify.log" | head -20 >&2
exit $rc
