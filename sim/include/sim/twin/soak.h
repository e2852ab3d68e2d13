// A long run: the firmware on the twin lapping a closed track (the built-in
// `oval`) for an hour of simulated time, as a robot left running at an
// exhibition. What has to hold for the whole hour, and what the report
// checks: it is still following at the end (no stop, reset, stuck or crash);
// `status` at the end shows no missed tick, no received byte lost, no
// telemetry row dropped, and at least kMinFreeStackBytes of stack never
// touched; no collision; no lap slower than 1.5 x the median lap; the last
// ten laps follow the line about as well as the first ten (no drift).
//
//   lmsim::twin::SoakOptions o;
//   o.twin.elf = "build/avr/bin/linemaster.elf";
//   o.minutes = 60;
//   lmsim::twin::SoakReport r = lmsim::twin::run_soak(o);
//   if (!r.problems.empty()) ...
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/twin/twin.h"

namespace lmsim::twin {

constexpr long kMinFreeStackBytes = 400;  // as lmsim bench's test

struct SoakOptions {
  SoakOptions() { twin.track = "oval"; }
  TwinOptions twin;  // its track must be closed (Track::closed)
  double minutes = 60;
};

struct SoakReport {
  TwinResult run;
  double minutes = 0;
  double lap_median_s = 0, lap_min_s = 0, lap_max_s = 0;
  double first_laps_mean_cm = 0, last_laps_mean_cm = 0;  // mean |lateral| over the first and last 10 laps
  long miss = -1, drops = -1, rxov = -1, stack_free = -1;  // from `status` at the end; -1: not in the reply
  std::vector<std::string> problems;                     // empty: the soak passed
};

SoakReport run_soak(const SoakOptions& opt);
// A "name=123" field of a `status` reply, or -1.
long status_field(const std::string& status, const std::string& name);
void print_soak(std::ostream& out, const SoakReport& r);
nlohmann::json soak_json(const SoakReport& r);

}  // namespace lmsim::twin
