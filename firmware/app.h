// The firmware's behaviour apart from registers: boot (settings from EEPROM),
// the serial protocol (docs/serial.md), calibration, saving, telemetry, and one
// control tick through lm::Pilot. main.cpp feeds it bytes and ticks and writes
// its motor commands; host tests drive it the same way with a fake board.
//
//   lm::App app;
//   app.boot(reset_flags);
//   for (;;) {
//     while (uart_read(&c)) app.on_byte(c);
//     app.poll();
//     if (tick) motors(app.tick(now_ms, left, right, n, echoes, n_echo));
//   }
#pragma once
#include <stdint.h>

#include "core/calibration.h"
#include "core/pilot.h"
#include "line_reader.h"
#include "record.h"
#include "settings.h"
#include "text.h"

namespace lm {

// MCUSR bits as the boot code saved them.
constexpr uint8_t kResetPowerOn = 1 << 0;
constexpr uint8_t kResetExternal = 1 << 1;
constexpr uint8_t kResetBrownOut = 1 << 2;
constexpr uint8_t kResetWatchdog = 1 << 3;

class App {
 public:
  static constexpr uint8_t kRunRoom = 48;   // TX room before a command runs (longer replies wait for the UART)
  static constexpr uint8_t kReplyMax = 96;  // longest reply line but `status` (stack buffers)

  void boot(uint8_t reset_flags);
  // Feed received bytes only while this is true: a completed line waits in
  // the reader (and further bytes in the UART's buffer) until poll() runs it.
  bool accepts_input() const { return line_kind_ == LineReader::Result::None; }
  void on_byte(uint8_t c);
  void poll();  // runs a pending command, continues listings, finishes a save
  MotorCommand tick(uint32_t now_ms, const uint16_t* left, const uint16_t* right, uint8_t n,
                    const EchoSample* echoes, uint8_t n_echoes);
  // The push-button on D8, sampled once per tick after tick() (docs/serial.md,
  // "Push-button"). Held for two ticks it counts as pressed. Running: a press
  // stops at once. Stopped: a short press takes the next calibration step
  // (white, then black, verified and saved), one held for 1 s or more starts on
  // release.
  void button(bool down);
  // The LED on D13: on while a calibration samples, then ~2 s steady (verified)
  // or blinking (refused). Outside that it only shows the tick's work.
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
  LoadResult last_load() const { return last_load_; }
  bool saving() const { return saving_; }

  // The EEPROM writer's byte source (board::eeprom_write calls it).
  static uint8_t next_record_byte(uint16_t index);

 private:
  enum class CalPhase : uint8_t { Idle, White, Black, BlackThenSave };  // the last: started by the button
  static constexpr uint8_t kButtonPressTicks = 2;  // held this long it is a press, not a glitch
  static constexpr uint8_t kButtonUsed = 0xFF;     // button_ticks_ once the press has acted (stop)
  static constexpr uint8_t kLedBlink = 0x80;       // led_: the calibration was refused
  static constexpr uint8_t kLedTicks = 0x7F;       // led_: ticks left to show the result
  enum class Job : uint8_t { None, Params, StreamDump };
  enum class CalSource : uint8_t { Default, Eeprom, Measured, Manual };

  void run_line();
  void cmd_status();
  void cmd_get(const char* name);
  void cmd_set(const char* name, const char* value);
  void cmd_cal(const char* arg);
  void cmd_save();
  void cmd_load();
  void cmd_defaults(const char* arg);
  void cmd_stream(const char* arg);
  void finish_cal_white();
  void finish_cal_black();
  void button_released(uint8_t held_ticks);
  void stop_now();                 // the pilot stops and the motors coast now
  void begin_cal(CalPhase phase);  // White, Black or BlackThenSave
  void show_cal_result(bool verified);
  void apply_settings();
  void put_other_copy(Text& t) const;
  bool busy_reply();  // replies ERR busy and returns true when a save or calibration is under way


  // Every member has a constant initialiser, so the global App is constant-
  // initialised into .bss with no start-up code; boot() gives the real values.
  Settings settings_{};
  Pilot pilot_{};
  LineReader reader_{};
  LineReader::Result line_kind_{};  // a completed line waiting for poll()

  Calibrator calibrator_{};
  CalPhase cal_phase_{};
  CalSource cal_source_{};
  uint8_t button_ticks_{};  // ticks the button has been down, or kButtonUsed
  uint8_t led_{};           // ticks left to show a calibration result, | kLedBlink if refused

  Job job_{};
  uint8_t job_index_{};
  bool streaming_{};
  bool saving_{};
  bool reset_requested_{};
  bool hang_requested_{};
  uint16_t drops_{};
  LoadResult last_load_{};
  RecordSlot slot_{};       // the EEPROM copy in use; a save writes the other one
  uint8_t saving_copy_{};   // the copy being written
  RecordEncoder encoder_{};
};

}  // namespace lm
