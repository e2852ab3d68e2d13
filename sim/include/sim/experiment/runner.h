// Runs a Plan: every distinct trial once (groups that share a spec, such as
// Table IV's PID runs and Table V's PWM 150 row, share its run), on `jobs`
// worker processes, with a progress line; then hands each group its records
// in trial order. Each robot is calibrated once (trial.h calibration_key():
// the same seed, robot, configuration and tape) before its trials run, as a
// user calibrates, saves and then runs; the calibrations go first, in
// parallel too, and every trial boots with its robot's saved EEPROM.
//
// A shard (--shard K/N) runs part of the distinct trials: whole robots, every
// Nth in order of first appearance starting with the Kth, so no calibration
// is repeated across shards and the parts of any N add up to the plan.
//
//   RunStats st;
//   Results res = run_plan(plan, RunOptions{2, isatty(2), false}, &st);
//   const std::vector<TrialRecord>& pid = res.at("tracking/tuned/pid");
//
//   TrialList list = distinct_trials(plan);                     // sharded:
//   std::map<size_t, TrialRecord> part = run_trials(list, shard_trials(list, {1, 2}), opt);
//   Results all = assemble(list, merged_parts);                 // throws if a trial is missing
#pragma once
#include <map>
#include <string>
#include <vector>

#include "sim/experiment/protocol.h"
#include "sim/experiment/trial.h"

namespace lmsim::experiment {

using Results = std::map<std::string, std::vector<TrialRecord>>;

struct Shard {
  int index = 1, count = 1;  // K/N, 1 <= K <= N
};
// "2/5" -> {2, 5}; throws SimError naming --shard otherwise.
Shard parse_shard(const std::string& text);

struct RunOptions {
  int jobs = 1;
  bool tty = false;
  bool quiet = false;
};

struct RunStats {
  size_t trials_requested = 0;  // over all groups
  size_t trials_run = 0;        // distinct
  size_t trials_failed = 0;     // could not run (TrialRecord::ok false)
  size_t calibrations = 0;      // robots calibrated (one per distinct calibration key)
  double wall_s = 0;
  double simulated_s = 0;       // the trials' runs, from boot
  double calibration_simulated_s = 0;
  double worker_wall_s = 0;     // sum over trials and calibrations of their own wall time
  std::vector<std::string> failures;  // the first few reasons
};

// The plan's distinct trials in order of first appearance.
struct TrialList {
  std::vector<TrialSpec> trials;
  std::vector<size_t> robot;                         // per trial: its robot (distinct calibration key)
  size_t robots = 0;
  std::map<std::string, std::vector<size_t>> slots;  // group -> distinct index per trial
  std::vector<std::string> first_use;                // per trial: "group:k" where it first appears (--trial)
  size_t requested = 0;
};
TrialList distinct_trials(const Plan& plan);
std::vector<size_t> shard_trials(const TrialList& list, Shard shard);  // ascending distinct indices

// Runs the trials `which` (distinct indices) and the calibrations they need.
std::map<size_t, TrialRecord> run_trials(const TrialList& list, const std::vector<size_t>& which,
                                         const RunOptions& opt, RunStats* stats = nullptr);
// Adds the records' count, failures (the first few, in distinct order, each
// named by its --trial), simulated and worker time to st.
void add_record_stats(const TrialList& list, const std::map<size_t, TrialRecord>& records, RunStats& st);
// Each group's records from the records of every distinct trial; throws
// SimError naming the first trial that has none.
Results assemble(const TrialList& list, const std::map<size_t, TrialRecord>& records);

Results run_plan(const Plan& plan, const RunOptions& opt, RunStats* stats = nullptr);

}  // namespace lmsim::experiment
