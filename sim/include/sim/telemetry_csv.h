// Reads the firmware's telemetry CSV (firmware/telemetry.h): rows as the
// firmware prints them while streaming, and whole logs as a serial monitor
// saves them (parameter dump "# name=value", header, rows; other lines ignored;
// the Arduino IDE Serial Monitor's "HH:MM:SS.mmm -> " timestamps are dropped).
// The columns are the contract's (contract/telemetry.h), found by name in the
// header line the firmware printed, so a firmware that orders them otherwise
// or adds columns is still read; a header without one of them is an error.
//
//   lmsim::TelemetryRow r;
//   if (lmsim::parse_telemetry_row(line, &r)) use(r.state, r.pwm_l);
//   lmsim::TelemetryLayout l;                       // columns by name, from the firmware's header
//   if (lmsim::TelemetryLayout::from_header(header_line, &l))
//     lmsim::parse_telemetry_row(line, &r, nullptr, nullptr, l);
//   lmsim::TelemetryLog log = lmsim::read_telemetry_log("trace.csv");
#pragma once
#include <stdint.h>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "contract/states.h"
#include "contract/telemetry.h"

namespace lmsim {

// The column's name in the header ("t_ms" .. "dir"): its field of LM_TELEMETRY_HEADER.
const std::string& telemetry_column_name(lm::TelemetryColumn c);

// Where each of the contract's columns sits in a row.
class TelemetryLayout {
 public:
  TelemetryLayout();  // LM_TELEMETRY_HEADER's order
  // From a header line the firmware printed: false, with the name of the
  // first contract column it lacks in *missing, when one is absent.
  static bool from_header(const std::string& line, TelemetryLayout* out, std::string* missing = nullptr);
  static const TelemetryLayout& contract();

  size_t field(lm::TelemetryColumn c) const { return field_[static_cast<size_t>(c)]; }  // 0-based
  size_t fields() const { return fields_; }  // fields in a row (columns unknown to the contract count too)

 private:
  std::array<size_t, lm::kTelemetryColumns> field_{};
  size_t fields_ = lm::kTelemetryColumns;
};

// A header line: comma-separated names (lower case, digits, '_'), at least
// half of them the contract's columns. A waveform's "t_ms,ir_left_mv,..." is not.
bool is_telemetry_header(const std::string& line);

// A line worth parsing as a row: its t_ms field (where the layout puts it;
// the first, if the line is shorter) starts with a digit. Replies, comments
// and stray text are not rows; a malformed row still is.
bool looks_like_telemetry_row(const std::string& line, const TelemetryLayout& layout = TelemetryLayout::contract());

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
  lm::RunState state = lm::RunState::Idle;
  bool seen = false;
  int err = 0, u = 0;
  int pwm_l = 0, pwm_r = 0;
  std::string dir;                // two letters F/R/B/C
  int signed_left() const;        // duty with the direction's sign (brake/coast: 0)
  int signed_right() const;
};

// Parses one data row laid out as `layout` says; returns false (and says why
// in *error, with the 1-based column of the line) when it is not a well-formed row.
bool parse_telemetry_row(const std::string& line, TelemetryRow* row, std::string* error = nullptr,
                         int* column = nullptr, const TelemetryLayout& layout = TelemetryLayout::contract());

// Removes the Arduino IDE Serial Monitor's timestamp ("12:34:56.789 -> ")
// from the start of a line; true if there was one.
bool strip_monitor_timestamp(std::string* line);

struct TelemetryLog {
  std::map<std::string, std::string> params;  // from "# name=value" lines
  std::map<std::string, int> param_lines;     // the source line of each one's (last) value
  std::vector<std::string> param_order;
  int header_line = 0;                        // the source line of the (last) header
  bool timestamped = false;                   // lines carried Serial Monitor timestamps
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
// on a header that lacks a contract column (file:line), or when no header is found.
TelemetryLog read_telemetry_log(const std::string& path);
TelemetryLog parse_telemetry_log(const std::string& text, const std::string& name);
bool looks_like_telemetry_log(const std::string& text);

}  // namespace lmsim
