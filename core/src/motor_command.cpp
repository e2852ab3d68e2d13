#include "core/motor_command.h"

#include "core/fixed_point.h"

namespace lm {

MotorCommand mix(uint8_t base_pwm, int16_t u, bool steer_toward, uint8_t slowdown_pct) {
  const int32_t su = steer_toward ? -static_cast<int32_t>(u) : static_cast<int32_t>(u);
  const int32_t mag = su < 0 ? -su : su;
  const int32_t base = base_pwm - static_cast<int32_t>(base_pwm) * (mag > 255 ? 255 : mag) * slowdown_pct / 25500;
  MotorCommand c;
  c.left_pwm = static_cast<int16_t>(clamp32(base + su, 0, 255));
  c.right_pwm = static_cast<int16_t>(clamp32(base - su, 0, 255));
  c.brake = false;
  return c;
}

}  // namespace lm
