// A calibration in progress (`cal white`, `cal black`, `cal auto`, the
// button): the samples of each tick go to the core's Calibrator, the result
// is reported on the serial line when the samples are in (say_*, called from
// the main loop, never from the tick), and the LED shows it (docs/serial.md,
// "Calibration" and "Push-button").
//
//   lm::CalSession cal;
//   cal.begin(lm::CalSession::Phase::White, false);
//   // every tick:
//   if (cal.add(left, right, n, &settings.cal) == lm::CalSession::Outcome::White) queue_note();
//   // later, from the main loop:
//   cal.say_result(settings.cal);
#pragma once
#include <stdint.h>

#include "core/calibration.h"
#include "text.h"

namespace lm {

class CalSession {
 public:
  enum class Phase : uint8_t { Idle = 0, White, Black };
  enum class Outcome : uint8_t { None = 0, White, WhiteRefused, Verified, Refused };

  bool active() const { return phase_ != Phase::Idle; }
  bool white_done() const { return outcome_ != Outcome::WhiteRefused && calibrator_.white_count() >= CalLimits{}.samples; }
  bool black_done() const { return calibrator_.black_count() >= CalLimits{}.samples; }
  // White clears both surfaces; Black measures black afresh and keeps white.
  // save_after: a verified result is to be saved (the button's calibration).
  void begin(Phase phase, bool save_after);
  bool save_after() const { return save_after_; }
  // `stop`: the samples so far are dropped, the levels unchanged.
  void cancel() { phase_ = Phase::Idle; }
  // One tick's samples. Verified: *cal holds the new levels.
  Outcome add(const uint16_t* left, const uint16_t* right, uint8_t n, Calibration* cal);
  Outcome outcome() const { return outcome_; }
  // The line for the last outcome: "OK cal white l=143 sd=1.9 r=...", "OK cal
  // verified ..." or why it was refused.
  void say_result(const Calibration& cal) const;
  // The calibrator `cal auto` samples into (the same store: never both at once).
  Calibrator* calibrator() { return &calibrator_; }

  // The LED: on while sampling, then ~2 s steady (verified) or blinking (refused).
  void show_result(bool verified, uint16_t tick_ms);
  bool led_on(uint16_t tick_ms) const;
  void tick_led() {
    if (led_ & kLedTicks) --led_;  // keeps kLedBlink
  }

 private:
  static constexpr uint8_t kLedBlink = 0x80;  // led_: the calibration was refused
  static constexpr uint8_t kLedTicks = 0x7F;  // led_: ticks left to show the result

  Calibrator calibrator_{};
  CalCheck check_{};
  Phase phase_{};
  Outcome outcome_{};
  bool save_after_{};
  uint8_t led_{};  // ticks left to show a result, | kLedBlink if refused
};

// "white=143/797/470"-style levels of one sensor.
void put_levels(Text& t, const SensorCal& c);
// " l=143/797/470 r=143/797/470".
void put_calibration(Text& t, const Calibration& c);
// What a refused check says after "ERR cal ..." (" noisy left white sd=10.0
// (need < 8); unchanged").
void put_refusal(Text& t, const Calibrator& samples, const CalCheck& check, const CalLimits& limits);

}  // namespace lm
