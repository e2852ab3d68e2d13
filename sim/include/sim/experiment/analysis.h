// From trial records to the paper's tables, as the typed sections of the
// results (results.h). Every statistic comes from sim/stats.h (t-based 95 %
// CIs, one-tailed Welch test, Cohen's d). Per-trial values are what the
// paper's n counts: Table IV's "mean" is the mean over the trials of each
// trial's mean |lateral error|, its SD the SD of those values, min/max their
// extremes.
//
//   Tracking t = analyze_tracking(res.at("tracking/tuned/pid"), res.at("tracking/tuned/onoff"));
//   t.pid.error_cm.mean, t.welch->p_one_tailed, *t.cohens_d ...
//   ExperimentResults all = analyze_results(plan, res, protocol, firmware);  // every section the plan has
#pragma once
#include <string>
#include <vector>

#include "sim/experiment/protocol.h"
#include "sim/experiment/results.h"
#include "sim/experiment/runner.h"
#include "sim/stats.h"

namespace lmsim::experiment {

// Table IV: per-trial mean |error|, Welch test (H1: on-off worse), Cohen's d, improvement.
Tracking analyze_tracking(const std::vector<TrialRecord>& pid, const std::vector<TrialRecord>& onoff);
// Everything Tables IV and V say about one group of course runs.
CourseGroup analyze_course(const std::vector<TrialRecord>& r);
// The Fig.: RMSE over the first window of each run, and trial 0's traces.
Figure analyze_figure(const std::vector<TrialRecord>& pid, const std::vector<TrialRecord>& onoff);
// Table V, one base PWM.
SpeedRow analyze_speed(int pwm, const std::vector<TrialRecord>& r);
// Table VI, one distance (held robot), and the false positives on the clear course.
BenchRow analyze_bench(double distance_cm, const std::vector<TrialRecord>& r);
FalsePositives analyze_false_positives(const std::vector<TrialRecord>& clear);
// Table VII: obstacle encounters and line losses.
Fsm analyze_fsm(const std::vector<TrialRecord>& encounter, const std::vector<TrialRecord>& lineloss);
// Table VIII: time per operating mode over the runs, weighted current, runtime.
Power analyze_power(const std::vector<TrialRecord>& r);
// One ablation group, by its protocol (tracking, encounter, lineloss-unrecoverable).
AblationResult analyze_ablation(const std::string& protocol, const std::vector<TrialRecord>& r);
// What the paper's own published numbers imply (CIs, Welch df, d, Table VIII sums).
PaperChecks paper_consistency();

// Every section the plan has. firmware: each configuration's parameter dump
// (results_firmware.h), which the ablations' descriptions quote; it becomes meta.firmware.
ExperimentResults analyze_results(const Plan& plan, const Results& res, const Protocol& p,
                                  const std::map<std::string, ParamDump>& firmware);

}  // namespace lmsim::experiment
