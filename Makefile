# Thin front end over CMake presets. The first two commands a new user runs:
#   make sim    closed-loop digital twin of the robot on the paper's track (main job)
#   make test   every test: core on host + AVR build, firmware logic, simulated firmware
# Both install missing Debian packages first (toolchain/install-deps.sh).

JOBS  ?= $(shell nproc 2>/dev/null || echo 2)
PORT  ?= /dev/ttyUSB0
BAUD  ?= 115200
HEX   ?= build/avr/bin/linemaster.hex
LMSIM := build/host/bin/lmsim
SIM_ARGS ?= --track paper --out out/
FUZZ_SECONDS ?= 60
DASHBOARD_ARGS ?= --twin

.PHONY: all deps avr host test sim fuzz flash arduino dashboard clean

all: avr host

deps:
	@toolchain/install-deps.sh

avr: deps
	@cmake --preset avr >/dev/null
	@cmake --build build/avr -j $(JOBS)

host: deps
	@cmake --preset host >/dev/null
	@cmake --build build/host -j $(JOBS)

test: avr host
	ctest --test-dir build/host --output-on-failure -j $(JOBS)

sim: avr host
	$(LMSIM) run $(SIM_ARGS)

# The live page for tuning (docs/dashboard.md): the twin by default,
# DASHBOARD_ARGS="--port /dev/ttyUSB0" for the robot.
dashboard: avr host
	$(LMSIM) dashboard $(DASHBOARD_ARGS)

# Every libFuzzer harness (tests/fuzz) for FUZZ_SECONDS each; `make test` runs them briefly.
fuzz: host
	tests/fuzz/run.sh build/host/fuzz $(FUZZ_SECONDS)

# Flash a real Nano (Optiboot, 115200) or an old-bootloader clone with BAUD=57600.
flash: avr
	avrdude -p m328p -c arduino -P $(PORT) -b $(BAUD) -D -U flash:w:$(HEX):i

# The Arduino IDE sketch (docs/arduino.md): `make avr` writes it, this also
# compiles it as the IDE's Verify does and prints the IDE's size reports: with
# the IDE's own flags (too big for a Nano), then with arduino/platform.local.txt.
arduino: avr
	@echo "sketch: build/arduino/LineMaster/LineMaster.ino (for the IDE: build/arduino/LineMaster.zip)"
	@echo "--- Verify, the IDE as installed:"
	-@arduino/verify.sh build/arduino/LineMaster build/arduino/verify-stock
	@echo "--- Verify with arduino/platform.local.txt beside the core's platform.txt:"
	@arduino/verify.sh build/arduino/LineMaster build/arduino/verify atmega328 arduino/platform.local.txt

clean:
	rm -rf build out
