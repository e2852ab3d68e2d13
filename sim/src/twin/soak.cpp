#include "sim/twin/soak.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "sim/twin/report.h"

namespace lmsim::twin {
namespace {

constexpr size_t kDriftLaps = 10;

double mean_of(const std::vector<LapReport>& laps, size_t from, size_t to) {
  double sum = 0;
  for (size_t i = from; i < to; ++i) sum += laps[i].mean_cm;
  return to > from ? sum / static_cast<double>(to - from) : 0;
}

void check(SoakReport& r) {
  const TwinResult& run = r.run;
  auto problem = [&](const std::string& p) { r.problems.push_back(p); };
  if (run.end_reason != "timeout") problem("the run ended before its time: " + run.end_reason);
  if (run.resets > 0) problem(std::to_string(run.resets) + " resets");
  if (run.collisions > 0) problem(std::to_string(run.collisions) + " collisions");
  if (run.final_status.empty()) problem("no answer to status at the end");
  if (r.miss != 0) problem("status: miss=" + std::to_string(r.miss) + " (ticks missed)");
  if (r.rxov != 0) problem("status: rxov=" + std::to_string(r.rxov) + " (received bytes lost)");
  if (r.drops != 0) problem("status: drops=" + std::to_string(r.drops) + " (telemetry rows dropped)");
  if (r.stack_free < kMinFreeStackBytes)
    problem("status: stack=" + std::to_string(r.stack_free) + " B never touched, below " +
            std::to_string(kMinFreeStackBytes));
  if (run.laps.size() < 2) {
    problem("fewer than 2 laps in " + std::to_string(static_cast<int>(r.minutes)) + " min");
    return;
  }
  if (r.lap_max_s > 1.5 * r.lap_median_s) {
    char b[96];
    std::snprintf(b, sizeof b, "a lap took %.1f s, more than 1.5 x the median %.1f s", r.lap_max_s, r.lap_median_s);
    problem(b);
  }
  if (run.laps.size() >= 2 * kDriftLaps && r.last_laps_mean_cm > 1.5 * r.first_laps_mean_cm + 0.2) {
    char b[96];
    std::snprintf(b, sizeof b, "drift: the last 10 laps %.2f cm from the line, the first 10 %.2f cm", r.last_laps_mean_cm,
                  r.first_laps_mean_cm);
    problem(b);
  }
}

}  // namespace

long status_field(const std::string& status, const std::string& name) {
  const std::string key = " " + name + "=";
  const size_t at = status.find(key);
  if (at == std::string::npos) return -1;
  const char* p = status.c_str() + at + key.size();
  if (*p < '0' || *p > '9') return -1;
  return std::strtol(p, nullptr, 10);
}

SoakReport run_soak(const SoakOptions& opt) {
  TwinOptions o = opt.twin;
  o.laps = 1000000;  // lap until the time is up
  o.max_time_s = opt.minutes * 60;
  o.status_at_end = true;
  o.keep_trace = false;
  SoakReport r;
  r.minutes = opt.minutes;
  r.run = run_twin(o);
  const std::vector<LapReport>& laps = r.run.laps;
  if (!laps.empty()) {
    std::vector<double> t;
    for (const LapReport& l : laps) t.push_back(l.time_s);
    std::sort(t.begin(), t.end());
    r.lap_median_s = t[t.size() / 2];
    r.lap_min_s = t.front();
    r.lap_max_s = t.back();
    const size_t n = std::min(kDriftLaps, laps.size());
    r.first_laps_mean_cm = mean_of(laps, 0, n);
    r.last_laps_mean_cm = mean_of(laps, laps.size() - n, laps.size());
  }
  r.miss = status_field(r.run.final_status, "miss");
  r.drops = status_field(r.run.final_status, "drops");
  r.rxov = status_field(r.run.final_status, "rxov");
  r.stack_free = status_field(r.run.final_status, "stack");
  check(r);
  return r;
}

void print_soak(std::ostream& out, const SoakReport& r) {
  char b[256];
  auto row = [&](const char* k, const std::string& v) {
    std::snprintf(b, sizeof b, "  %-34s ", k);
    out << b << v << "\n";
  };
  auto f = [&](const char* fmt, double x, double y = 0, double z = 0) {
    std::snprintf(b, sizeof b, fmt, x, y, z);
    return std::string(b);
  };
  out << "LineMaster soak: " << f("%.0f", r.minutes) << " min on track '" << r.run.track << "', configuration '"
      << r.run.config << "'\n";
  row("result", r.problems.empty() ? "passed" : "FAILED");
  for (const std::string& p : r.problems) row("  problem", p);
  row("laps", f("%.0f (%.0f cm each)", static_cast<double>(r.run.laps.size()), r.run.track_length_cm));
  row("lap time median / min / max [s]", f("%.2f / %.2f / %.2f", r.lap_median_s, r.lap_min_s, r.lap_max_s));
  row("tracking error mean / max [cm]", f("%.2f / %.2f", r.run.tracking.mean, r.run.tracking.max));
  row("first / last 10 laps, mean [cm]", f("%.2f / %.2f", r.first_laps_mean_cm, r.last_laps_mean_cm));
  row("entries into SEARCH", std::to_string(r.run.line_lost_events));
  row("resets / collisions", f("%.0f / %.0f", r.run.resets, r.run.collisions));
  row("status at the end", r.run.final_status.empty() ? "(no answer)" : r.run.final_status);
  row("simulation", f("%.0f s simulated in %.1f s: %.0fx real time", r.run.sim_time_s, r.run.wall_time_s,
                      r.run.realtime_factor));
}

nlohmann::json soak_json(const SoakReport& r) {
  const nlohmann::json laps = twin_json(r.run)["laps"];
  return {{"passed", r.problems.empty()},
          {"problems", r.problems},
          {"minutes", r.minutes},
          {"track", r.run.track},
          {"config", r.run.config},
          {"end_reason", r.run.end_reason},
          {"laps", laps},
          {"lap_median_s", r.lap_median_s},
          {"lap_min_s", r.lap_min_s},
          {"lap_max_s", r.lap_max_s},
          {"tracking_mean_cm", r.run.tracking.mean},
          {"tracking_max_cm", r.run.tracking.max},
          {"first_laps_mean_cm", r.first_laps_mean_cm},
          {"last_laps_mean_cm", r.last_laps_mean_cm},
          {"search_entries", r.run.line_lost_events},
          {"resets", r.run.resets},
          {"collisions", r.run.collisions},
          {"status", r.run.final_status},
          {"miss", r.miss},
          {"drops", r.drops},
          {"rxov", r.rxov},
          {"stack_free", r.stack_free},
          {"sim_time_s", r.run.sim_time_s},
          {"wall_time_s", r.run.wall_time_s}};
}

}  // namespace lmsim::twin
