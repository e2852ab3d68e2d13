#include "sim/waveform.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/error.h"

namespace lmsim {

bool split_csv(const std::string& line, std::vector<std::string>* fields, std::vector<int>* starts) {
  fields->clear();
  starts->clear();
  std::string cur;
  bool quoted = false;
  starts->push_back(1);
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields->push_back(cur);
      cur.clear();
      starts->push_back(static_cast<int>(i + 2));
    } else {
      cur += c;
    }
  }
  fields->push_back(cur);
  return !quoted;
}

const WaveformRow& Waveform::at(double t_ms) const {
  size_t lo = 0;
  for (size_t i = 0; i < rows.size(); ++i)
    if (rows[i].t_ms <= t_ms) lo = i;
  return rows.at(lo);
}

namespace {

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

bool to_double(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

}  // namespace

Waveform parse_waveform(const std::string& text, const std::string& name) {
  static const char* kRequired[] = {"t_ms", "ir_left_mv", "ir_right_mv", "distance_cm"};
  Waveform w;
  std::istringstream in(text);
  std::map<std::string, size_t> col;
  size_t n_cols = 0;
  int n = 0;
  std::vector<std::string> f;
  std::vector<int> at;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (!split_csv(line, &f, &at)) throw file_error(name, n, at.back(), "unterminated quote");
    if (col.empty()) {  // the header
      for (size_t i = 0; i < f.size(); ++i) {
        const std::string h = trim(f[i]);
        if (h != "t_ms" && h != "ir_left_mv" && h != "ir_right_mv" && h != "distance_cm" && h != "serial")
          throw file_error(name, n, at[i],
                           "unknown column '" + h + "' (expected t_ms,ir_left_mv,ir_right_mv,distance_cm[,serial])");
        if (col.count(h)) throw file_error(name, n, at[i], "column '" + h + "' appears twice");
        col[h] = i;
      }
      for (const char* req : kRequired)
        if (!col.count(req)) throw file_error(name, n, 1, std::string("missing column '") + req + "'");
      n_cols = f.size();
      continue;
    }
    // The serial column is optional on rows without a command: "0,1700,700,none" under a
    // header ending in ",serial" is read as if it ended in "," (an empty command).
    const bool serial_last = col.count("serial") && col["serial"] + 1 == n_cols;
    if (serial_last && f.size() + 1 == n_cols) {
      f.push_back("");
      at.push_back(static_cast<int>(line.size()) + 1);
    }
    if (f.size() < n_cols)
      throw file_error(name, n, static_cast<int>(line.size()) + 1,
                       "truncated line: " + std::to_string(f.size()) + " of " + std::to_string(n_cols) + " fields");
    if (f.size() > n_cols) throw file_error(name, n, at[n_cols], "more fields than the header has columns");
    WaveformRow r;
    r.line = n;
    auto number = [&](const char* column, double lo, double hi, const char* why = "") {
      const size_t i = col[column];
      double v;
      const std::string s = trim(f[i]);
      if (!to_double(s, &v)) throw file_error(name, n, at[i], std::string(column) + " '" + s + "' is not a number");
      if (v < lo || v > hi)
        throw file_error(name, n, at[i], std::string(column) + " " + s + " is outside " + std::to_string(long(lo)) +
                                             ".." + std::to_string(long(hi)) + why);
      return v;
    };
    r.t_ms = number("t_ms", 0, kMaxReplayMs, " (a replay covers at most 1 h)");
    r.ir_left_mv = number("ir_left_mv", 0, 5000);
    r.ir_right_mv = number("ir_right_mv", 0, 5000);
    const size_t di = col["distance_cm"];
    const std::string d = trim(f[di]);
    if (d.empty() || d == "none") r.echo = WaveformRow::Echo::None;
    else if (d == "silent") r.echo = WaveformRow::Echo::Silent;
    else if (d == "stuck") r.echo = WaveformRow::Echo::Stuck;
    else {
      r.echo = WaveformRow::Echo::Distance;
      r.distance_cm = number("distance_cm", 0, 1000);
    }
    if (col.count("serial")) r.serial = trim(f[col["serial"]]);
    if (!w.rows.empty() && r.t_ms < w.rows.back().t_ms)
      throw file_error(name, n, at[col["t_ms"]], "time goes backwards (" + trim(f[col["t_ms"]]) + " ms after " +
                                                     std::to_string(w.rows.back().t_ms) + " ms)");
    w.rows.push_back(r);
  }
  if (col.empty()) throw file_error(name, n, 0, "no header line (expected t_ms,ir_left_mv,ir_right_mv,distance_cm[,serial])");
  if (w.rows.empty()) throw file_error(name, n, 0, "no data rows");
  return w;
}

Waveform read_waveform(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw SimError(path + ": cannot open waveform file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_waveform(ss.str(), path);
}

}  // namespace lmsim
