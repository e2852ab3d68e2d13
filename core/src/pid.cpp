#include "core/pid.h"

#include "core/compiler.h"
#include "core/fixed_point.h"

namespace lm {
namespace {

LM_NOINLINE int32_t clamp_term(int32_t v, int32_t limit) { return v < -limit ? -limit : (v > limit ? limit : v); }

}  // namespace

Gain make_gain(uint32_t num, uint32_t den) {
  uint32_t q = num / den, r = num % den;
  if (q >= 0x8000) return Gain{0x7FFF, 0};
  uint8_t shift = 0;
  // One more binary digit of num / den per pass, until 15 significant bits.
  while (q < 0x4000 && shift < 31) {
    r <<= 1;
    q <<= 1;
    if (r >= den) {
      r -= den;
      q |= 1;
    }
    ++shift;
  }
  return Gain{static_cast<uint16_t>(q), shift};
}

int32_t apply_gain(const Gain& g, int16_t x) {
  return (static_cast<int32_t>(g.mantissa) * x) >> g.shift;
}

void Pid::configure(const PidGains& gains, uint16_t dt_ms, int32_t integral_limit_milli,
                    int16_t output_limit_pwm, bool conditional_integration) {
  const uint16_t dt = dt_ms == 0 ? 1 : (dt_ms > 1000 ? 1000 : dt_ms);
  output_limit_ = static_cast<uint8_t>(output_limit_pwm < 0 ? 0 : (output_limit_pwm > 255 ? 255 : output_limit_pwm));
  conditional_ = conditional_integration ? 1 : 0;
  const uint32_t kp = static_cast<uint32_t>(clamp32(gains.kp_milli, 0, Limits::kMaxKpMilli));
  const uint32_t ki = static_cast<uint32_t>(clamp32(gains.ki_milli, 0, Limits::kMaxKiMilli));
  const uint32_t kd = static_cast<uint32_t>(clamp32(gains.kd_milli, 0, Limits::kMaxKdMilli));
  // Per permille of error, in 1/256 PWM: Kp = kp_milli * 256 / 1e6,
  // Ki T_s = ki_milli * dt_ms * 256 / 1e9, Kd / T_s = kd_milli * 256 / (1000 dt_ms).
  kp_ = make_gain(kp * 4, 15625);
  ki_dt_ = make_gain(ki * dt, 3906250);
  kd_dt_ = make_gain(kd * 32, static_cast<uint32_t>(dt) * 125);
  // |I| <= Ki * limit = ki_milli * limit_milli * 4 / 15625 (1/256 PWM), exact:
  // with b = 15625 b1 + b0 and ki = 15625 a1 + a0 no partial product passes 2^31.
  const uint32_t b = static_cast<uint32_t>(clamp32(integral_limit_milli, 0, Limits::kMaxIntegralLimitMilli)) * 4;
  const uint32_t b1 = b / 15625, b0 = b % 15625, a1 = ki / 15625, a0 = ki % 15625;
  i_limit_ = static_cast<int32_t>(ki * b1 + a1 * b0 + a0 * b0 / 15625);  // <= 2.56e8
  i_term_ = clamp_term(i_term_, i_limit_);
}

void Pid::reset(int16_t error_permille) {
  i_term_ = 0;
  prev_error_ = error_permille;
  saturated_high_ = saturated_low_ = 0;
}

LM_NOCLONE int16_t Pid::step(int16_t error_permille) {
  const int16_t e = static_cast<int16_t>(
      clamp32(error_permille, -Limits::kMaxErrorPermille, Limits::kMaxErrorPermille));

  const int32_t inc = apply_gain(ki_dt_, e);
  const bool blocked = conditional_ && ((inc > 0 && saturated_high_) || (inc < 0 && saturated_low_));
  if (!blocked) i_term_ = clamp_term(i_term_ + inc, i_limit_);

  const int32_t d = apply_gain(kd_dt_, static_cast<int16_t>(e - prev_error_));
  prev_error_ = e;
  const int32_t u = apply_gain(kp_, e) + i_term_ + d;
  const int32_t lim = static_cast<int32_t>(output_limit_) << kFracBits;
  saturated_high_ = u >= lim ? 1 : 0;
  saturated_low_ = u <= -lim ? 1 : 0;
  const int32_t limited = clamp_term(u, lim);
  // Round half away from zero, the same on both targets.
  const int32_t half = 1 << (kFracBits - 1);
  return static_cast<int16_t>(limited >= 0 ? (limited + half) >> kFracBits : -((-limited + half) >> kFracBits));
}

}  // namespace lm
