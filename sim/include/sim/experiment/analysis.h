// From trial records to the paper's tables, as the JSON sections of
// results.json. Every statistic comes from sim/stats.h (t-based 95 % CIs,
// one-tailed Welch test, Cohen's d). Per-trial values are what the paper's
// n counts: Table IV's "mean" is the mean over 50 trials of each trial's mean
// |lateral error|, its SD the SD of those 50 values, min/max their extremes.
//
//   nlohmann::json t = analyze_tracking(res.at("tracking/tuned/pid"), res.at("tracking/tuned/onoff"));
//   t["pid"]["mean"], t["welch"]["p_one_tailed"], t["cohens_d"] ...
//   nlohmann::json all = analyze_results(plan, res, protocol);   // every section the plan has
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/experiment/protocol.h"
#include "sim/experiment/runner.h"
#include "sim/stats.h"

namespace lmsim::experiment {

// {n, mean, sd, min, max, ci95: [lo, hi], rmse}; null fields when n = 0.
nlohmann::json summary_json(const stats::Summary& s);
nlohmann::json summary_of(const std::vector<double>& x);

// Table IV: per-trial mean |error|, Welch test (H1: on-off worse), Cohen's d, improvement.
nlohmann::json analyze_tracking(const std::vector<TrialRecord>& pid, const std::vector<TrialRecord>& onoff);
// The Fig.: RMSE over the first window of each run, and trial 0's traces.
nlohmann::json analyze_figure(const std::vector<TrialRecord>& pid, const std::vector<TrialRecord>& onoff);
// Table V, one base PWM.
nlohmann::json analyze_speed(int pwm, const std::vector<TrialRecord>& r);
// Table VI, one distance (held robot), and the false positives on the clear course.
nlohmann::json analyze_bench(double distance_cm, const std::vector<TrialRecord>& r);
nlohmann::json analyze_false_positives(const std::vector<TrialRecord>& clear);
// Table VII: obstacle encounters and line losses.
nlohmann::json analyze_fsm(const std::vector<TrialRecord>& encounter, const std::vector<TrialRecord>& lineloss);
// Table VIII: time per operating mode over the runs, weighted current, runtime.
nlohmann::json analyze_power(const std::vector<TrialRecord>& r);
// One ablation group, by its protocol (tracking, encounter, lineloss-unrecoverable).
nlohmann::json analyze_ablation(const std::string& protocol, const std::vector<TrialRecord>& r);
// What the paper's own published numbers imply (CIs, Welch df, d, Table VIII sums).
nlohmann::json paper_consistency();

nlohmann::json analyze_results(const Plan& plan, const Results& res, const Protocol& p);

}  // namespace lmsim::experiment
