// Discrete PID (paper eq. for u(k), T_s = 50 ms):
//
//   u(k) = Kp e(k) + Ki T_s sum_j e(j) + (Kd / T_s) (e(k) - e(k-1))
//
// Interface in the firmware's integer units: e in permille of one error unit
// (the paper's e in -0.5..0.5 is -500..500 here), gains in milli-units (Kp 4.8
// -> 4800), u in PWM counts limited to +-output_limit. Inside, integers only:
// configure() turns each gain, with T_s folded in, into a 15-bit mantissa and
// a shift (lm::Gain), so step() is three 16x16 -> 32-bit multiplies and
// shifts, with no division and no float (docs/fixed-point.md has the cycles).
// The sum is kept in 1/256 PWM, so host and AVR give identical outputs.
//
// The integral is kept as the I term itself (Ki T_s sum e, in PWM), so a changed
// Ki does not make the output jump. Anti-windup:
//   - the clamp |sum e T_s| <= integral_limit (paper: 50), i.e. |I| <= Ki * limit;
//   - with conditional integration on, "the integrator may shrink but not grow"
//     while |u| is at the output limit.
//
//   lm::Pid pid;
//   pid.configure({4800, 22000, 180}, 50, 50000, 255, false);
//   pid.reset(e0);
//   int16_t u = pid.step(e);   // then v_L, v_R = clip(base -+ u)
#pragma once
#include <stdint.h>

namespace lm {

struct PidGains {
  int32_t kp_milli;
  int32_t ki_milli;
  int32_t kd_milli;
};

// A non-negative factor as mantissa / 2^shift (mantissa < 2^15): num / den
// to 15 significant bits. x * gain costs one 16x16 multiply and a shift.
struct Gain {
  uint16_t mantissa;
  uint8_t shift;
};
Gain make_gain(uint32_t num, uint32_t den);  // den > 0; values >= 2^15 saturate
int32_t apply_gain(const Gain& g, int16_t x);  // x * g, rounded toward -infinity

class Pid {
 public:
  struct Limits {
    static constexpr int32_t kMaxKpMilli = 1000000;  // Kp <= 1000
    static constexpr int32_t kMaxKiMilli = 1000000;  // Ki <= 1000
    static constexpr int32_t kMaxKdMilli = 100000;   // Kd <= 100
    static constexpr int32_t kMaxIntegralLimitMilli = 1000000;  // 1000 unit-s
    static constexpr int16_t kMaxErrorPermille = 1000;
  };
  static constexpr uint8_t kFracBits = 8;  // the sum is in 1/256 PWM

  // Values outside Limits are clamped into them; dt_ms is clamped to 1..1000,
  // the output limit to 0..255.
  // Safe while running: changed gains cause no output bump from the integral, as
  // the stored I term is kept, re-clamped to the changed Ki * limit (Ki = 0
  // therefore drops it).
  void configure(const PidGains& gains, uint16_t dt_ms, int32_t integral_limit_milli,
                 int16_t output_limit_pwm, bool conditional_integration);
  // Zero the integral and take e as the previous error (no derivative kick).
  void reset(int16_t error_permille);
  // The error jumped for a reason that is not motion (the line found again
  // after a loss): take it as the previous error so D does not kick; I is kept.
  void rebase(int16_t error_permille) { prev_error_ = error_permille; }
  int16_t step(int16_t error_permille);

  // For tests and tools (host): the terms in PWM.
  int32_t i_term_q8() const { return i_term_; }  // 1/256 PWM
  float i_term_pwm() const { return static_cast<float>(i_term_) / (1 << kFracBits); }
  float i_term_limit_pwm() const { return static_cast<float>(i_limit_) / (1 << kFracBits); }
  float kp_per_permille() const {
    return static_cast<float>(kp_.mantissa) / static_cast<float>(1UL << kp_.shift) / (1 << kFracBits);
  }

 private:
  Gain kp_{};     // 1/256 PWM per permille
  Gain ki_dt_{};  // 1/256 PWM per permille and step (Ki T_s)
  Gain kd_dt_{};  // 1/256 PWM per permille change (Kd / T_s)
  int32_t i_limit_ = 0;  // 1/256 PWM
  int32_t i_term_ = 0;   // 1/256 PWM
  uint8_t output_limit_ = 0;
  int16_t prev_error_ = 0;
  uint8_t conditional_ : 1;
  uint8_t saturated_high_ : 1;
  uint8_t saturated_low_ : 1;

 public:
  constexpr Pid() : conditional_(0), saturated_high_(0), saturated_low_(0) {}
};

}  // namespace lm
