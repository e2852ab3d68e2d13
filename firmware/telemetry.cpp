#include "telemetry.h"

#include "hal/progmem.h"
#include "names.h"

namespace lm {
namespace {

LM_FLASH_STRING(kHeader, "t_ms,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,state,seen,err,u,pwm_l,pwm_r,dir\n");
LM_FLASH_STRING(kNone, "none");
LM_FLASH_STRING(kNoResp, "noresp");
LM_FLASH_STRING(kStuck, "stuck");
LM_FLASH_STRING(kTooClose, "<20");
LM_FLASH_STRING(kTooFar, ">4000");
LM_FLASH_STRING(kFault, "fault");

void put_echo(Text& out, const EchoSample& e) {
  switch (e.status) {
    case EchoStatus::Ok: out.put_u32(e.width_us); break;
    case EchoStatus::NoEcho: out.put_flash(kNone); break;
    case EchoStatus::NoResponse: out.put_flash(kNoResp); break;
    case EchoStatus::StuckHigh: out.put_flash(kStuck); break;
  }
}

void put_range(Text& out, const Range& r) {
  switch (r.status) {
    case RangeStatus::Ok: out.put_u32(r.distance_mm); break;
    case RangeStatus::TooClose: out.put_flash(kTooClose); break;
    case RangeStatus::TooFar: out.put_flash(kTooFar); break;
    case RangeStatus::NoEcho: out.put_flash(kNone); break;
    case RangeStatus::Fault: out.put_flash(kFault); break;
  }
}

char dir_letter(int16_t pwm, bool brake) {
  if (brake) return 'B';
  if (pwm > 0) return 'F';
  if (pwm < 0) return 'R';
  return 'C';
}

uint8_t duty(int16_t pwm, bool brake) {
  if (brake) return 255;
  return static_cast<uint8_t>(pwm < 0 ? -pwm : pwm);
}

}  // namespace

void telemetry_header(Text& out) { out.put_flash(kHeader); }

void telemetry_row(Text& out, uint32_t t_ms, uint16_t raw_l, uint16_t raw_r, const PilotOutputs& p,
                   const EchoSample* echoes, uint8_t echo_count, uint16_t speed_cm_s) {
  out.put_u32(t_ms).put(',').put_u32(raw_l).put(',').put_u32(raw_r).put(',');
  out.put_u32(p.left_filtered).put(',').put_u32(p.right_filtered).put(',');
  if (echo_count == 0) out.put('-');
  for (uint8_t i = 0; i < echo_count; ++i) {
    if (i) out.put(';');
    put_echo(out, echoes[i]);
  }
  out.put(',');
  // The distance of each of those pings as the firmware converted it (the
  // latest one, kept, when none ended this tick).
  if (echo_count == 0) put_range(out, p.range);
  for (uint8_t i = 0; i < echo_count; ++i) {
    if (i) out.put(';');
    put_range(out, echo_to_range(echoes[i], speed_cm_s));
  }
  out.put(',').put_flash(state_flash_name(p.state, p.running));
  out.put(',').put(p.line.seen ? '1' : '0');
  out.put(',').put_i32(p.line.error_permille).put(',').put_i32(p.u_pwm);
  const MotorCommand& c = p.command;
  out.put(',').put_u32(duty(c.left_pwm, c.brake)).put(',').put_u32(duty(c.right_pwm, c.brake));
  out.put(',').put(dir_letter(c.left_pwm, c.brake)).put(dir_letter(c.right_pwm, c.brake)).put('\n');
}

}  // namespace lm
