#include "core/line_estimator.h"

#include "core/compiler.h"
#include "core/fixed_point.h"

namespace lm {

uint16_t blackness_scale(const SensorCal& cal) {
  const int16_t span = static_cast<int16_t>(cal.black - cal.white);
  return span >= 4 ? static_cast<uint16_t>(256000UL / static_cast<uint16_t>(span)) : 0;
}

uint16_t blackness_permille(uint16_t adc, const SensorCal& cal, uint16_t scale) {
  if (scale == 0) return adc > threshold(cal) ? 1000 : 0;  // unusable levels: fall back to binary
  if (adc <= cal.white) return 0;
  if (adc >= cal.black) return 1000;
  // (adc - white) < span, so the product stays below 1000 * 2^8.
  return static_cast<uint16_t>((static_cast<uint32_t>(adc - cal.white) * scale) >> 8);
}

static uint8_t ticks_of(uint16_t ms, uint16_t tick_ms) {
  const uint16_t t = static_cast<uint16_t>(ms / (tick_ms == 0 ? 1 : tick_ms));
  return t > 255 ? 255 : (t == 0 ? 1 : static_cast<uint8_t>(t));
}

LM_NOINLINE void LineEstimator::configure(LineMode mode, const Calibration& cal, uint16_t tick_ms, uint8_t base_pwm) {
  mode_ = mode;
  // x (255 / base)^2, at most kBetweenMaxMs; each step clamped to 255 ticks, so x 255 fits 16 bits.
  const uint8_t most = ticks_of(kBetweenMaxMs, tick_ms);
  const uint8_t base = base_pwm == 0 ? 1 : base_pwm;
  uint16_t between = ticks_of(kBetweenMs, tick_ms);
  for (uint8_t k = 0; k < 2; ++k) {
    between = static_cast<uint16_t>(between * kBetweenPwm / base);
    if (between > most) between = most;
  }
  between_limit_ = static_cast<uint8_t>(between);
  start_limit_ = ticks_of(kStartMs, tick_ms);
  cal_ = &cal;
  scale_l_ = blackness_scale(cal.left);
  scale_r_ = blackness_scale(cal.right);
}

void LineEstimator::reset() {
  forget();
  tracked_ = true;  // placed on the line: it is between the sensors
  confirmed_ = false;
}

void LineEstimator::forget() {
  tracked_ = false;
  in_contact_ = false;
  from_outside_ = false;
  falling_ = false;
  last_side_ = 0;
  peak_ = 0;
  between_ = 0;
}

LineReading LineEstimator::update(uint16_t left_adc, uint16_t right_adc) {
  return mode_ == LineMode::Binary ? update_binary(left_adc, right_adc)
                                   : update_weighted(left_adc, right_adc);
}

LineReading LineEstimator::update_binary(uint16_t left_adc, uint16_t right_adc) const {
  const bool s_l = left_adc > threshold(cal_->left);
  const bool s_r = right_adc > threshold(cal_->right);
  LineReading r;
  r.error_permille = static_cast<int16_t>((static_cast<int16_t>(s_l) - static_cast<int16_t>(s_r)) * 500);
  r.seen = s_l || s_r;
  return r;
}

LineReading LineEstimator::update_weighted(uint16_t left_adc, uint16_t right_adc) {
  LineReading r;
  const uint16_t black_l = blackness_permille(left_adc, cal_->left, scale_l_);
  const uint16_t black_r = blackness_permille(right_adc, cal_->right, scale_r_);

  if (black_l >= kSeenPermille || black_r >= kSeenPermille) {
    r.error_permille = static_cast<int16_t>((static_cast<int16_t>(black_l) - static_cast<int16_t>(black_r)) / 2);
    r.seen = true;
    const int8_t side = r.error_permille > 0 ? 1 : (r.error_permille < 0 ? -1 : 0);
    const uint16_t level = side > 0 ? black_l : (side < 0 ? black_r : 0);
    if (!in_contact_ || side != last_side_) {  // the line has just come under this sensor
      // From beyond it: lost on this side and back. Lost on the other side and
      // now here means it swept across the gap: it comes from the gap.
      from_outside_ = !tracked_ && side == last_side_;
      peak_ = 0;
      falling_ = false;
    }
    if (level > peak_) peak_ = level;
    else if (level + kFallPermille < peak_) falling_ = true;
    if (side != 0) {
      const bool past_middle = peak_ >= kOverPermille;
      // From outside: full scale until the line has crossed the sensor's middle,
      // then its inner edge as read. From the gap: as read until the middle,
      // then full scale (it is sliding outward).
      const bool hold = from_outside_ ? !(past_middle && falling_) : past_middle;
      if (hold) r.error_permille = static_cast<int16_t>(side * 500);
    }
    last_side_ = side;
    in_contact_ = true;
    tracked_ = true;
    confirmed_ = true;
    between_ = 0;
    return r;
  }

  // Both sensors white: the line left the last sensor inward (between) or outward (lost).
  in_contact_ = false;
  const bool past_middle = peak_ >= kOverPermille;
  const bool went_out = last_side_ != 0 && (from_outside_ ? !past_middle : past_middle);
  // Back from outside and gone inward: most likely between, but a line the
  // robot cannot turn fast enough for (a hairpin at speed) leaves outward
  // the same way. Keep a little of the turn toward it, and if no sensor sees
  // it within kBackMs it was outside: lost, turn harder (start_limit_: the
  // same 300 ms).
  const uint8_t limit = confirmed_ && !from_outside_ ? between_limit_ : start_limit_;
  if (tracked_ && !went_out && between_ < limit) {
    r.error_permille = from_outside_ ? static_cast<int16_t>(last_side_ * kBackPermille) : 0;
    r.seen = true;
    // A sensor grey with the line's edge: it is still there, between them.
    if (confirmed_ && (black_l >= kNearPermille || black_r >= kNearPermille)) between_ = 0;
    else ++between_;
    return r;
  }
  tracked_ = false;  // lost: beyond the sensor, so turn harder than for a line under it
  r.error_permille = static_cast<int16_t>(last_side_ * kLostPermille);
  r.seen = false;
  return r;
}

}  // namespace lm
