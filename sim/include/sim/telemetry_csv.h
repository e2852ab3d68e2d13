// Reads the firmware's telemetry CSV (firmware/telemetry.h): rows as the
// firmware prints them while streaming, and whole logs as a serial monitor
// saves them (parameter dump "# name=value", header, rows; other lines ignored).
//
//   lmsim::TelemetryRow r;
//   if (lmsim::parse_telemetry_row(line, &r)) use(r.state, r.pwm_l);
//   lmsim::TelemetryLog log = lmsim::read_telemetry_log("trace.csv");
#pragma once
#include <stdint.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lmsim {

extern const char* const kTelemetryHeader;  // "t_ms,raw_l,...,dir"

struct EchoField {
  enum class Kind { Width, NoEcho, NoResponse, Stuck } kind = Kind::Width;
  uint32_t width_us = 0;
};

struct TelemetryRow {
  uint32_t t_ms = 0;
  uint16_t raw_l = 0, raw_r = 0, filt_l = 0, filt_r = 0;
  std::vector<EchoField> echoes;  // pings that ended since the previous row
  std::string dist;               // as printed: mm, "<20", ">4000", "none", "fault"; ';' between pings
  std::vector<std::string> dists; // dist split per ping (one per echo; older logs: the latest only)
  std::string state;              // FOLLOW .. SEARCH, IDLE
  bool seen = false;
  int err = 0, u = 0;
  int pwm_l = 0, pwm_r = 0;
  std::string dir;                // two letters F/R/B/C
  int signed_left() const;        // duty with the direction's sign (brake/coast: 0)
  int signed_right() const;
};

// Parses one data row; returns false (and says why in *error, with the
// 1-based column) when the line is not a well-formed row.
bool parse_telemetry_row(const std::string& line, TelemetryRow* row, std::string* error = nullptr,
                         int* column = nullptr);

struct TelemetryLog {
  std::map<std::string, std::string> params;  // from "# name=value" lines
  std::vector<std::string> param_order;
  std::vector<TelemetryRow> rows;
  std::vector<int> row_lines;                 // source line of each row
  // Parameter changes seen while streaming: the firmware answers `set` (and
  // `get`) with "OK name=value"; before_row is the first row after the reply.
  struct Change {
    size_t before_row;
    std::string name, value;
  };
  std::vector<Change> changes;
};

// Throws SimError(file:line:column) on a malformed row after the header, or
// when no header is found.
TelemetryLog read_telemetry_log(const std::string& path);
TelemetryLog parse_telemetry_log(const std::string& text, const std::string& name);
bool looks_like_telemetry_log(const std::string& text);

}  // namespace lmsim
