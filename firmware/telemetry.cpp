#include "telemetry.h"

#include "contract/telemetry.h"
#include "hal/progmem.h"
#include "names.h"

namespace lm {
namespace {

// In EchoStatus order, then RangeStatus order (0 = no echo: "none").
LM_FLASH_STRING(kEchoWords, "\0none\0noresp\0stuck");
LM_FLASH_STRING(kRangeWords, "none\0\0<20\0>4000\0fault");

void put_echo(Text& out, const EchoSample& e) {
  if (e.status == EchoStatus::Ok) out.put_u16(e.width_us);
  else out.put_flash(flash_string_at(kEchoWords, static_cast<uint8_t>(e.status), 4));
}

void put_range(Text& out, const Range& r) {
  if (r.status == RangeStatus::Ok) out.put_u16(r.distance_mm);
  else out.put_flash(flash_string_at(kRangeWords, static_cast<uint8_t>(r.status), 5));
}

}  // namespace

void telemetry_header(Text& out) { out.put_flash(LM_F(LM_TELEMETRY_HEADER)).end_line(); }

void telemetry_row(Text& out, uint32_t t_ms, uint16_t raw_l, uint16_t raw_r, const PilotOutputs& p,
                   const EchoSample* echoes, uint8_t echo_count, uint16_t speed_cm_s) {
  out.put_u32(t_ms);
  const uint16_t adc[4] = {raw_l, raw_r, p.left_filtered, p.right_filtered};
  for (uint8_t i = 0; i < 4; ++i) out.put(',').put_u16(adc[i]);
  out.put(',');
  if (echo_count == 0) out.put('-');
  for (uint8_t i = 0; i < echo_count; ++i) put_echo(i ? out.put(';') : out, echoes[i]);
  out.put(',');
  // The distance of each of those pings as the firmware converted it (the
  // latest one, kept, when none ended this tick).
  if (echo_count == 0) put_range(out, p.range);
  for (uint8_t i = 0; i < echo_count; ++i) put_range(i ? out.put(';') : out, echo_to_range(echoes[i], speed_cm_s));
  out.format(LM_F(",%s,%u,%d,%d"), reinterpret_cast<Arg>(run_state_flash_name(p.shown)), p.line.seen ? 1 : 0,
             static_cast<uint16_t>(p.line.error_permille), static_cast<uint16_t>(p.u_pwm));
  // Duty per wheel (255 while braking), then the direction letters.
  const MotorCommand& c = p.command;
  const int16_t pwm[2] = {c.left_pwm, c.right_pwm};
  char dir[3] = {',', 0, 0};
  for (uint8_t i = 0; i < 2; ++i) {
    const int16_t v = pwm[i];
    out.put(',').put_u16(c.brake ? 255 : static_cast<uint16_t>(v < 0 ? -v : v));
    dir[1 + i] = c.brake ? 'B' : (v > 0 ? 'F' : (v < 0 ? 'R' : 'C'));
  }
  out.put(dir[0]).put(dir[1]).put(dir[2]).end_line();
}

void telemetry_plot_row(Text& out, const PilotOutputs& p) {
  const MotorCommand& c = p.command;
  // The latest distance in cm, 400 (the sonar's reach) when nothing answers.
  const uint16_t cm = p.range.status == RangeStatus::Ok ? static_cast<uint16_t>((p.range.distance_mm + 5) / 10)
                                                          : (p.range.status == RangeStatus::TooClose ? 0 : 400);
  out.format(LM_F("err:%d u:%d pwm_l:%d pwm_r:%d"), static_cast<uint16_t>(p.line.error_permille),
             static_cast<uint16_t>(p.u_pwm), static_cast<uint16_t>(c.brake ? 0 : c.left_pwm),
             static_cast<uint16_t>(c.brake ? 0 : c.right_pwm));
  out.format(LM_F(" dist_cm:%u state:%u"), cm, static_cast<uint8_t>(p.shown)).end_line();
}

}  // namespace lm
