#include "core/robot_model.h"

#include "core/compiler.h"
#include "core/fixed_point.h"

namespace lm {
namespace {

// Ticks for `amount` at `rate` units per second; 0xFFFF if it never gets there.
LM_NOINLINE uint16_t ticks_for(uint32_t amount, int32_t rate_per_s, uint16_t tick_ms) {
  if (amount == 0) return 0;
  if (rate_per_s <= 0) return 0xFFFF;
  const uint32_t per_tick_x1000 = static_cast<uint32_t>(rate_per_s) * (tick_ms == 0 ? 1 : tick_ms);
  const uint32_t t = (amount * 1000 + per_tick_x1000 / 2) / per_tick_x1000;  // amount <= 65535: no overflow
  return t > 0xFFFE ? 0xFFFE : (t == 0 ? 1 : static_cast<uint16_t>(t));
}

}  // namespace

int32_t spin_rate_deg_s(const Robot& r, uint8_t pwm) {
  const int32_t w1 = r.spin_slow_ms ? 360000L / r.spin_slow_ms : 0;
  const int32_t w2 = r.spin_fast_ms ? 360000L / r.spin_fast_ms : 0;
  const int32_t dp = static_cast<int32_t>(r.cal_fast_pwm) - r.cal_pwm;
  const int32_t w = dp == 0 ? w1 : w1 + (w2 - w1) * (static_cast<int32_t>(pwm) - r.cal_pwm) / dp;
  return w < 0 ? 0 : w;
}

uint16_t turn_ticks(const Robot& r, uint16_t deg, uint8_t pwm, uint16_t tick_ms) {
  return ticks_for(deg, spin_rate_deg_s(r, pwm), tick_ms);
}

uint16_t move_ticks(const Robot& r, uint16_t mm, uint8_t pwm, uint16_t tick_ms) {
  // v = w pi/180 track/2 = w track 355 / (360 * 113) mm/s (pi ~ 355/113).
  // w is capped at 10000 deg/s (28 turns a second, far past any robot) so the
  // product fits int32 whatever `set` allowed.
  const int32_t w = spin_rate_deg_s(r, pwm);
  const int32_t v = (w > 10000 ? 10000 : w) * r.wheel_track_mm * 355 / 40680;
  return ticks_for(mm, v, tick_ms);
}

MotorCommand trimmed(const Robot& r, MotorCommand c) {
  const int32_t t = r.trim_permille;
  c.left_pwm = clamp16(static_cast<int16_t>(c.left_pwm - c.left_pwm * t / 2000), -255, 255);
  c.right_pwm = clamp16(static_cast<int16_t>(c.right_pwm + c.right_pwm * t / 2000), -255, 255);
  return c;
}

int16_t trim_from_wheels(uint32_t left_sum, uint32_t right_sum) {
  // 2000 x the total must fit int32: below 2^20, or 2^24 scaled down once (robot_model.h).
  if (left_sum + right_sum >= (1UL << 20)) {
    left_sum >>= 4;
    right_sum >>= 4;
  }
  const int32_t total = static_cast<int32_t>(left_sum + right_sum);
  if (total == 0) return 0;
  const int32_t t = 2000L * (static_cast<int32_t>(right_sum) - static_cast<int32_t>(left_sum)) / total;
  return static_cast<int16_t>(clamp32(t, -500, 500));
}

}  // namespace lm
