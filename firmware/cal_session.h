// A calibration in progress (`cal white`, `cal black`, the button's steps):
// the samples of each tick go to the core's Calibrator, the result is
// reported on the serial line when the samples are in, and the LED shows it
// (docs/serial.md, "Calibration" and "Push-button").
//
//   lm::CalSession cal;
//   cal.begin(lm::CalSession::Phase::White, false);
//   // every tick:
//   if (cal.add(left, right, n, &settings.cal, tick_ms) == lm::CalSession::Outcome::Verified) apply();
#pragma once
#include <stdint.h>

#include "core/calibration.h"

namespace lm {

class CalSession {
 public:
  enum class Phase : uint8_t { Idle = 0, White, Black };
  enum class Outcome : uint8_t { None = 0, White, Verified, Refused };

  bool active() const { return phase_ != Phase::Idle; }
  bool white_done() const { return calibrator_.white_count() >= CalLimits{}.samples; }
  bool black_done() const { return calibrator_.black_count() >= CalLimits{}.samples; }
  // White clears both surfaces; Black measures black afresh and keeps white.
  // save_after: a verified result is to be saved (the button's calibration).
  void begin(Phase phase, bool save_after);
  bool save_after() const { return save_after_; }
  // One tick's samples; the result line is printed when the phase completes.
  // Verified: *cal holds the new levels.
  Outcome add(const uint16_t* left, const uint16_t* right, uint8_t n, Calibration* cal, uint16_t tick_ms);

  // The LED: on while sampling, then ~2 s steady (verified) or blinking (refused).
  bool led_on(uint16_t tick_ms) const;
  void tick_led() {
    if (led_ & kLedTicks) --led_;  // keeps kLedBlink
  }

 private:
  static constexpr uint8_t kLedBlink = 0x80;  // led_: the calibration was refused
  static constexpr uint8_t kLedTicks = 0x7F;  // led_: ticks left to show the result
  bool finish_black(Calibration* cal);
  void show_result(bool verified, uint16_t tick_ms);

  Calibrator calibrator_{};
  Phase phase_{};
  bool save_after_{};
  uint8_t led_{};  // ticks left to show a result, | kLedBlink if refused
};

}  // namespace lm
