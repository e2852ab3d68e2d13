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
  save_after_ = save_after;
  led_ = 0;  // an earlier result no longer shows
}

CalSession::Outcome CalSession::add(const uint16_t* left, const uint16_t* right, uint8_t n, Calibration* cal,
                                    uint16_t tick_ms) {
  if (phase_ == Phase::Idle) return Outcome::None;
  const bool white = phase_ == Phase::White;
  for (uint8_t i = 0; i < n; ++i) {
    if (white) calibrator_.add_white(left[i], right[i]);
    else calibrator_.add_black(left[i], right[i]);
  }
  if (white) {
    if (!white_done()) return Outcome::None;
    phase_ = Phase::Idle;
    const SurfaceAccumulator& l = calibrator_.white(0);
    const SurfaceAccumulator& r = calibrator_.white(1);
    say(LM_F("OK cal white l=%u sd=%1 r=%u sd=%1"), l.mean(), l.sigma_x10(), r.mean(), r.sigma_x10());
    return Outcome::White;
  }
  if (!black_done()) return Outcome::None;
  phase_ = Phase::Idle;
  const bool verified = finish_black(cal);
  show_result(verified, tick_ms);
  return verified ? Outcome::Verified : Outcome::Refused;
}

static void put_levels(Text& t, const char* side, const SensorCal& c) {
  t.format(LM_F("%s=%u/%u/%u"), reinterpret_cast<Arg>(side), c.white, c.black, c.threshold);
}

LM_NOCLONE bool CalSession::finish_black(Calibration* cal) {
  const CalLimits limits;
  Calibration result = *cal;
  const CalCheck check = calibrator_.verify(limits, &result);
  char buf[kLineMax];
  Text t(buf, sizeof buf);
  if (check.status == CalStatus::Ok) {
    *cal = result;
    t.put_flash(LM_F("OK cal verified "));
    put_levels(t, LM_F("l"), result.left);
    put_levels(t.put(' '), LM_F("r"), result.right);
    t.put_flash(save_after_ ? LM_F(" (saving)") : LM_F(" (save to keep)"));
    send(t);
    return true;
  }
  const uint8_t s = check.sensor;
  const bool white = check.surface == Surface::White;
  const SurfaceAccumulator& surface = white ? calibrator_.white(s) : calibrator_.black(s);
  t.format(LM_F("ERR cal %s %s"), reinterpret_cast<Arg>(cal_status_flash_name(check.status)),
           reinterpret_cast<Arg>(s == 0 ? LM_F("left") : LM_F("right")));
  if (check.status == CalStatus::Noisy) {
    t.format(LM_F(" %s sd=%1 (need < %u)"), reinterpret_cast<Arg>(white ? LM_F("white") : LM_F("black")),
             surface.sigma_x10(), limits.max_sigma_lsb, 0);
  } else {
    t.format(LM_F(" white=%u black=%u"), calibrator_.white(s).mean(), calibrator_.black(s).mean());
    if (check.status == CalStatus::Inverted) t.put_flash(LM_F(" (black must read higher)"));
    else t.format(LM_F(" (need black-white >= %u)"), limits.min_contrast_lsb);
  }
  t.put_flash(LM_F("; unchanged"));
  send(t);
  return false;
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
