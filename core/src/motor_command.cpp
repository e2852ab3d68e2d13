#include "core/motor_command.h"

#include "core/fixed_point.h"

namespace lm {

MotorCommand mix(uint8_t base_pwm, int16_t u, bool steer_toward, uint8_t slowdown_pct) {
  const int16_t su = clamp16(steer_toward ? static_cast<int16_t>(-u) : u, -511, 511);
  const uint16_t mag = static_cast<uint16_t>(su < 0 ? -su : su);
  // 16-bit steps (the AVR has no divider): slow = pct * |u| / 255 <= 100, then base * slow / 100.
  const uint16_t slow = static_cast<uint16_t>((mag > 255 ? 255 : mag) * slowdown_pct) / 255;
  const int16_t base = static_cast<int16_t>(base_pwm - static_cast<uint16_t>(base_pwm * slow) / 100);
  MotorCommand c;
  c.left_pwm = clamp16(static_cast<int16_t>(base + su), 0, 255);
  c.right_pwm = clamp16(static_cast<int16_t>(base - su), 0, 255);
  c.brake = false;
  return c;
}

}  // namespace lm
