// Scripted input waveforms for `lmsim replay`:
//
//   # comment lines and blank lines are ignored
//   t_ms,ir_left_mv,ir_right_mv,distance_cm,serial
//   0,700,700,none,go
//   500,2200,700,35.0,
//   900,2200,700,15,"set base_pwm 120"
//
// Columns are found by name; t_ms, ir_left_mv, ir_right_mv and distance_cm are
// required, serial is optional. Values hold from their row until the next (zero
// order hold). distance_cm: centimetres, or empty/"none" for no echo; also
// "silent" (the module never answers) and "stuck" (ECHO held high). serial: a
// command line typed at that time (quote it if it has a comma).
//
//   lmsim::Waveform w = lmsim::read_waveform("sim/traces/obstacle.csv");
//   const lmsim::WaveformRow& r = w.at(1234);   // the row in force at 1234 ms
#pragma once
#include <stdint.h>

#include <string>
#include <vector>

namespace lmsim {

// The longest stretch of simulated time a replay covers (waveform rows, or a
// recorded trace from its first row to its last): one hour, which the
// simulator runs in about three minutes. Longer inputs are refused up front.
constexpr double kMaxReplayMs = 3600000;

struct WaveformRow {
  enum class Echo { Distance, None, Silent, Stuck };
  double t_ms = 0;
  double ir_left_mv = 0;
  double ir_right_mv = 0;
  Echo echo = Echo::None;
  double distance_cm = 0;
  std::string serial;
  int line = 0;
};

struct Waveform {
  std::vector<WaveformRow> rows;
  const WaveformRow& at(double t_ms) const;  // the last row with t <= t_ms (or the first)
  double end_ms() const { return rows.empty() ? 0 : rows.back().t_ms; }
};

// Throws SimError("file:line:column: ...") for unknown or missing columns,
// non-numeric or out-of-range values, time going backwards, truncated lines.
Waveform read_waveform(const std::string& path);
Waveform parse_waveform(const std::string& text, const std::string& name);

// Splits one CSV line; fields may be double-quoted ("a,b"; "" for a quote).
// Returns false on an unterminated quote; starts[i] is field i's 1-based column.
bool split_csv(const std::string& line, std::vector<std::string>* fields, std::vector<int>* starts);

}  // namespace lmsim
