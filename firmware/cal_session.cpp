#include "cal_session.h"

#include "console.h"
#include "core/compiler.h"
#include "hal/progmem.h"
#include "names.h"

namespace lm {

void CalSession::begin(Phase phase, bool save_after) {
  if (phase == Phase::White) calibrator_.reset();
  else calibrator_.reset_black();
  phase_ = phase;
  outcome_ = Outcome::None;
  save_after_ = save_after;
  led_ = 0;  // an earlier result no longer shows
}

CalSession::Outcome CalSession::add(const uint16_t* left, const uint16_t* right, uint8_t n, Calibration* cal) {
  if (phase_ == Phase::Idle) return Outcome::None;
  const bool white = phase_ == Phase::White;
  for (uint8_t i = 0; i < n; ++i) {
    if (white) calibrator_.add_white(left[i], right[i]);
    else calibrator_.add_black(left[i], right[i]);
  }
  if (white) {
    if (calibrator_.white_count() < CalLimits{}.samples) return Outcome::None;
    phase_ = Phase::Idle;
    // A sensor at a rail is no white floor: refused now, not at `cal black`.
    check_ = CalCheck{CalStatus::Ok, 0, Surface::White};
    for (uint8_t s = 0; s < 2; ++s)
      if (check_.status == CalStatus::Ok && at_rail(calibrator_.white(s).mean())) check_ = CalCheck{CalStatus::NoSignal, s, Surface::White};
    return outcome_ = check_.status == CalStatus::Ok ? Outcome::White : Outcome::WhiteRefused;
  }
  if (calibrator_.black_count() < CalLimits{}.samples) return Outcome::None;
  phase_ = Phase::Idle;
  check_ = calibrator_.verify(CalLimits{}, cal);  // writes *cal only when verified
  return outcome_ = check_.status == CalStatus::Ok ? Outcome::Verified : Outcome::Refused;
}

void put_levels(Text& t, const SensorCal& c) { t.format(LM_F("%u/%u/%u"), c.white, c.black, threshold(c), 0); }

void put_calibration(Text& t, const Calibration& c) {
  t.put_flash(LM_F(" l="));
  put_levels(t, c.left);
  t.put_flash(LM_F(" r="));
  put_levels(t, c.right);
}

LM_NOINLINE void put_refusal(Text& t, const Calibrator& samples, const CalCheck& check, const CalLimits& limits) {
  const uint8_t s = check.sensor;
  const bool white = check.surface == Surface::White;
  const SurfaceAccumulator& surface = white ? samples.white(s) : samples.black(s);
  const bool contrast = check.status == CalStatus::LowContrast || check.status == CalStatus::Inverted;
  t.format(LM_F(" %s %s %s"), reinterpret_cast<Arg>(cal_status_flash_name(check.status)),
           reinterpret_cast<Arg>(s == 0 ? LM_F("left") : LM_F("right")),
           reinterpret_cast<Arg>(white || contrast ? LM_F("white") : LM_F("black")), 0);
  if (check.status == CalStatus::NoSignal) {
    t.format(LM_F("=%u (at a rail: is the sensor connected?)"), surface.mean());
  } else if (check.status == CalStatus::Noisy) {
    t.format(LM_F(" sd=%1 (need < %u)"), surface.sigma_x10(), limits.max_sigma_lsb);
  } else {
    t.format(LM_F("=%u black=%u"), samples.white(s).mean(), samples.black(s).mean());
    if (check.status == CalStatus::Inverted) t.put_flash(LM_F(" (black must read higher)"));
    else t.format(LM_F(" (need black-white >= %u)"), limits.min_contrast_lsb);
  }
  t.put_flash(LM_F("; unchanged"));
}

void CalSession::say_result(const Calibration& cal) const {
  char buf[kLineMax];
  Text t(buf, sizeof buf);
  if (outcome_ == Outcome::White) {
    const SurfaceAccumulator& l = calibrator_.white(0);
    const SurfaceAccumulator& r = calibrator_.white(1);
    t.format(LM_F("OK cal white l=%u sd=%1 r=%u sd=%1"), l.mean(), l.sigma_x10(), r.mean(), r.sigma_x10());
  } else if (outcome_ == Outcome::Verified) {
    t.put_flash(LM_F("OK cal verified"));
    put_calibration(t, cal);
    t.put_flash(save_after_ ? LM_F(" (saving)") : LM_F(" (save to keep)"));
  } else {
    t.put_flash(LM_F("ERR cal"));
    put_refusal(t, calibrator_, check_, CalLimits{});
  }
  send(t);
}

// 2 s of ticks, at least 4 so a blink can be told from a steady light (4 s
// at tick_ms 1000), at most 127 (1.27 s at tick_ms 10).
void CalSession::show_result(bool verified, uint16_t tick_ms) {
  uint16_t ticks = static_cast<uint16_t>(2000 / tick_ms);
  if (ticks > kLedTicks) ticks = kLedTicks;
  if (ticks < 4) ticks = 4;
  led_ = static_cast<uint8_t>(ticks | (verified ? 0 : kLedBlink));
}

bool CalSession::led_on(uint16_t tick_ms) const {
  if (phase_ != Phase::Idle) return true;
  const uint8_t left = led_ & kLedTicks;
  if (left == 0 || (led_ & kLedBlink) == 0) return left != 0;
  // Refused: on and off for 250 ms each (one tick each when ticks are longer),
  // counted on the countdown itself since the LED changes only once per tick.
  uint16_t half = static_cast<uint16_t>(250 / tick_ms);
  if (half == 0) half = 1;
  return ((left / half) & 1) != 0;
}

}  // namespace lm
