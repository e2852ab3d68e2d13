// libFuzzer: the telemetry log reader (sim/telemetry_csv.h) and the replay
// plan made from what it accepts (sim/trace_plan.h): everything `lmsim replay
// LOG` does with a recorded log before the simulator starts.
//
// Checked: every refusal is a SimError naming the source; an accepted log has
// rows in time order with every field within its column's range; an accepted
// plan has a tick period of 1..kMaxTickMs, ticks strictly increasing, no more
// than kMaxReplayMs of simulated time, gaps that add up to the rows missing,
// and every echo of the log in the plan's echoes, in tick order.
#include <stddef.h>
#include <stdint.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim/error.h"
#include "sim/telemetry_csv.h"
#include "sim/trace_plan.h"
#include "sim/waveform.h"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail = "") {
  std::fprintf(stderr, "sim_telemetry_log_fuzz: %s %s\n", what, detail.c_str());
  std::abort();
}

void check_name(const lmsim::SimError& e) {
  if (std::string(e.what()).rfind("fuzz", 0) != 0) fail("message does not name the file:", e.what());
}

void check_row(const lmsim::TelemetryRow& r) {
  if (r.raw_l > 1023 || r.raw_r > 1023 || r.filt_l > 1023 || r.filt_r > 1023) fail("ADC count out of range");
  if (r.err < -1000 || r.err > 1000 || r.u < -255 || r.u > 255) fail("err or u out of range");
  if (r.pwm_l < 0 || r.pwm_l > 255 || r.pwm_r < 0 || r.pwm_r > 255) fail("pwm out of range");
  if (static_cast<int>(r.state) >= lm::kRunStateCount) fail("state out of range");
  if (r.dir.size() != 2) fail("dir is not two letters");
  if (r.dists.empty()) fail("no distance");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)lmsim::looks_like_telemetry_log(text);
  lmsim::TelemetryLog log;
  try {
    log = lmsim::parse_telemetry_log(text, "fuzz");
  } catch (const lmsim::SimError& e) {
    check_name(e);
    return 0;
  }
  if (log.rows.size() != log.row_lines.size()) fail("rows and their lines differ in number");
  for (size_t k = 0; k < log.rows.size(); ++k) {
    check_row(log.rows[k]);
    if (k > 0 && log.rows[k].t_ms < log.rows[k - 1].t_ms) fail("time goes backwards");
  }
  for (const auto& c : log.changes)
    if (c.before_row > log.rows.size()) fail("a change after the last row");
  lmsim::TracePlan plan;
  try {
    plan = lmsim::plan_trace(log, "fuzz");
  } catch (const lmsim::SimError& e) {
    check_name(e);
    return 0;
  }
  if (plan.tick_ms < 1 || plan.tick_ms > lmsim::kMaxTickMs) fail("tick period out of range");
  if (plan.tick_of.size() != log.rows.size() || plan.tick_of.front() != 0) fail("tick_of does not cover the rows");
  size_t missing = 0;
  for (size_t k = 1; k < plan.tick_of.size(); ++k) {
    if (plan.tick_of[k] <= plan.tick_of[k - 1]) fail("ticks not strictly increasing");
    missing += plan.tick_of[k] - plan.tick_of[k - 1] - 1;
  }
  if (static_cast<double>(plan.tick_of.back()) * plan.tick_ms > lmsim::kMaxReplayMs + plan.tick_ms)
    fail("the replay runs beyond its bound");
  size_t in_gaps = 0;
  for (const lmsim::TraceGap& g : plan.gaps) in_gaps += g.ticks;
  if (in_gaps != missing || plan.dropped != missing) fail("gaps do not add up to the rows missing");
  size_t echoes = 0;
  for (const auto& r : log.rows) echoes += r.echoes.size();
  if (plan.echoes.size() < echoes) fail("the plan lost an echo");
  for (size_t k = 1; k < plan.echoes.size(); ++k)
    if (plan.echoes[k].tick < plan.echoes[k - 1].tick) fail("echoes out of order");
  return 0;
}
