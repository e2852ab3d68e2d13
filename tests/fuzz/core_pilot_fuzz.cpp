// libFuzzer: lm::Pilot::tick (core/pilot.h) with arbitrary samples, echoes,
// configurations and mode changes. Configurations are those the firmware can
// hold: a preset changed through its parameter table (firmware/params.h), so
// every value is within the range `set` and the EEPROM record accept.
//
// Input (FuzzedDataProvider): the preset, up to 16 parameter changes, then
// ticks until the data runs out, each an operation byte (now and then: go,
// tune, cal auto, stop, or a parameter change while running), 0..5 samples
// per sensor (0..1023) and 0..2 pings (any status, any width).
//
// Checked every tick:
//   - motor duties within -255..255, both 0 under a brake; u within -255..255;
//   - state, shown state, stop reason, fault, range status are valid values;
//   - filtered readings 0..1023, line error within -1000..1000, a distance
//     only with an Ok range and then 20..4000 mm;
//   - settings the pilot writes (`cal auto`) stay within the parameter table;
//   - no undefined behaviour (UBSan) and no memory error (ASan).
#include <fuzzer/FuzzedDataProvider.h>
#include <stddef.h>
#include <stdint.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/pilot.h"
#include "params.h"
#include "settings.h"

namespace {

[[noreturn]] void fail(const char* what, long value) {
  std::fprintf(stderr, "core_pilot_fuzz: %s (%ld)\n", what, value);
  std::abort();
}

void within(const char* what, long v, long lo, long hi) {
  if (v < lo || v > hi) fail(what, v);
}

void change_param(FuzzedDataProvider& in, lm::Settings& s) {
  const uint8_t index = in.ConsumeIntegralInRange<uint8_t>(0, static_cast<uint8_t>(lm::param_count() - 1));
  lm::ParamInfo info;
  lm::param_info(index, &info);
  // Mostly within the range (the interesting part), sometimes anything (refused, unchanged).
  const int32_t scale = info.type == lm::ParamType::Milli32 ? 1000 : 1;
  const int32_t raw = in.ConsumeBool() ? in.ConsumeIntegralInRange<int32_t>(info.min * scale, info.max * scale)
                                       : in.ConsumeIntegral<int32_t>();
  lm::param_set_raw(s, index, raw);
}

void check_settings(const lm::Settings& s) {
  for (uint8_t i = 0; i < lm::param_count(); ++i) {
    lm::ParamInfo info;
    lm::param_info(i, &info);
    if (!lm::param_in_range(info, lm::param_get_raw(s, i))) fail("the pilot stored a value outside the parameter table", i);
  }
}

void check(const lm::PilotOutputs& o) {
  within("left duty", o.command.left_pwm, -255, 255);
  within("right duty", o.command.right_pwm, -255, 255);
  if (o.command.brake && (o.command.left_pwm != 0 || o.command.right_pwm != 0)) fail("brake with a duty", o.command.left_pwm);
  within("u", o.u_pwm, -255, 255);
  within("state", static_cast<long>(o.state), 0, lm::kStateCount - 1);
  within("shown state", static_cast<long>(o.shown), 0, lm::kRunStateCount - 1);
  within("stop reason", static_cast<long>(o.stopped), 0, static_cast<long>(lm::Stop::TuneFailed));
  within("fault", static_cast<long>(o.fault), 0, static_cast<long>(lm::Fault::SonarNear));
  within("range status", static_cast<long>(o.range.status), 0, static_cast<long>(lm::RangeStatus::Fault));
  if (o.range.status == lm::RangeStatus::Ok) within("distance", o.range.distance_mm, 20, 4000);
  within("left filtered", o.left_filtered, 0, 1023);
  within("right filtered", o.right_filtered, 0, 1023);
  within("line error", o.line.error_permille, -1000, 1000);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  lm::Settings s;
  lm::load_defaults(&s);
  if (in.ConsumeBool()) lm::load_preset(&s.config, true);
  for (int n = in.ConsumeIntegralInRange(0, 16); n > 0; --n) change_param(in, s);

  lm::Pilot pilot;
  pilot.configure(s.config, s.cal, s.robot);
  lm::Calibrator samples;
  if (in.ConsumeBool()) pilot.start(lm::Pilot::Mode::Follow);

  while (in.remaining_bytes() > 0) {
    const uint8_t op = in.ConsumeIntegral<uint8_t>();
    switch (op) {
      case 0: pilot.start(lm::Pilot::Mode::Follow); break;
      case 1: pilot.start(lm::Pilot::Mode::Tune); break;
      case 2: pilot.start_auto_cal(&samples, &s.cal, &s.robot); break;
      case 3: pilot.stop(); break;
      case 4:
        change_param(in, s);
        pilot.configure(s.config, s.cal, s.robot);
        break;
      default: break;
    }
    uint16_t left[lm::kMaxSamplesPerTick], right[lm::kMaxSamplesPerTick];
    const uint8_t n = in.ConsumeIntegralInRange<uint8_t>(0, lm::kMaxSamplesPerTick);
    for (uint8_t i = 0; i < n; ++i) {
      left[i] = in.ConsumeIntegralInRange<uint16_t>(0, 1023);
      right[i] = in.ConsumeIntegralInRange<uint16_t>(0, 1023);
    }
    lm::EchoSample echoes[2];
    const uint8_t n_echo = in.ConsumeIntegralInRange<uint8_t>(0, 2);
    for (uint8_t i = 0; i < n_echo; ++i)
      echoes[i] = {static_cast<lm::EchoStatus>(in.ConsumeIntegralInRange<uint8_t>(0, 3)), in.ConsumeIntegral<uint16_t>()};
    lm::PilotOutputs out;
    pilot.tick(lm::PilotInputs{left, right, n, echoes, n_echo}, out);
    check(out);
    within("shown()", static_cast<long>(pilot.shown()), 0, lm::kRunStateCount - 1);
    if (out.stopped == lm::Stop::CalDone || out.stopped == lm::Stop::CalFailed) {
      check_settings(s);
      pilot.configure(s.config, s.cal, s.robot);  // as the App does after `cal auto`
    }
  }
  return 0;
}
