#include "sim/telemetry_csv.h"

#include <fstream>
#include <sstream>

#include "sim/error.h"

namespace lmsim {

const char* const kTelemetryHeader = "t_ms,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,state,seen,err,u,pwm_l,pwm_r,dir";

namespace {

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

bool valid_state(const std::string& s) {
  return s == "FOLLOW" || s == "DETECT" || s == "AVOID" || s == "RECOVER" || s == "SEARCH" || s == "IDLE";
}

bool valid_dir(const std::string& d) {
  if (d.size() != 2) return false;
  for (char c : d)
    if (c != 'F' && c != 'R' && c != 'B' && c != 'C') return false;
  return true;
}

int sign_of(char dir) { return dir == 'F' ? 1 : (dir == 'R' ? -1 : 0); }

}  // namespace

int TelemetryRow::signed_left() const { return dir.size() == 2 ? sign_of(dir[0]) * pwm_l : 0; }
int TelemetryRow::signed_right() const { return dir.size() == 2 ? sign_of(dir[1]) * pwm_r : 0; }

bool parse_telemetry_row(const std::string& line_in, TelemetryRow* row, std::string* error, int* column) {
  std::string line = line_in;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> f = split(line, ',');
  auto fail = [&](int col, const std::string& why) {
    if (error) *error = why;
    if (column) *column = col;
    return false;
  };
  if (f.size() != 14) return fail(1, "expected 14 fields, found " + std::to_string(f.size()));
  TelemetryRow r;
  long v;
  if (!to_long(f[0], 0, 4294967295L, &v)) return fail(1, "t_ms '" + f[0] + "' is not a time in ms");
  r.t_ms = static_cast<uint32_t>(v);
  uint16_t* adc[4] = {&r.raw_l, &r.raw_r, &r.filt_l, &r.filt_r};
  for (int i = 0; i < 4; ++i) {
    if (!to_long(f[1 + i], 0, 1023, &v)) return fail(2 + i, "'" + f[1 + i] + "' is not an ADC count 0..1023");
    *adc[i] = static_cast<uint16_t>(v);
  }
  if (f[5] != "-") {
    for (const std::string& e : split(f[5], ';')) {
      EchoField ef;
      if (e == "none") ef.kind = EchoField::Kind::NoEcho;
      else if (e == "noresp") ef.kind = EchoField::Kind::NoResponse;
      else if (e == "stuck") ef.kind = EchoField::Kind::Stuck;
      else if (to_long(e, 0, 65535, &v)) ef.width_us = static_cast<uint32_t>(v);
      else return fail(6, "echo '" + e + "' is not a width in us, none, noresp, stuck or -");
      r.echoes.push_back(ef);
    }
  }
  r.dist = f[6];
  for (const std::string& d : split(f[6], ';')) {
    if (!(d == "<20" || d == ">4000" || d == "none" || d == "fault" || to_long(d, 0, 4000, &v)))
      return fail(7, "dist_mm '" + d + "' is not mm, <20, >4000, none or fault");
    r.dists.push_back(d);
  }
  if (!r.echoes.empty() && r.dists.size() != r.echoes.size() && r.dists.size() != 1)
    return fail(7, "dist_mm has " + std::to_string(r.dists.size()) + " distances for " +
                       std::to_string(r.echoes.size()) + " echoes");
  if (!valid_state(f[7])) return fail(8, "unknown state '" + f[7] + "'");
  r.state = f[7];
  if (f[8] != "0" && f[8] != "1") return fail(9, "seen must be 0 or 1");
  r.seen = f[8] == "1";
  if (!to_long(f[9], -1000, 1000, &v)) return fail(10, "err '" + f[9] + "' is not -1000..1000");
  r.err = static_cast<int>(v);
  if (!to_long(f[10], -255, 255, &v)) return fail(11, "u '" + f[10] + "' is not -255..255");
  r.u = static_cast<int>(v);
  if (!to_long(f[11], 0, 255, &v)) return fail(12, "pwm_l '" + f[11] + "' is not 0..255");
  r.pwm_l = static_cast<int>(v);
  if (!to_long(f[12], 0, 255, &v)) return fail(13, "pwm_r '" + f[12] + "' is not 0..255");
  r.pwm_r = static_cast<int>(v);
  if (!valid_dir(f[13])) return fail(14, "dir '" + f[13] + "' is not two of F R B C");
  r.dir = f[13];
  *row = r;
  return true;
}

bool looks_like_telemetry_log(const std::string& text) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line == kTelemetryHeader) return true;
  }
  return false;
}

TelemetryLog parse_telemetry_log(const std::string& text, const std::string& name) {
  TelemetryLog log;
  std::istringstream in(text);
  bool header = false;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("# ", 0) == 0) {
      const size_t eq = line.find('=');
      const std::string key = eq == std::string::npos ? "" : line.substr(2, eq - 2);
      if (!key.empty() && key.find(' ') == std::string::npos) {
        if (!log.params.count(key)) log.param_order.push_back(key);
        log.params[key] = line.substr(eq + 1);
      }
      continue;
    }
    if (line == kTelemetryHeader) {
      header = true;
      continue;
    }
    if (header && line.rfind("OK ", 0) == 0) {  // "OK name=value": a parameter's value at this point
      const std::string rest = line.substr(3);
      const size_t eq = rest.find('=');
      if (eq != std::string::npos && eq > 0 && rest.find(' ') == std::string::npos)
        log.changes.push_back({log.rows.size(), rest.substr(0, eq), rest.substr(eq + 1)});
      continue;
    }
    if (!header || line.empty() || line[0] < '0' || line[0] > '9') continue;  // other replies, boot text
    TelemetryRow row;
    std::string why;
    int col = 0;
    if (!parse_telemetry_row(line, &row, &why, &col)) throw file_error(name, n, col, why);
    if (!log.rows.empty() && row.t_ms < log.rows.back().t_ms)
      throw file_error(name, n, 1, "time goes backwards (" + std::to_string(row.t_ms) + " ms after " +
                                       std::to_string(log.rows.back().t_ms) + " ms)");
    log.rows.push_back(row);
    log.row_lines.push_back(n);
  }
  if (!header) throw file_error(name, 0, 0, std::string("no telemetry header '") + kTelemetryHeader + "' found");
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
