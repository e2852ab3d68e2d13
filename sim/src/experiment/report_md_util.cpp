#include "sim/experiment/report_md_util.h"

#include <cmath>
#include <cstdio>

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

std::string duration(double s) {
  const long t = std::lround(s);
  if (t < 60) return std::to_string(t) + " s";
  return std::to_string(t / 60) + " min " + std::to_string(t % 60) + " s";
}

std::string interval(const nlohmann::json& p, int decimals) {
  if (!p.is_array() || p.size() != 2) return "-";
  return "[" + fixed(p[0].get<double>(), decimals) + ", " + fixed(p[1].get<double>(), decimals) + "]";
}

int count(const nlohmann::json& s) { return s.is_object() && s.contains("n") ? s["n"].get<int>() : 0; }

std::string field(const nlohmann::json& s, const char* key, int decimals) {
  if (count(s) == 0 || !s.contains(key) || s[key].is_null()) return "-";
  return fixed(s[key].get<double>(), decimals);
}

std::string mean(const nlohmann::json& s, int decimals) { return field(s, "mean", decimals); }

std::string mean_sd(const nlohmann::json& s, int decimals) {
  if (count(s) == 0) return "-";
  if (count(s) == 1) return mean(s, decimals);
  return mean(s, decimals) + " +- " + field(s, "sd", decimals);
}

std::string ci(const nlohmann::json& s, int decimals) {
  if (count(s) < 2) return "-";
  return interval(s["ci95"], decimals);
}

std::string p_value(double p) {
  if (!std::isfinite(p)) return "-";
  if (p < 1e-10) return "< 1e-10";
  char b[32];
  std::snprintf(b, sizeof b, p < 0.001 ? "%.1e" : "%.3f", p);
  return b;
}

}  // namespace lmsim::experiment::md
