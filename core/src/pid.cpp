#include "core/pid.h"

#include "core/fixed_point.h"

namespace lm {
namespace {

float clampf(float v, float lo, float hi) { return v < lo ? lo : (v > hi ? hi : v); }

}  // namespace

void Pid::configure(const PidGains& gains, uint16_t dt_ms, int32_t integral_limit_milli,
                    int16_t output_limit_pwm, bool conditional_integration) {
  const uint16_t dt = dt_ms == 0 ? 1 : (dt_ms > 1000 ? 1000 : dt_ms);
  dt_s_ = static_cast<float>(dt) * 0.001f;
  integral_limit_ = static_cast<float>(clamp32(integral_limit_milli, 0, Limits::kMaxIntegralLimitMilli)) * 0.001f;
  output_limit_ = output_limit_pwm < 0 ? 0 : output_limit_pwm;
  conditional_ = conditional_integration;
  set_gains(gains);
}

void Pid::set_gains(const PidGains& gains) {
  // Gains per permille of error (milli-unit gains times 1e-6).
  kp_ = static_cast<float>(clamp32(gains.kp_milli, 0, Limits::kMaxKpMilli)) * 1e-6f;
  const float ki = static_cast<float>(clamp32(gains.ki_milli, 0, Limits::kMaxKiMilli)) * 1e-6f;
  ki_dt_ = ki * dt_s_;
  kd_dt_ = static_cast<float>(clamp32(gains.kd_milli, 0, Limits::kMaxKdMilli)) * 1e-6f / dt_s_;
  i_limit_ = ki * 1000.0f * integral_limit_;  // Ki (per unit) * limit (unit-s)
  i_term_ = clampf(i_term_, -i_limit_, i_limit_);
}

void Pid::reset(int16_t error_permille) {
  i_term_ = 0;
  prev_error_ = error_permille;
  saturated_high_ = saturated_low_ = false;
}

int16_t Pid::step(int16_t error_permille) {
  const int16_t e = static_cast<int16_t>(
      clamp32(error_permille, -Limits::kMaxErrorPermille, Limits::kMaxErrorPermille));
  const float ef = static_cast<float>(e);

  const float inc = ki_dt_ * ef;
  const bool blocked = conditional_ && ((inc > 0 && saturated_high_) || (inc < 0 && saturated_low_));
  if (!blocked) i_term_ = clampf(i_term_ + inc, -i_limit_, i_limit_);

  const float d = kd_dt_ * static_cast<float>(e - prev_error_);
  prev_error_ = e;
  const float u = kp_ * ef + i_term_ + d;
  const float lim = static_cast<float>(output_limit_);
  saturated_high_ = u >= lim;
  saturated_low_ = u <= -lim;
  const float limited = clampf(u, -lim, lim);
  // Round half away from zero, the same on both targets.
  return static_cast<int16_t>(limited >= 0 ? limited + 0.5f : limited - 0.5f);
}

}  // namespace lm
