// What replaying a recorded telemetry log takes, worked out before the
// simulator starts (replay_trace() in replay.h follows it): the tick period
// and sampling the log was recorded with, the simulated tick each recorded row
// is compared with, the ticks whose rows the firmware dropped, and warnings.
// Everything that would otherwise go wrong deep inside the replay is refused
// here, naming the file and line: a tick period that is not a whole number of
// ms or is 0, a trace longer than kMaxReplayMs (waveform.h), two rows in one
// tick, a dump of more parameters or a log of more changes than any firmware
// prints.
//
//   lmsim::TelemetryLog log = lmsim::read_telemetry_log(path);
//   lmsim::TracePlan plan = lmsim::plan_trace(log, path);   // throws SimError
//   // row k is the firmware's tick plan.tick_of[k] after row 0's
//   for (const lmsim::TraceGap& g : plan.gaps) warn(g.line, g.ticks);
#pragma once
#include <stddef.h>
#include <stdint.h>

#include <string>
#include <vector>

#include "sim/telemetry_csv.h"

namespace lmsim {

constexpr uint32_t kMaxTickMs = 60000;        // longest tick period a log may state
constexpr size_t kMaxTraceParams = 256;       // distinct "# name=value" parameters
constexpr size_t kMaxTraceChanges = 100000;   // "OK name=value" replies while streaming

// Ticks with no row: the firmware drops a row when its TX buffer is full
// (`drops` in `status`); the next row it printed is row `row`.
struct TraceGap {
  size_t row;     // index of the row after the gap
  int line;       // its source line
  uint32_t ticks; // rows missing before it
};

// An echo the log reports, with the tick of the row that reports it
// (counted as TracePlan::tick_of).
struct ReportedEcho {
  uint32_t tick;
  EchoField echo;
};

// At most this many ticks at the end of each gap report the echoes of the row
// before it: enough for every ping whose echo the next row could hold.
constexpr uint32_t kMaxGapEchoTicks = 16;

struct TracePlan {
  uint32_t tick_ms = 50;           // "# tick_ms=", or when absent the median spacing of the rows
  bool tick_from_rows = false;     // no "# tick_ms=": tick_ms read from the rows' times
  uint32_t ping_ms = 50;           // "# ping_ms=" (tick_ms when absent)
  bool burst = true;               // "# samples=" not 1: filt_* is the tick's median of its burst
  std::vector<uint32_t> tick_of;   // per row: ticks after row 0's tick
  std::vector<TraceGap> gaps;
  // Every echo in order. A tick whose row was dropped reports what the row
  // before it did, so that its ping does not take a later ping's echo (which
  // would put every later echo one ping late).
  std::vector<ReportedEcho> echoes;
  size_t dropped = 0;              // rows missing in all
  std::vector<std::string> warnings;
};

TracePlan plan_trace(const TelemetryLog& log, const std::string& name);

}  // namespace lmsim
