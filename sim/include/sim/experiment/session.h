// One `lmsim experiment` or `lmsim tune` invocation from options to the
// results object: plan the trials, run them in parallel (the tune sweep in
// the same pass as the rest), derive and verify the ZN gains, analyse, and
// stamp the run (command, seeds, firmware and the parameters it printed under
// each configuration, wall time).
//
//   SessionOptions o;
//   o.experiment = "all"; o.quick = true; o.elf = elf; o.jobs = 2;
//   ExperimentResults results = run_session(o);
//   results.meta.wall_time_s, results.tracking.at("tuned").pid ...
//
// Or in parts, on as many machines: run_session_part() with o.shard = {K, N}
// on each, then merge_session() of the N parts gives the same results (the
// tuning check on the course, which depends on the whole sweep, runs there).
#pragma once
#include <stdint.h>

#include <string>
#include <vector>

#include "sim/experiment/results.h"
#include "sim/experiment/shard.h"

namespace lmsim::experiment {

struct SessionOptions {
  std::string experiment = "all";  // protocol.h names, or "tune"
  bool quick = false;
  int trials = 0;                  // > 0: this many trials in every group
  int jobs = 1;
  uint32_t seed = 1;
  std::vector<std::string> configs = {"paper", "tuned"};
  std::string tune_config = "tuned";
  std::string robot_json;          // "" = the nominal robot; else robot_json_text() of a robot file
  std::string elf;
  Shard shard;                     // run_session_part(): which part
  bool tty = false, quiet = false;
  std::string command_line;
};

ExperimentResults run_session(const SessionOptions& o);
Part run_session_part(const SessionOptions& o);

// The protocol these options ask for: the full or quick one, every group's n set by o.trials when given.
Protocol protocol_for(const SessionOptions& o);
// The parts (checked with check_parts) as one session; `merging` gives the
// jobs, the progress and the ELF for the tuning check (it must be the parts').
ExperimentResults merge_session(const std::vector<Part>& parts, const SessionOptions& merging);

// A short fingerprint of a file (size and FNV-1a 64 of its bytes), to say which firmware ran.
std::string file_fingerprint(const std::string& path);

}  // namespace lmsim::experiment
