#include "sim/experiment/firmware_log.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace lmsim::experiment {

FirmwareLog parse_firmware_log(const std::vector<SerialLine>& lines) {
  FirmwareLog log;
  TelemetryLayout layout;  // the contract's, until the firmware prints its header
  for (const SerialLine& l : lines) {
    const std::string& s = l.text;
    if (s.rfind("# ", 0) == 0) {
      const size_t eq = s.find('=');
      if (eq != std::string::npos && s.find(' ', 2) > eq) log.params[s.substr(2, eq - 2)] = s.substr(eq + 1);
      continue;
    }
    if (is_telemetry_header(s)) {
      TelemetryLayout::from_header(s, &layout);  // lacking a column: rows fail to parse and are skipped
      continue;
    }
    TelemetryRow row;
    if (parse_telemetry_row(s, &row, nullptr, nullptr, layout)) log.rows.push_back(LoggedRow{l.t_s, row});
  }
  return log;
}

int param_int(const FirmwareLog& log, const std::string& name, int fallback) {
  const auto it = log.params.find(name);
  if (it == log.params.end() || it->second.empty()) return fallback;
  char* end = nullptr;
  const long v = std::strtol(it->second.c_str(), &end, 10);
  return end == it->second.c_str() ? fallback : static_cast<int>(v);
}

namespace {

// A dist_mm entry: mm, "<20" (too close), ">4000", "none" or "fault".
PingReading reading(double t_s, const std::string& dist) {
  PingReading p{t_s, false, 0};
  if (dist == "<20") {
    p.ranged = true;
  } else if (!dist.empty() && dist[0] >= '0' && dist[0] <= '9') {
    p.ranged = true;
    p.distance_cm = std::atoi(dist.c_str()) / 10.0;
  }
  return p;
}

}  // namespace

std::vector<PingReading> pings(const FirmwareLog& log, double from_s, double to_s) {
  std::vector<PingReading> out;
  for (const LoggedRow& r : log.rows) {
    if (r.t_s <= from_s || r.t_s > to_s) continue;
    const size_t n = r.row.echoes.size();
    const bool each = r.row.dists.size() == n;
    for (size_t i = 0; i < n; ++i) {
      if (each) out.push_back(reading(r.t_s, r.row.dists[i]));
      else if (i + 1 == n && !r.row.dists.empty()) out.push_back(reading(r.t_s, r.row.dists.back()));
      else out.push_back(PingReading{r.t_s, false, 0});
    }
  }
  return out;
}

bool reading_correct(double measured_cm, double truth_cm) {
  return std::fabs(measured_cm - truth_cm) <= std::max(2.0, 0.1 * truth_cm);
}

PingStats ping_stats(const std::vector<PingReading>& p, double truth_cm, double threshold_cm) {
  PingStats s;
  int run = 0;
  for (const PingReading& r : p) {
    ++s.pings;
    if (r.ranged) ++s.ranged;
    if (r.ranged && r.distance_cm < threshold_cm) {
      ++s.near;
      if (s.first_near_t_s < 0) s.first_near_t_s = r.t_s;
    }
    const bool ok = r.ranged && truth_cm >= 0 && reading_correct(r.distance_cm, truth_cm);
    if (ok) {
      ++s.correct;
      if (s.first_correct_t_s < 0) s.first_correct_t_s = r.t_s;
      s.longest_correct_run = std::max(s.longest_correct_run, ++run);
    } else {
      run = 0;
    }
  }
  return s;
}

FsmEvents fsm_events(const std::vector<twin::StateChange>& states, const FirmwareLog& log, double go_t_s) {
  FsmEvents e;
  double last_detect = -1, avoid_t = -1, recover_t = -1, search_t = -1;
  for (const twin::StateChange& c : states) {
    const double t = c.t_s - go_t_s;
    if (c.state == lm::RunState::Detect) {
      ++e.detect_entries;
      if (avoid_t < 0) last_detect = t;
    } else if (c.state == lm::RunState::Avoid) {
      ++e.avoid_entries;
      if (avoid_t < 0) avoid_t = t;
    } else if (c.state == lm::RunState::Recover) {
      if (avoid_t >= 0 && recover_t < 0) recover_t = t;
    } else if (c.state == lm::RunState::Search) {
      if (search_t < 0) search_t = t;
      if (recover_t >= 0 && e.reacquire_s < 0) e.reacquired_via_search = true;
    } else if (c.state == lm::RunState::Follow) {
      if (recover_t >= 0 && e.reacquire_s < 0) e.reacquire_s = t;
      if (search_t >= 0 && e.found_s < 0) e.found_s = t;
    }
  }
  e.detect_s = last_detect;
  e.avoid_s = avoid_t;
  e.recover_s = recover_t;
  e.search_s = search_t;
  if (avoid_t >= 0) {
    for (const LoggedRow& r : log.rows) {
      if (r.t_s - go_t_s < avoid_t - 1e-9 || r.row.state != lm::RunState::Avoid) continue;
      if (r.row.dir == "RR") {
        e.reverse_s = r.t_s - go_t_s;
        break;
      }
    }
  }
  return e;
}

}  // namespace lmsim::experiment
