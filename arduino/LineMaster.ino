// LineMaster firmware for the LineMaster Pro line-following robot, as an Arduino sketch.
//
// Once: copy platform.local.txt (in this folder) next to the platform.txt of the
// "Arduino AVR Boards" core and restart the IDE; without it the IDE builds the firmware
// about 900 bytes too big for a Nano ("Sketch too big"). Where that folder is: docs/arduino.md.
//
// Open this file in the Arduino IDE (1.8 or 2.x), then:
//   Tools > Board      Arduino AVR Boards > Arduino Nano
//   Tools > Processor  ATmega328P                      (Nanos with Optiboot, 115200 baud)
//                      ATmega328P (Old Bootloader)     (most clones; try it if upload says "not in sync")
//   Tools > Port       COM3 (Windows), /dev/cu.usbserial-... or /dev/cu.wchusbserial... (macOS),
//                      /dev/ttyUSB0 (Linux)
//   Sketch > Upload
// Then Tools > Serial Monitor at 115200 baud, "Both NL & CR"; wait for the `# LineMaster`
// boot lines before sending anything, and type `help`. Wiring, commands and calibration:
// README.md and docs/ of the LineMaster repository.
//
// This file is empty on purpose. The firmware is the code under src/, copied from the
// repository by `make avr` (src/core/src/pid.cpp is core/src/pid.cpp; only #include lines
// differ). Edits made here are compiled as they are, but the next `make avr` overwrites
// build/arduino/: to keep a change, make it in the repository. src/firmware/main.cpp has
// main(), so the IDE links none of the Arduino core: no setup()/loop() (they would never
// run), and the firmware's own drivers own Timer0, Timer1, Timer2, the USART, the ADC and
// the watchdog. Arduino calls that need those (Serial, millis, delay, analogWrite, tone)
// do not work here: using Serial or millis() makes the link fail with "multiple definition
// of `__vector_16'" (and `__vector_18', `__vector_19'): the interrupt vectors are taken.
