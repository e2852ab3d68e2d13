#include "sim/trace_plan.h"

#include <algorithm>

#include "sim/error.h"
#include "sim/waveform.h"

namespace lmsim {
namespace {

// A logged parameter as a whole number in lo..hi; fallback when absent.
uint32_t whole(const TelemetryLog& log, const std::string& name, const std::string& key, uint32_t lo, uint32_t hi,
               uint32_t fallback, const char* what) {
  const auto it = log.params.find(key);
  if (it == log.params.end()) return fallback;
  const std::string& v = it->second;
  uint64_t n = 0;
  bool ok = !v.empty() && v.size() <= 9;
  for (char c : v) {
    ok = ok && c >= '0' && c <= '9';
    if (ok) n = n * 10 + static_cast<uint64_t>(c - '0');
  }
  if (!ok || n < lo || n > hi)
    throw file_error(name, log.param_lines.at(key), 0,
                     "# " + key + "=" + v + ": expected " + what + ", a whole number " + std::to_string(lo) + ".." +
                         std::to_string(hi));
  return static_cast<uint32_t>(n);
}

// The tick period of a log without "# tick_ms=": the median spacing of its
// rows (a dropped row makes one spacing longer, a late one two uneven), rounded.
uint32_t period_of_rows(const TelemetryLog& log) {
  std::vector<uint32_t> spacing;
  for (size_t k = 1; k < log.rows.size(); ++k) spacing.push_back(log.rows[k].t_ms - log.rows[k - 1].t_ms);
  if (spacing.empty()) return 50;
  std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
  return std::clamp<uint32_t>(spacing[spacing.size() / 2], 1, kMaxTickMs);
}

}  // namespace

TracePlan plan_trace(const TelemetryLog& log, const std::string& name) {
  TracePlan p;
  if (log.rows.empty()) throw file_error(name, log.header_line, 0, "the trace has a header but no telemetry rows");
  if (log.param_order.size() > kMaxTraceParams) {
    const std::string& key = log.param_order[kMaxTraceParams];
    throw file_error(name, log.param_lines.at(key), 0,
                     "more than " + std::to_string(kMaxTraceParams) + " parameters in the dump ('" + key + "')");
  }
  if (log.changes.size() > kMaxTraceChanges)
    throw SimError(name + ": more than " + std::to_string(kMaxTraceChanges) + " parameter changes while streaming");
  p.tick_from_rows = !log.params.count("tick_ms");
  p.tick_ms = whole(log, name, "tick_ms", 1, kMaxTickMs, p.tick_from_rows ? period_of_rows(log) : 0,
                    "the tick period in ms");
  p.ping_ms = whole(log, name, "ping_ms", 1, kMaxTickMs, p.tick_ms, "the ping period in ms");
  p.burst = whole(log, name, "samples", 1, 255, 5, "the samples per tick") != 1;
  if (log.params.empty())
    p.warnings.push_back("the log has no parameter dump (the '# name=value' lines `stream on` prints): the firmware "
                         "runs with its own settings, which may not be those of the recording (tick_ms=" +
                         std::to_string(p.tick_ms) + " from the rows' times)");

  const uint32_t t0 = log.rows.front().t_ms;
  p.tick_of.reserve(log.rows.size());
  for (size_t k = 0; k < log.rows.size(); ++k) {
    const uint64_t since = log.rows[k].t_ms - t0;  // rows never go back in time (parse_telemetry_log)
    if (since > kMaxReplayMs)
      throw file_error(name, log.row_lines[k], 1,
                       "t_ms " + std::to_string(log.rows[k].t_ms) + " is " + std::to_string(since) +
                           " ms after the first row (line " + std::to_string(log.row_lines[0]) +
                           "); a replay covers at most " + std::to_string(static_cast<long>(kMaxReplayMs)) +
                           " ms (1 h)");
    const uint32_t tick = static_cast<uint32_t>((since + p.tick_ms / 2) / p.tick_ms);
    if (k > 0) {
      const uint32_t prev = p.tick_of.back();
      if (tick == prev)
        throw file_error(name, log.row_lines[k], 1,
                         "t_ms " + std::to_string(log.rows[k].t_ms) + " is in the same " + std::to_string(p.tick_ms) +
                             " ms tick as the row before (line " + std::to_string(log.row_lines[k - 1]) + ")");
      if (tick > prev + 1) {
        p.gaps.push_back(TraceGap{k, log.row_lines[k], tick - prev - 1});
        p.dropped += tick - prev - 1;
      }
    }
    p.tick_of.push_back(tick);
  }
  for (size_t k = 0; k < log.rows.size(); ++k) {
    if (k > 0) {
      const uint32_t end = p.tick_of[k];
      const uint32_t from = std::max(p.tick_of[k - 1] + 1, end > kMaxGapEchoTicks ? end - kMaxGapEchoTicks : 0u);
      for (uint32_t t = from; t < end; ++t)
        for (const EchoField& e : log.rows[k - 1].echoes) p.echoes.push_back({t, e});
    }
    for (const EchoField& e : log.rows[k].echoes) p.echoes.push_back({p.tick_of[k], e});
  }
  return p;
}

}  // namespace lmsim
