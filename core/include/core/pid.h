// Discrete PID (paper eq. for u(k), T_s = 50 ms):
//
//   u(k) = Kp e(k) + Ki T_s sum_j e(j) + (Kd / T_s) (e(k) - e(k-1))
//
// Interface in the firmware's integer units: e in permille of one error unit
// (the paper's e in -0.5..0.5 is -500..500 here), gains in milli-units (Kp 4.8
// -> 4800), u in PWM counts limited to +-output_limit. Inside, single-precision
// float: on the ATmega328P a step costs ~1500 cycles this way against ~4500
// for the int32 version it replaced (six 32-bit divisions); docs/fixed-point.md
// has the measurements. configure() folds T_s into the gains, so step() has no
// division at all. Host and AVR round float alike (IEEE single, no FMA), and
// tests/sim/core_vectors_test.cpp checks they agree bit for bit.
//
// The integral is kept as the I term itself (Ki T_s sum e, in PWM), so a new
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

class Pid {
 public:
  struct Limits {
    static constexpr int32_t kMaxKpMilli = 1000000;  // Kp <= 1000
    static constexpr int32_t kMaxKiMilli = 1000000;  // Ki <= 1000
    static constexpr int32_t kMaxKdMilli = 100000;   // Kd <= 100
    static constexpr int32_t kMaxIntegralLimitMilli = 1000000;  // 1000 unit-s
    static constexpr int16_t kMaxErrorPermille = 1000;
  };

  // Values outside Limits are clamped into them; dt_ms is clamped to 1..1000.
  void configure(const PidGains& gains, uint16_t dt_ms, int32_t integral_limit_milli,
                 int16_t output_limit_pwm, bool conditional_integration);
  // New gains without an output bump from the integral: the stored I term is
  // kept, re-clamped to the changed Ki * limit (Ki = 0 therefore drops it).
  void set_gains(const PidGains& gains);
  // Zero the integral and take e as the previous error (no derivative kick).
  void reset(int16_t error_permille);
  // The error jumped for a reason that is not motion (the line found again
  // after a loss): take it as the previous error so D does not kick; I is kept.
  void rebase(int16_t error_permille) { prev_error_ = error_permille; }
  int16_t step(int16_t error_permille);

  float i_term_pwm() const { return i_term_; }
  float i_term_limit_pwm() const { return i_limit_; }
  float kp_per_permille() const { return kp_; }

 private:
  float dt_s_ = 0;
  float integral_limit_ = 0;  // unit error-seconds
  float kp_ = 0;              // PWM per permille
  float ki_dt_ = 0;           // PWM per permille per step (Ki T_s)
  float kd_dt_ = 0;           // PWM per permille change (Kd / T_s)
  float i_limit_ = 0;         // PWM
  int16_t output_limit_ = 0;
  bool conditional_ = false;
  bool saturated_high_ = false;
  bool saturated_low_ = false;
  float i_term_ = 0;
  int16_t prev_error_ = 0;
};

}  // namespace lm
