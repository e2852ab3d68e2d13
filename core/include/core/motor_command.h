// What the core asks of the motors each tick, and the paper's mixing
// v_L, v_R = clip(v_base +- u, 0, 255).
//
//   lm::MotorCommand cmd = lm::mix(150, u, /*steer_toward=*/true);
//   // cmd.left_pwm = clip(150 - u), cmd.right_pwm = clip(150 + u)
#pragma once
#include <stdint.h>

namespace lm {

// Duty per side in -255..255: > 0 forward, < 0 reverse, 0 off. With brake set
// both bridges short their motor (L298N "fast motor stop") and duties are 0.
struct MotorCommand {
  int16_t left_pwm;
  int16_t right_pwm;
  bool brake;
};

inline bool operator==(const MotorCommand& a, const MotorCommand& b) {
  return a.left_pwm == b.left_pwm && a.right_pwm == b.right_pwm && a.brake == b.brake;
}

constexpr MotorCommand kCoast{0, 0, false};
constexpr MotorCommand kBrake{0, 0, true};

// v_L = clip(base + s*u, 0, 255), v_R = clip(base - s*u, 0, 255) with s = -1
// when steer_toward (e > 0 = line left slows the left wheel), s = +1 as printed.
// slowdown_pct > 0 lowers base in proportion to |u| (slower in tight turns):
// base' = base * (1 - slowdown_pct/100 * |u|/255).
MotorCommand mix(uint8_t base_pwm, int16_t u, bool steer_toward, uint8_t slowdown_pct = 0);

}  // namespace lm
