#!/bin/sh
# arduino/verify.sh SKETCH_DIR BUILD_DIR [CPU [PLATFORM_LOCAL]]
# Compiles the sketch as the Arduino IDE's Verify button does, with Debian 12's
# arduino-builder (packages arduino-builder, arduino-core-avr): board Arduino
# Nano, CPU atmega328 (Optiboot, the default) or atmega328old, -Os -flto and
# the rest of the IDE's flags from the installed platform.txt. With
# PLATFORM_LOCAL (arduino/platform.local.txt) the core also reads that file,
# as the IDE does when a user copies it next to platform.txt. Writes
# BUILD_DIR/LineMaster.ino.elf and .hex and BUILD_DIR/verify.log (arduino-builder's
# own files go to BUILD_DIR/build); prints the IDE's size lines. Exits as
# arduino-builder does: 1 when the sketch does not compile or is larger than the
# board allows ("Sketch too big").
#
# Two settings the IDE from arduino.cc does not need (docs/arduino.md): Debian's
# core fails in WString.cpp without DECIMAL_DIG with avr-gcc 5.4 (passed in
# build.extra_flags, which the Nano leaves empty, so platform.local.txt keeps
# compiler.cpp.extra_flags), and Debian's arduino-builder keeps its ctags
# recipe in /usr/share/arduino-builder.
set -u
sketch=$1 out=$2 cpu=${3:-atmega328} local=${4:-}
name=$(basename "$sketch")
core=/usr/share/arduino/hardware/arduino/avr
if ! command -v arduino-builder >/dev/null 2>&1; then
  echo "arduino/verify.sh: arduino-builder is not installed (toolchain/install-deps.sh installs it)" >&2
  exit 127
fi
[ -f "$sketch/$name.ino" ] || { echo "arduino/verify.sh: no $sketch/$name.ino (make avr writes it)" >&2; exit 2; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
mkdir -p "$out/build"
hardware=/usr/share/arduino/hardware
if [ -n "$local" ]; then
  # The installed core, file by file, plus the platform.local.txt.
  [ -f "$local" ] || { echo "arduino/verify.sh: no $local" >&2; exit 2; }
  hardware=$out/hardware
  rm -rf "$hardware" && mkdir -p "$hardware/arduino/avr"
  for f in "$core"/*; do ln -s "$f" "$hardware/arduino/avr/"; done
  cp "$local" "$hardware/arduino/avr/platform.local.txt"
fi
# arduino-builder empties its build path when the options change, so the log,
# the hardware tree and the results live beside it, not in it.
rm -f "$out/$name.ino.elf" "$out/$name.ino.hex"
arduino-builder -hardware "$hardware" -hardware /usr/share/arduino-builder \
  -tools /usr/share/arduino-builder -fqbn "arduino:avr:nano:cpu=$cpu" \
  -prefs "build.extra_flags=-DDECIMAL_DIG=17" -verbose \
  -build-path "$out/build" -compile "$sketch/$name.ino" >"$out/verify.log" 2>&1
rc=$?
# The ELF is there when it linked, even if it is too big.
for f in elf hex; do
  [ -f "$out/build/$name.ino.$f" ] && cp "$out/build/$name.ino.$f" "$out/"
done
grep -E '^(Sketch uses|Global variables use|Sketch too big)' "$out/verify.log"
[ $rc -eq 0 ] || grep -E 'error:|undefined reference|multiple definition' "$out/verify.log" | head -20 >&2
exit $rc
