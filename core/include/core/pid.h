// Discrete PID in fixed point (paper eq. for u(k), T_s = 50 ms):
//
//   u(k) = Kp e(k) + Ki T_s sum_j e(j) + (Kd / T_s) (e(k) - e(k-1))
//
// Units: e in permille of one error unit (the paper's e in -0.5..0.5 is
// -500..500 here); gains in milli-units (Kp 4.8 -> 4800); u in PWM counts,
// limited to +-output_limit. Internally the integral is kept as the I term
// itself (Ki times the sum), in micro-PWM, so changing Ki at run time does not
// make the output jump. Its anti-windup:
//   - the clamp |sum e*T_s| <= integral_limit (paper: 50), i.e. |I| <= Ki * limit;
//   - with conditional integration on, "the integrator may shrink but not grow"
//     while |u| is at the output limit.
// All arithmetic is int32 with bounded operands (see Limits), identical on AVR
// and host; docs/fixed-point.md has the cycle counts behind that choice.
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
  // Parameter ranges for which no intermediate value can overflow int32.
  struct Limits {
    static constexpr int32_t kMaxKpMilli = 1000000;  // Kp <= 1000
    static constexpr int32_t kMaxKiMilli = 1000000;  // Ki <= 1000
    static constexpr int32_t kMaxKdMilli = 100000;   // Kd <= 100
    static constexpr int32_t kMaxIntegralLimitMilli = 1000000;  // 1000 unit-s
    static constexpr int16_t kMaxErrorPermille = 1000;
    static constexpr int32_t kMaxITermUpwm = 1000000000;  // I term never beyond 1000 PWM
  };

  // Values outside Limits are clamped into them; dt_ms is clamped to 1..1000.
  void configure(const PidGains& gains, uint16_t dt_ms, int32_t integral_limit_milli,
                 int16_t output_limit_pwm, bool conditional_integration);
  // New gains without an output bump from the integral: the stored I term is
  // kept, re-clamped to the new Ki * limit (Ki = 0 therefore drops it).
  void set_gains(const PidGains& gains);
  // Zero the integral and take e as the previous error (no derivative kick).
  void reset(int16_t error_permille);
  int16_t step(int16_t error_permille);

  int32_t i_term_upwm() const { return i_term_upwm_; }        // micro-PWM
  int32_t i_term_limit_upwm() const { return i_limit_upwm_; }
  const PidGains& gains() const { return gains_; }

 private:
  void update_i_limit();

  // Zero until configure() (no start-up code for a Pid in .bss).
  PidGains gains_{0, 0, 0};
  uint16_t dt_ms_ = 0;
  int32_t integral_limit_milli_ = 0;
  int32_t i_limit_upwm_ = 0;
  int16_t output_limit_pwm_ = 0;
  bool conditional_ = false;
  bool saturated_high_ = false;  // last output was clipped at +limit
  bool saturated_low_ = false;
  int32_t i_term_upwm_ = 0;
  int16_t prev_error_ = 0;
};

}  // namespace lm
