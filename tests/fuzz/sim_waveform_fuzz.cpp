// libFuzzer: the waveform CSV reader (sim/waveform.h) that `lmsim replay`
// feeds the firmware from.
//
// Checked: every refusal is a SimError that names the source ("fuzz:" then a
// line where there is one); an accepted waveform has rows in time order, every
// t_ms within 0..kMaxReplayMs (so a replay's simulated time is bounded), IR
// levels within 0..5000 mV, distances within 0..1000 cm, and at() finds the
// row in force at any time.
#include <stddef.h>
#include <stdint.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim/error.h"
#include "sim/waveform.h"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail = "") {
  std::fprintf(stderr, "sim_waveform_fuzz: %s %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lmsim::Waveform w;
  try {
    w = lmsim::parse_waveform(text, "fuzz");
  } catch (const lmsim::SimError& e) {
    if (std::string(e.what()).rfind("fuzz:", 0) != 0) fail("message does not name the file:", e.what());
    return 0;
  }
  if (w.rows.empty()) fail("accepted a waveform without rows");
  double last = 0;
  for (const lmsim::WaveformRow& r : w.rows) {
    if (!(r.t_ms >= last && r.t_ms <= lmsim::kMaxReplayMs)) fail("t_ms out of order or beyond the bound");
    last = r.t_ms;
    if (!(r.ir_left_mv >= 0 && r.ir_left_mv <= 5000 && r.ir_right_mv >= 0 && r.ir_right_mv <= 5000))
      fail("IR level out of range");
    if (r.echo == lmsim::WaveformRow::Echo::Distance && !(r.distance_cm >= 0 && r.distance_cm <= 1000))
      fail("distance out of range");
    if (r.line < 1) fail("row without a source line");
  }
  if (w.end_ms() > lmsim::kMaxReplayMs) fail("end beyond the bound");
  if (w.at(-1).t_ms != w.rows.front().t_ms || w.at(w.end_ms() + 1).t_ms != w.rows.back().t_ms)
    fail("at() outside the rows");
  return 0;
}
