#include "core/sensor_watch.h"

namespace lm {
namespace {

uint8_t ticks_of(uint16_t ms, uint16_t tick_ms) {
  const uint16_t t = static_cast<uint16_t>(ms / (tick_ms == 0 ? 1 : tick_ms));
  return t > 31 ? 31 : (t < 1 ? 1 : static_cast<uint8_t>(t));  // x8 still fits a byte
}

}  // namespace

void SensorWatch::configure(uint16_t tick_ms) { quarter_ = ticks_of(250, tick_ms); }

void SensorWatch::reset() {
  s_[0] = s_[1] = Side{0xFFFF, 0, 0, 0, 0, 0};
  window_ = steering_ = sonar_ = 0;
  loss_left_ = 0;
}

Fault SensorWatch::side(Side& s, const uint16_t* v, uint8_t n, bool turning, uint8_t index) {
  uint16_t lo = 0xFFFF, hi = 0;
  for (uint8_t i = 0; i < n; ++i) {
    if (v[i] < lo) lo = v[i];
    if (v[i] > hi) hi = v[i];
  }
  const bool rail = n > 0 && (lo >= kRailHigh || hi <= kRailLow);
  s.rail = rail ? static_cast<uint8_t>(s.rail + (s.rail < 255)) : 0;
  s.noisy = static_cast<uint8_t>(((s.noisy << 1) | (n > 0 && hi - lo >= kNoisySpread)) & 0x1F);
  const bool flat = n > 0 && lo == hi && static_cast<uint8_t>(lo) == s.last_lsb;
  s.flat = flat ? static_cast<uint8_t>(s.flat + (s.flat < 255)) : 0;
  s.last_lsb = static_cast<uint8_t>(lo);
  if (turning && n > 0) {
    if (lo < s.lo) s.lo = lo;
    if (hi > s.hi) s.hi = hi;
  }
  const uint8_t noisy = static_cast<uint8_t>((s.noisy & 1) + ((s.noisy >> 1) & 1) + ((s.noisy >> 2) & 1) +
                                             ((s.noisy >> 3) & 1) + ((s.noisy >> 4) & 1));
  if (s.rail >= quarter_) return static_cast<Fault>(static_cast<uint8_t>(Fault::LeftRail) + index);
  if (noisy >= 3) return static_cast<Fault>(static_cast<uint8_t>(Fault::LeftNoisy) + index);
  if (s.flat >= static_cast<uint8_t>(quarter_ * 2)) return static_cast<Fault>(static_cast<uint8_t>(Fault::LeftStuck) + index);
  return Fault::None;
}

// At the end of a second of turning, while the partner swung: a sensor black
// all along, or one that stayed put. (A partner that did not swing: a plain
// floor, or a curve the turn matches with the line held under one sensor.)
Fault SensorWatch::stuck(const Calibration& cal) const {
  if (s_[0].hi < s_[0].lo || s_[1].hi < s_[1].lo) return Fault::None;  // no turning sample
  const uint16_t range_l = static_cast<uint16_t>(s_[0].hi - s_[0].lo), range_r = static_cast<uint16_t>(s_[1].hi - s_[1].lo);
  if (range_r >= kSwing && (s_[0].lo >= threshold(cal.left) || range_l <= 1)) return Fault::LeftStuck;
  if (range_l >= kSwing && (s_[1].lo >= threshold(cal.right) || range_r <= 1)) return Fault::RightStuck;
  return Fault::None;
}

Fault SensorWatch::tick(const uint16_t* left, const uint16_t* right, uint8_t n, const Calibration& cal, int16_t u_pwm,
                        uint8_t flags, uint8_t pings, uint8_t faulted_pings) {
  const bool turning = (flags & kTurning) != 0;
  if (turning) ++window_;
  // A leaky count: each loss adds a window's ticks, each tick takes one away;
  // above kLosses - 1 windows' worth, kLosses came within one window.
  const uint16_t window = static_cast<uint16_t>(quarter_ * (kLossWindowMs / 250));
  if (loss_left_ != 0) --loss_left_;
  if (flags & kLost) loss_left_ = static_cast<uint16_t>(loss_left_ + window);
  Fault f = side(s_[0], left, n, turning, 0);
  if (f == Fault::None) f = side(s_[1], right, n, turning, 1);
  if (window_ >= static_cast<uint8_t>(quarter_ * 4)) {  // the window is full: judge it, start the next
    if (f == Fault::None) f = stuck(cal);
    window_ = 0;
    s_[0].lo = s_[1].lo = 0xFFFF;
    s_[0].hi = s_[1].hi = 0;
  }
  const bool limit = (flags & kFollowing) && (u_pwm >= 255 || u_pwm <= -255);
  steering_ = limit ? static_cast<uint8_t>(steering_ + (steering_ < 255)) : 0;
  if (faulted_pings < pings) sonar_ = 0;  // an answered ping ends the run
  else if (sonar_ < 255 - faulted_pings) sonar_ = static_cast<uint8_t>(sonar_ + faulted_pings);
  if (f != Fault::None) return f;
  if (steering_ >= static_cast<uint8_t>(quarter_ * 8)) return Fault::Steering;
  if (sonar_ >= kSilentPings) return Fault::Sonar;
  if (loss_left_ > static_cast<uint16_t>(window * (kLosses - 1))) return Fault::Losses;
  return Fault::None;
}

}  // namespace lm
