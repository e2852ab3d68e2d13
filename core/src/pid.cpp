#include "core/pid.h"

#include "core/fixed_point.h"

namespace lm {

void Pid::configure(const PidGains& gains, uint16_t dt_ms, int32_t integral_limit_milli,
                    int16_t output_limit_pwm, bool conditional_integration) {
  dt_ms_ = dt_ms == 0 ? 1 : (dt_ms > 1000 ? 1000 : dt_ms);
  integral_limit_milli_ = clamp32(integral_limit_milli, 0, Limits::kMaxIntegralLimitMilli);
  output_limit_pwm_ = output_limit_pwm < 0 ? 0 : output_limit_pwm;
  conditional_ = conditional_integration;
  set_gains(gains);
}

void Pid::set_gains(const PidGains& gains) {
  gains_.kp_milli = clamp32(gains.kp_milli, 0, Limits::kMaxKpMilli);
  gains_.ki_milli = clamp32(gains.ki_milli, 0, Limits::kMaxKiMilli);
  gains_.kd_milli = clamp32(gains.kd_milli, 0, Limits::kMaxKdMilli);
  update_i_limit();
}

void Pid::update_i_limit() {
  // |I| <= Ki * limit; micro-PWM = ki_milli * limit_milli. Past 1000 PWM the
  // bound cannot matter (the output is limited long before), so saturate there.
  const int32_t ki = gains_.ki_milli;
  const int32_t lim = integral_limit_milli_;
  if (ki == 0 || lim == 0) {
    i_limit_upwm_ = 0;
  } else if (lim > Limits::kMaxITermUpwm / ki) {
    i_limit_upwm_ = Limits::kMaxITermUpwm;
  } else {
    i_limit_upwm_ = ki * lim;
  }
  i_term_upwm_ = clamp32(i_term_upwm_, -i_limit_upwm_, i_limit_upwm_);
}

void Pid::reset(int16_t error_permille) {
  i_term_upwm_ = 0;
  prev_error_ = error_permille;
  saturated_high_ = saturated_low_ = false;
}

int16_t Pid::step(int16_t error_permille) {
  const int32_t e = clamp32(error_permille, -Limits::kMaxErrorPermille, Limits::kMaxErrorPermille);

  // I: Ki * e * T_s in micro-PWM, computed in two parts to stay inside int32.
  const int32_t ki_e = gains_.ki_milli * e;  // |.| <= 1e9
  const int32_t inc = (ki_e / 1000) * dt_ms_ + (ki_e % 1000) * dt_ms_ / 1000;
  const bool blocked = conditional_ && ((inc > 0 && saturated_high_) || (inc < 0 && saturated_low_));
  if (!blocked && gains_.ki_milli != 0) {
    i_term_upwm_ = clamp32(i_term_upwm_ + inc, -i_limit_upwm_, i_limit_upwm_);
  }

  const int32_t p_mpwm = gains_.kp_milli * e / 1000;
  const int32_t d_mpwm = gains_.kd_milli * (e - prev_error_) / dt_ms_;
  prev_error_ = static_cast<int16_t>(e);

  const int32_t u_mpwm = p_mpwm + i_term_upwm_ / 1000 + d_mpwm;
  const int32_t u = div_round(u_mpwm, 1000);
  saturated_high_ = u >= output_limit_pwm_;
  saturated_low_ = u <= -output_limit_pwm_;
  return static_cast<int16_t>(clamp32(u, -output_limit_pwm_, output_limit_pwm_));
}

}  // namespace lm
