#include "sim/experiment/report_md_util.h"

#include <cmath>
#include <cstdio>

#include "sim/error.h"
#include "sim/experiment/paper_values.h"

namespace lmsim::experiment::md {

void Doc::figure(const std::string& file, const std::string& caption) {
  if (figures_) out_ << "![" << caption << "](" << dir_ << "/" << file << ")\n\n";
}

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  std::string s = b;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {  // no "-0.00"
    bool zero = true;
    for (char c : s) zero = zero && (c == '-' || c == '0' || c == '.');
    if (zero) s = s.substr(1);
  }
  return s;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

std::string words(double v) {
  static const char* const names[] = {"zero", "one", "two", "three", "four", "five",
                                      "six",  "seven", "eight", "nine", "ten"};
  return v >= 0 && v <= 10 && v == std::floor(v) ? names[static_cast<int>(v)] : num(v);
}

std::string duration(double s) {
  const long t = std::lround(s);
  if (t < 60) return std::to_string(t) + " s";
  return std::to_string(t / 60) + " min " + std::to_string(t % 60) + " s";
}

std::string interval(double lo, double hi, int decimals) {
  return "[" + fixed(lo, decimals) + ", " + fixed(hi, decimals) + "]";
}

std::string interval(const Interval& p, int decimals) { return interval(p[0], p[1], decimals); }

std::string pct(double v, int decimals) { return fixed(v, decimals) + " %"; }

std::string frac(const CourseGroup& g) { return frac(g.completed, g.trials); }
std::string frac(int k, int n) { return std::to_string(k) + "/" + std::to_string(n); }

int count(const Summary& s) { return static_cast<int>(s.n); }

std::string field(const Summary& s, double Summary::*member, int decimals) {
  if (s.n == 0) return "-";
  return fixed(s.*member, decimals);
}

std::string mean(const Summary& s, int decimals) { return field(s, &Summary::mean, decimals); }

std::string mean_sd(const Summary& s, int decimals) {
  if (s.n == 0) return "-";
  if (s.n == 1) return mean(s, decimals);
  return mean(s, decimals) + " +- " + field(s, &Summary::stddev, decimals);
}

std::string ci(const Summary& s, int decimals) {
  if (s.n < 2) return "-";
  return interval(s.ci95_low, s.ci95_high, decimals);
}

double paper_speed_m_s(double pwm) {
  for (const auto& row : paper::kSpeed)
    if (row.pwm == pwm) return row.speed_m_s;
  return NAN;
}

double manoeuvre_s(const ParamDump& d) {
  // Turn rate at a duty: the line through the two measured spins.
  const double p1 = param_number(d, "cal_pwm"), p2 = param_number(d, "cal_fast_pwm");
  const double w1 = 360.0 / (param_number(d, "spin_ms") / 1000), w2 = 360.0 / (param_number(d, "spin_fast_ms") / 1000);
  const auto deg_s = [&](double pwm) { return p2 == p1 ? w1 : w1 + (w2 - w1) * (pwm - p1) / (p2 - p1); };
  const double turn_deg_s = deg_s(param_number(d, "turn_pwm"));
  const double move_mm_s = deg_s(param_number(d, "avoid_pwm")) * M_PI / 180 * param_number(d, "track_mm") / 2;
  const double mm = param_number(d, "reverse_mm") + param_number(d, "aside_mm") + param_number(d, "pass_mm");
  const double deg = param_number(d, "turn_deg") + param_number(d, "return_deg");
  return param_number(d, "stop_ms") / 1000 + (mm > 0 ? mm / move_mm_s : 0) + (deg > 0 ? deg / turn_deg_s : 0);
}

const ParamDump& firmware(const ExperimentResults& r, const std::string& config) {
  const auto it = r.meta.firmware.find(config);
  if (it == r.meta.firmware.end())
    throw SimError("the results have no parameter dump of the firmware under '" + config + "' (meta.firmware)");
  return it->second;
}

std::string p_value(double p) {
  if (!std::isfinite(p)) return "-";
  if (p < 1e-10) return "< 1e-10";
  char b[32];
  std::snprintf(b, sizeof b, p < 0.001 ? "%.1e" : "%.3f", p);
  return b;
}

}  // namespace lmsim::experiment::md
