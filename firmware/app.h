// The firmware's behaviour apart from registers: boot (settings from EEPROM),
// the serial console and its commands (commands.cpp, docs/serial.md), the
// calibration, saving, telemetry, the push-button, and one control tick
// through lm::Pilot. main.cpp feeds it bytes and ticks and samples the button;
// host tests drive it the same way with a fake board.
//
//   lm::App app;
//   app.boot(hal::reset_flags());
//   for (;;) {
//     while (app.accepts_input() && hal::uart_read(&c)) app.on_byte(c);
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
  bool accepts_input() const { return console_.accepts_input(); }
  void on_byte(uint8_t c) { console_.feed(c); }
  void poll();  // runs a pending command, continues listings, finishes a save
  MotorCommand tick(uint32_t now_ms, const uint16_t* left, const uint16_t* right, uint8_t n,
                    const EchoSample* echoes, uint8_t n_echoes);
  // The push-button on D8, sampled once per tick after tick() (button_gesture.h).
  void button(bool down);
  // The LED on D13: a calibration's progress and result (cal_session.h).
  bool led_on() const { return cal_.led_on(settings_.config.tick_ms); }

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

  void apply_settings();
  void stop_now();  // the pilot stops and the motors coast now
  void begin_save();
  void start_cal(CalSession::Phase phase, bool save_after);

  // Every member has a constant initialiser, so the global App is constant-
  // initialised into .bss with no start-up code; boot() gives the real values.
  Settings settings_{};
  Pilot pilot_{};
  Console console_{};
  CalSession cal_{};
  SettingsStore store_{};
  ButtonGesture button_{};
  CalSource cal_source_{};
  bool streaming_{};
  bool reset_requested_{};
  bool hang_requested_{};
  uint16_t drops_{};
};

}  // namespace lm
