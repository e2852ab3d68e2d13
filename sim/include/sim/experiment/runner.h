// Runs a Plan: every distinct trial once (groups that share a spec, such as
// Table IV's PID runs and Table V's PWM 150 row, share its run), on `jobs`
// worker processes, with a progress line; then hands each group its records
// in trial order.
//
//   RunStats st;
//   Results res = run_plan(plan, RunOptions{2, isatty(2), false}, &st);
//   const std::vector<TrialRecord>& pid = res.at("tracking/tuned/pid");
#pragma once
#include <map>
#include <string>
#include <vector>

#include "sim/experiment/protocol.h"
#include "sim/experiment/trial.h"

namespace lmsim::experiment {

using Results = std::map<std::string, std::vector<TrialRecord>>;

struct RunOptions {
  int jobs = 1;
  bool tty = false;
  bool quiet = false;
};

struct RunStats {
  size_t trials_requested = 0;  // over all groups
  size_t trials_run = 0;        // distinct
  size_t trials_failed = 0;     // could not run (TrialRecord::ok false)
  double wall_s = 0;
  double simulated_s = 0;
  double worker_wall_s = 0;     // sum over trials of their own wall time
  std::vector<std::string> failures;  // the first few reasons
};

Results run_plan(const Plan& plan, const RunOptions& opt, RunStats* stats = nullptr);

}  // namespace lmsim::experiment
