// A bare Arduino Nano on a pseudo-terminal, for the real avrdude (`lmsim board`):
// an ATmega328P with Optiboot in the boot section and the reset vector at
// 0x7E00 (as the BOOTRST fuse sets it), the application section erased, and
// USART0 on a pty that resets the MCU when a program opens it (PtySerial).
//
// Time: the MCU runs in slices of kSliceUs; after each slice the pty is
// serviced and, while the bootloader runs (PC >= kBootStart) or always unless
// free_run, the host sleeps until wall time has caught up with simulated time.
// So Optiboot's 1 s watchdog window is a real second, as avrdude expects, and
// a serial monitor sees the application's output at its real rate. A free-run
// application runs as fast as the host allows (about 10x).
//
// As a bench it also has the robot's sensors and the button, wired as on the
// robot (docs/wiring.md): both IR inputs (700 mV, white floor, until set),
// the HC-SR04 (no echo until a distance is set) and D8 released.
//
//   lmsim::PtyBoard nano("build/avr/bin/optiboot_atmega328.hex");
//   std::cout << nano.port() << "\n";   // avrdude -c arduino -P /dev/pts/7 ...
//   nano.ir.set_mv(3900, 700);           // left sensor over the line
//   nano.set_distance_cm(15);            // a box 15 cm ahead
//   nano.run([] { return !stop_requested; }, {});
#pragma once
#include <stdint.h>

#include <functional>
#include <ostream>
#include <string>

#include "sim/mcu.h"
#include "sim/parts/button.h"
#include "sim/parts/hcsr04.h"
#include "sim/parts/ir_sensors.h"
#include "sim/parts/pty_serial.h"
#include "sim/wiring.h"

struct avr_t;

namespace lmsim {

// Holds simulated time to wall time: pace() sleeps until the wall clock has
// run as long as the simulation since the anchor; release() re-anchors, so
// pacing resumes from "now" after an unpaced stretch. A host too slow to keep
// up (behind by more than kMaxLagUs) re-anchors instead of rushing to catch up.
class WallPacer {
 public:
  static constexpr int64_t kMaxLagUs = 50000;
  void pace(uint64_t sim_us);
  void release() { anchored_ = false; }
  uint64_t slept_us() const { return slept_us_; }

 private:
  bool anchored_ = false;
  int64_t wall0_us_ = 0;
  uint64_t sim0_us_ = 0;
  uint64_t slept_us_ = 0;
};

int64_t wall_clock_us();  // CLOCK_MONOTONIC

struct PtyBoardOptions {
  bool free_run = false;  // the application runs unpaced (the bootloader never does)
};

class PtyBoard {
 public:
  static constexpr uint32_t kBootStart = 0x7E00;  // BOOTSZ = 256 words, BOOTRST programmed
  static constexpr uint32_t kFlashSize = 32768;
  static constexpr uint64_t kSliceUs = 250;

  // Throws SimError when the hex is unreadable, runs past the flash, or puts
  // anything below kBootStart (a bootloader lives in the boot section only).
  explicit PtyBoard(const std::string& bootloader_hex);

  const std::string& port() const { return serial.path(); }
  // Runs until keep_going() returns false (checked after every slice).
  void run(const std::function<bool()>& keep_going, const PtyBoardOptions& options);
  bool in_bootloader() const;
  // Events for the user: port opened/closed, application started, CPU stopped.
  void on_event(std::function<void(const std::string&)> f) { on_event_ = std::move(f); }

  // The whole flash as Intel hex (blank lines left out; see sim/ihex_write.h).
  void write_flash_hex(std::ostream& out) const;
  bool application_blank() const;

  // The echo the sonar gives: a distance in cm, or none (< 0).
  void set_distance_cm(double cm) { distance_cm_ = cm; }
  double distance_cm() const { return distance_cm_; }

  Mcu mcu;
  PtySerial serial;
  IrSensors ir;
  Hcsr04 sonar;
  Button button;

 private:
  void watch_progress();
  void event(const std::string& what) const;
  const avr_t* core() const;

  Wiring wiring_;  // after the parts: destroyed first
  std::function<void(const std::string&)> on_event_;
  double distance_cm_ = -1;
  int resets_seen_ = -1;
  bool app_started_ = false;
  bool blank_ = true;
  bool blank_reported_ = false;
  bool reported_stop_ = false;
};

}  // namespace lmsim
