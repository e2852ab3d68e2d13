// The firmware's behaviour apart from registers: boot (settings from EEPROM),
// the serial console and its commands (commands.cpp, docs/serial.md), the
// calibrations, saving, telemetry, the push-button, the bring-up test, and
// one control tick through lm::Pilot. main.cpp feeds it bytes and ticks and
// samples the button; host tests drive it the same way with a fake board.
//
// The tick never waits for the serial line: it writes the motors, then a
// telemetry row if there is room (else it counts a drop), and leaves
// everything it has to say (calibration results, why it stopped, button
// notes) in a short queue that poll() prints from the main loop.
//
//   lm::App app;
//   app.boot(hal::reset_flags());
//   for (;;) {
//     while (app.accepts_input() && hal::uart_read(&c, &lost)) app.on_byte(c, lost);
//     app.poll();
//     if (hal::tick_take()) {
//       app.tick(hal::millis(), left, right, n, echoes, n_echo);   // writes the motors
//       app.button(hal::button_down());
//     }
//   }
#pragma once
#include <stdint.h>

#include "button_gesture.h"
#include "cal_session.h"
#include "console.h"
#include "core/pilot.h"
#include "settings.h"
#include "settings_store.h"

namespace lm {

// MCUSR bits as the boot code saved them.
constexpr uint8_t kResetPowerOn = 1 << 0;
constexpr uint8_t kResetExternal = 1 << 1;
constexpr uint8_t kResetBrownOut = 1 << 2;
constexpr uint8_t kResetWatchdog = 1 << 3;

class App {
 public:
  void boot(uint8_t reset_flags);
  // Feed received bytes only while this is true: a completed line waits in
  // the console (and further bytes in the UART's buffer) until poll() runs it.
  // lost: bytes were dropped before this one (the line is refused).
  bool accepts_input() const { return console_.accepts_input(); }
  void on_byte(uint8_t c, bool lost = false) { console_.feed(c, lost); }
  void poll();  // runs a pending command, continues listings, prints notes, finishes a save
  MotorCommand tick(uint32_t now_ms, const uint16_t* left, const uint16_t* right, uint8_t n,
                    const EchoSample* echoes, uint8_t n_echoes);
  // The push-button on D8, sampled once per tick after tick() (button_gesture.h).
  void button(bool down);
  // The LED on D13: a calibration's progress and result (cal_session.h).
  bool led_on() const;

  uint8_t samples_per_tick() const { return settings_.config.samples_per_tick; }
  uint16_t tick_ms() const { return settings_.config.tick_ms; }
  uint16_t ping_ms() const { return settings_.config.ping_period_ms; }
  bool reset_requested() const { return reset_requested_; }
  bool hang_requested() const { return hang_requested_; }

  // For tests and the status line.
  const Settings& settings() const { return settings_; }
  const Pilot& pilot() const { return pilot_; }
  uint16_t telemetry_drops() const { return drops_; }
  LoadResult last_load() const { return store_.last_load(); }
  bool saving() const { return store_.saving(); }

 private:
  friend struct Commands;  // the command handlers (commands.cpp)
  enum class CalSource : uint8_t { Default = 0, Eeprom, Measured, Manual };
  enum class Stream : uint8_t { Off = 0, Csv, Plot };
  // What poll() has to say, queued by the tick and the button.
  enum class Note : uint8_t { Cal = 1, Stopped, SaveBusy, ButtonStop, ButtonBusy, ButtonGo, ButtonCal, Test };
  static constexpr uint8_t kNotes = 2;
  enum class Test : uint8_t { None = 0, Motors, Sensors };

  void apply_settings();
  void stop_now();  // whatever runs stops and the motors coast now
  void begin_save();
  void note(Note n);
  void say_note(Note n);
  void finished(const PilotOutputs& out);  // the pilot stopped by itself this tick
  MotorCommand test_tick();

  // Every member has a constant initialiser, so the global App is constant-
  // initialised into .bss with no start-up code; boot() gives the real values.
  Settings settings_{};
  Pilot pilot_{};
  Console console_{};
  CalSession cal_{};
  SettingsStore store_{};
  ButtonGesture button_{};
  CalSource cal_source_{};
  Stream stream_{};
  uint8_t reset_requested_ : 1;
  uint8_t hang_requested_ : 1;
  uint8_t save_after_cal_ : 1;  // the button's calibration: save when verified
  uint8_t stopped_in_ : 2;      // the Pilot::Mode the latest stop ended: a fault answers `cal auto`/`tune`
  uint8_t tune_refused_ : 1;    // the latest `tune` measured gains outside their ranges: unchanged
  Test test_{};
  uint16_t test_ticks_{};
  Stop stopped_{};         // the latest reason the pilot stopped by itself
  Fault fault_{};
  uint8_t notes_[kNotes]{};
  uint8_t note_count_{};
  uint16_t drops_{};

 public:
  constexpr App() : reset_requested_(0), hang_requested_(0), save_after_cal_(0), stopped_in_(0), tune_refused_(0) {}  // constant: no start-up code
};

}  // namespace lm
