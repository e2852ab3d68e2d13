#include "sim/telemetry_csv.h"

#include <fstream>
#include <sstream>

#include "sim/error.h"

namespace lmsim {

namespace {

using Col = lm::TelemetryColumn;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

bool to_long(const std::string& s, long lo, long hi, long* out) {
  if (s.empty()) return false;
  size_t i = 0;
  if (s[0] == '-') i = 1;
  if (i >= s.size()) return false;
  for (size_t k = i; k < s.size(); ++k)
    if (s[k] < '0' || s[k] > '9') return false;
  if (s.size() > 11) return false;
  const long v = std::stol(s);
  if (v < lo || v > hi) return false;
  *out = v;
  return true;
}

// The contract's column names, in TelemetryColumn order.
const std::vector<std::string>& column_names() {
  static const std::vector<std::string> names = split(LM_TELEMETRY_HEADER, ',');
  return names;
}

bool is_name(const std::string& s) {
  if (s.empty() || s[0] < 'a' || s[0] > 'z') return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

std::string without_cr(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

bool valid_dir(const std::string& d) {
  if (d.size() != 2) return false;
  for (char c : d)
    if (c != 'F' && c != 'R' && c != 'B' && c != 'C') return false;
  return true;
}

int sign_of(char dir) { return dir == 'F' ? 1 : (dir == 'R' ? -1 : 0); }

}  // namespace

const std::string& telemetry_column_name(lm::TelemetryColumn c) { return column_names().at(static_cast<size_t>(c)); }

TelemetryLayout::TelemetryLayout() {
  for (size_t i = 0; i < field_.size(); ++i) field_[i] = i;
}

const TelemetryLayout& TelemetryLayout::contract() {
  static const TelemetryLayout layout;
  return layout;
}

bool TelemetryLayout::from_header(const std::string& line, TelemetryLayout* out, std::string* missing) {
  const std::vector<std::string> names = split(without_cr(line), ',');
  TelemetryLayout l;
  l.fields_ = names.size();
  for (size_t c = 0; c < lm::kTelemetryColumns; ++c) {
    size_t at = 0;
    while (at < names.size() && names[at] != column_names()[c]) ++at;
    if (at == names.size()) {
      if (missing) *missing = column_names()[c];
      return false;
    }
    l.field_[c] = at;
  }
  *out = l;
  return true;
}

bool is_telemetry_header(const std::string& line) {
  const std::vector<std::string> names = split(without_cr(line), ',');
  size_t known = 0;
  for (const std::string& n : names) {
    if (!is_name(n)) return false;
    for (const std::string& c : column_names()) known += n == c;
  }
  return 2 * known >= lm::kTelemetryColumns;
}

bool looks_like_telemetry_row(const std::string& line, const TelemetryLayout& layout) {
  const std::vector<std::string> f = split(line, ',');
  const size_t at = layout.field(Col::TMs);
  const std::string& t = at < f.size() ? f[at] : f[0];
  return !t.empty() && t[0] >= '0' && t[0] <= '9';
}

int TelemetryRow::signed_left() const { return dir.size() == 2 ? sign_of(dir[0]) * pwm_l : 0; }
int TelemetryRow::signed_right() const { return dir.size() == 2 ? sign_of(dir[1]) * pwm_r : 0; }

bool parse_telemetry_row(const std::string& line_in, TelemetryRow* row, std::string* error, int* column,
                         const TelemetryLayout& layout) {
  const std::vector<std::string> f = split(without_cr(line_in), ',');
  auto fail_at = [&](int col, const std::string& why) {
    if (error) *error = why;
    if (column) *column = col;
    return false;
  };
  auto fail = [&](Col c, const std::string& why) { return fail_at(static_cast<int>(layout.field(c)) + 1, why); };
  if (f.size() != layout.fields())
    return fail_at(1, "expected " + std::to_string(layout.fields()) + " fields, found " + std::to_string(f.size()));
  auto at = [&](Col c) -> const std::string& { return f[layout.field(c)]; };
  TelemetryRow r;
  long v;
  if (!to_long(at(Col::TMs), 0, 4294967295L, &v))
    return fail(Col::TMs, "t_ms '" + at(Col::TMs) + "' is not a time in ms");
  r.t_ms = static_cast<uint32_t>(v);
  const Col adc_cols[4] = {Col::RawL, Col::RawR, Col::FiltL, Col::FiltR};
  uint16_t* adc[4] = {&r.raw_l, &r.raw_r, &r.filt_l, &r.filt_r};
  for (int i = 0; i < 4; ++i) {
    if (!to_long(at(adc_cols[i]), 0, 1023, &v))
      return fail(adc_cols[i], "'" + at(adc_cols[i]) + "' is not an ADC count 0..1023");
    *adc[i] = static_cast<uint16_t>(v);
  }
  if (at(Col::EchoUs) != "-") {
    for (const std::string& e : split(at(Col::EchoUs), ';')) {
      EchoField ef;
      if (e == "none") ef.kind = EchoField::Kind::NoEcho;
      else if (e == "noresp") ef.kind = EchoField::Kind::NoResponse;
      else if (e == "stuck") ef.kind = EchoField::Kind::Stuck;
      else if (to_long(e, 0, 65535, &v)) ef.width_us = static_cast<uint32_t>(v);
      else return fail(Col::EchoUs, "echo '" + e + "' is not a width in us, none, noresp, stuck or -");
      r.echoes.push_back(ef);
    }
  }
  r.dist = at(Col::DistMm);
  for (const std::string& d : split(r.dist, ';')) {
    if (!(d == "<20" || d == ">4000" || d == "none" || d == "fault" || to_long(d, 0, 4000, &v)))
      return fail(Col::DistMm, "dist_mm '" + d + "' is not mm, <20, >4000, none or fault");
    r.dists.push_back(d);
  }
  if (!r.echoes.empty() && r.dists.size() != r.echoes.size() && r.dists.size() != 1)
    return fail(Col::DistMm, "dist_mm has " + std::to_string(r.dists.size()) + " distances for " +
                                 std::to_string(r.echoes.size()) + " echoes");
  if (!lm::parse_run_state(at(Col::State).c_str(), &r.state))
    return fail(Col::State, "unknown state '" + at(Col::State) + "'");
  if (at(Col::Seen) != "0" && at(Col::Seen) != "1") return fail(Col::Seen, "seen must be 0 or 1");
  r.seen = at(Col::Seen) == "1";
  if (!to_long(at(Col::Err), -1000, 1000, &v)) return fail(Col::Err, "err '" + at(Col::Err) + "' is not -1000..1000");
  r.err = static_cast<int>(v);
  if (!to_long(at(Col::U), -255, 255, &v)) return fail(Col::U, "u '" + at(Col::U) + "' is not -255..255");
  r.u = static_cast<int>(v);
  if (!to_long(at(Col::PwmL), 0, 255, &v)) return fail(Col::PwmL, "pwm_l '" + at(Col::PwmL) + "' is not 0..255");
  r.pwm_l = static_cast<int>(v);
  if (!to_long(at(Col::PwmR), 0, 255, &v)) return fail(Col::PwmR, "pwm_r '" + at(Col::PwmR) + "' is not 0..255");
  r.pwm_r = static_cast<int>(v);
  if (!valid_dir(at(Col::Dir))) return fail(Col::Dir, "dir '" + at(Col::Dir) + "' is not two of F R B C");
  r.dir = at(Col::Dir);
  *row = r;
  return true;
}

bool strip_monitor_timestamp(std::string* line) {
  static const char kShape[] = "00:00:00.000 -> ";  // 0: a digit
  const size_t n = sizeof kShape - 1;
  if (line->size() < n) return false;
  for (size_t i = 0; i < n; ++i) {
    const char c = (*line)[i];
    if (kShape[i] == '0' ? (c < '0' || c > '9') : c != kShape[i]) return false;
  }
  line->erase(0, n);
  return true;
}

bool looks_like_telemetry_log(const std::string& text) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    strip_monitor_timestamp(&line);
    if (is_telemetry_header(line)) return true;
  }
  return false;
}

TelemetryLog parse_telemetry_log(const std::string& text, const std::string& name) {
  TelemetryLog log;
  std::istringstream in(text);
  bool header = false;
  TelemetryLayout layout;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const bool stamped = strip_monitor_timestamp(&line);
    log.timestamped = log.timestamped || stamped;
    if (line.rfind("# ", 0) == 0) {
      const size_t eq = line.find('=');
      const std::string key = eq == std::string::npos ? "" : line.substr(2, eq - 2);
      if (!key.empty() && key.find(' ') == std::string::npos) {
        if (!log.params.count(key)) log.param_order.push_back(key);
        log.params[key] = line.substr(eq + 1);
        log.param_lines[key] = n;
      }
      continue;
    }
    if (is_telemetry_header(line)) {  // the columns by name, as this firmware printed them
      std::string missing;
      if (!TelemetryLayout::from_header(line, &layout, &missing))
        throw file_error(name, n, 0, "the telemetry header lacks the column '" + missing + "'");
      header = true;
      log.header_line = n;
      continue;
    }
    if (header && line.rfind("OK ", 0) == 0) {  // "OK name=value": a parameter's value at this point
      const std::string rest = line.substr(3);
      const size_t eq = rest.find('=');
      if (eq != std::string::npos && eq > 0 && rest.find(' ') == std::string::npos)
        log.changes.push_back({log.rows.size(), rest.substr(0, eq), rest.substr(eq + 1)});
      continue;
    }
    if (!header || !looks_like_telemetry_row(line, layout)) continue;  // other replies, boot text
    TelemetryRow row;
    std::string why;
    int col = 0;
    if (!parse_telemetry_row(line, &row, &why, &col, layout)) throw file_error(name, n, col, why);
    if (!log.rows.empty() && row.t_ms < log.rows.back().t_ms)
      throw file_error(name, n, 1, "time goes backwards (" + std::to_string(row.t_ms) + " ms after " +
                                       std::to_string(log.rows.back().t_ms) + " ms)");
    log.rows.push_back(row);
    log.row_lines.push_back(n);
  }
  if (!header) throw file_error(name, 0, 0, "no telemetry header '" LM_TELEMETRY_HEADER "' found");
  return log;
}

TelemetryLog read_telemetry_log(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw SimError(path + ": cannot open trace");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_telemetry_log(ss.str(), path);
}

}  // namespace lmsim
