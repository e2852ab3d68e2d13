#include "sim/experiment/analysis.h"

#include <gtest/gtest.h>

#include "sim/error.h"
#include "trial_fixtures.h"

namespace {

using namespace lmsim::experiment;

// Reference values are independent of sim/src/stats.cpp: hand arithmetic, a
// printed t table (t_0.975,3 = 3.18245, t_0.975,49 = 2.00958) and, for the
// p-value, Simpson integration of the Student t density.

std::vector<TrialRecord> course(const std::vector<double>& means, bool completed = true) {
  return lmsim::experiment::test::course_trials(means, completed);
}

TEST(ExperimentAnalysis, TrackingTableAgainstKnownValues) {
  const Tracking j = analyze_tracking(course({1, 2, 3, 4}), course({3, 4, 5, 6}));
  const Summary& e = j.pid.error_cm;
  EXPECT_EQ(e.n, 4u);
  EXPECT_DOUBLE_EQ(e.mean, 2.5);
  EXPECT_NEAR(e.stddev, 1.290994449, 1e-9);
  EXPECT_NEAR(e.ci95_low, 2.5 - 3.182446305 * 1.290994449 / 2, 1e-6);
  EXPECT_NEAR(e.ci95_high, 2.5 + 3.182446305 * 1.290994449 / 2, 1e-6);
  EXPECT_EQ(e.min, 1.0);
  EXPECT_EQ(e.max, 4.0);
  ASSERT_TRUE(j.welch);
  EXPECT_NEAR(j.welch->t, 2.190890230, 1e-8);
  EXPECT_NEAR(j.welch->df, 6.0, 1e-9);
  EXPECT_NEAR(j.welch->p_one_tailed, 0.0354938, 2e-6);
  EXPECT_NEAR(j.cohens_d.value(), 2 / 1.290994449, 1e-8);
  EXPECT_NEAR(j.improvement_mean_pct.value(), 100 * 2 / 4.5, 1e-9);
  EXPECT_NEAR(j.improvement_sd_pct.value(), 0, 1e-9);
  EXPECT_EQ(j.pid.completed, 4);
  EXPECT_NEAR(j.pid.rmse_pooled_cm, std::sqrt((1 + 4 + 9 + 16) / 4.0), 1e-12);
}

TEST(ExperimentAnalysis, TrialsThatNeverFollowedDoNotCount) {
  std::vector<TrialRecord> pid = course({1, 2}, false);
  pid[1].error_frames = 0;
  TrialRecord broken;
  broken.ok = false;
  pid.push_back(broken);
  const Tracking j = analyze_tracking(pid, {});
  EXPECT_EQ(j.pid.trials, 3);
  EXPECT_EQ(j.pid.ran, 2);
  EXPECT_EQ(j.pid.completed, 0);
  EXPECT_EQ(j.pid.error_cm.n, 1u);
  EXPECT_FALSE(j.welch);
  EXPECT_FALSE(j.cohens_d);
  EXPECT_EQ(j.pid.failure_places.size(), 1u);  // both ended at the same place
}

TEST(ExperimentAnalysis, ThePapersOwnNumbers) {
  const PaperChecks c = paper_consistency();
  const double h_pid = 2.009575234 * 0.34 / std::sqrt(50.0), h_onoff = 2.009575234 * 0.52 / std::sqrt(50.0);
  EXPECT_NEAR(c.pid_ci_implied[0], 1.18 - h_pid, 1e-6);  // 1.0834, printed 1.06
  EXPECT_NEAR(c.pid_ci_implied[1], 1.18 + h_pid, 1e-6);  // 1.2766, printed 1.30
  EXPECT_NEAR(c.onoff_ci_implied[0], 2.08 - h_onoff, 1e-6);
  EXPECT_NEAR(c.cohens_d_implied, 0.9 / std::sqrt((0.52 * 0.52 + 0.34 * 0.34) / 2), 1e-9);  // 2.049
  EXPECT_NEAR(c.welch.t, 10.24315771, 1e-6);
  EXPECT_NEAR(c.welch.df, 84.42234647, 1e-6);  // printed 98: the pooled test's
  EXPECT_EQ(c.pooled.df, 98);
  EXPECT_LT(c.welch.p_one_tailed, 1e-15);
  EXPECT_NEAR(c.improvement_mean_pct_implied, 43.269, 1e-3);
  EXPECT_NEAR(c.improvement_sd_pct_implied, 34.615, 1e-3);
  EXPECT_NEAR(c.power_weighted_ma_implied, 407.8, 1e-9);  // printed 412
  EXPECT_NEAR(c.power_duty_sum_pct, 100, 1e-9);
  EXPECT_NEAR(c.power_runtime_h_at_printed_ma, 2200 / 412.0, 1e-9);  // 5.34, printed 5.2
  EXPECT_NEAR(c.detection_mean_of_rows_pct, 95.75, 1e-9);  // printed overall 96.7
  // Table VII's intervals do follow from its means and SDs.
  EXPECT_NEAR(c.fsm_ci.at(0).implied[0], 1.157370, 1e-6);
  EXPECT_NEAR(c.fsm_ci.at(3).implied[1], 3.727357, 1e-6);
}

TEST(ExperimentAnalysis, BenchCountsPings) {
  std::vector<TrialRecord> r(2);
  r[0].window_pings.pings = 40;
  r[0].window_pings.correct = 40;
  r[0].window_pings.longest_correct_run = 40;
  r[0].window_pings.first_near_t_s = 0.05;
  r[0].events.detect_s = 0.15;
  r[0].events.avoid_s = 0.25;
  r[1].window_pings.pings = 40;
  r[1].window_pings.correct = 38;
  r[1].window_pings.longest_correct_run = 2;
  r[0].obstacle_mm = 250;
  const BenchRow j = analyze_bench(20, r);
  EXPECT_DOUBLE_EQ(j.detection_pct, 97.5);
  EXPECT_DOUBLE_EQ(j.debounced_pct, 50);
  EXPECT_DOUBLE_EQ(j.recognized_pct, 50);
  EXPECT_EQ(j.reaction_ms.n, 1u);
  EXPECT_NEAR(j.reaction_ms.mean, 200, 1e-9);
  EXPECT_DOUBLE_EQ(j.threshold_cm, 25);
}

TEST(ExperimentAnalysis, PowerWeightsThePapersCurrents) {
  TrialRecord t;
  t.mode_s = {60, 25, 8, 5, 2};  // the paper's duty, in seconds
  const Power j = analyze_power({t});
  EXPECT_NEAR(j.weighted_ma, 407.8, 1e-9);
  EXPECT_NEAR(j.modes.at(1).duty_pct, 25, 1e-9);
  EXPECT_NEAR(j.runtime_h, 2200 / 407.8, 1e-9);
}

TEST(ExperimentAnalysis, FsmIntervalsAndSuccess) {
  const std::vector<TrialRecord> enc = lmsim::experiment::test::two_encounters();
  std::vector<TrialRecord> loss(1);
  loss[0].events.search_s = 3;
  loss[0].events.found_s = 3.4;
  loss[0].completed = true;
  const Fsm j = analyze_fsm(enc, loss);
  EXPECT_NEAR(j.detect_to_avoid.s.mean, 1.1, 1e-12);
  EXPECT_DOUBLE_EQ(j.detect_to_avoid.success_pct, 100);
  EXPECT_NEAR(j.avoid_completion.s.mean, 2.9, 1e-12);
  EXPECT_DOUBLE_EQ(j.avoid_completion.success_pct, 50);
  EXPECT_DOUBLE_EQ(j.reacquisition.success_pct, 50);
  EXPECT_NEAR(j.threshold_to_brake_ms.mean, 250, 1e-9);
  EXPECT_NEAR(j.recovery.s.mean, 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(j.recovery.success_pct, 100);
}

// The ablation rows quote each configuration's parameter dump; a run without one is a clear error.
TEST(ExperimentAnalysis, AblationsQuoteTheRecordedDumps) {
  const Plan plan = plan_experiment("ablation", Protocol::quick_protocol(), {}, "fw.elf", 1);
  std::map<std::string, ParamDump> firmware;
  for (const Group& g : plan.groups) firmware[g.config] = {{"obstacle_mm", "300"}, {"samples", "5"}};
  firmware["tuned-obstacle-200"]["obstacle_mm"] = "200";
  for (const char* c : {"tuned-paper-gains", "tuned", "tuned-binary", "tuned-paper-avoid", "tuned-paper-spiral",
                        "tuned-samples-1"})
    for (const auto& [k, v] : ParamDump{{"kp", "1"}, {"ki", "2"}, {"kd", "3"}, {"line_mode", "binary"},
                                        {"reverse_mm", "124"}, {"turn_deg", "90"}, {"aside_mm", "100"},
                                        {"spiral0_mm", "50"}, {"spiral_mm", "300"}})
      firmware[c][k] = v;
  const ExperimentResults r = analyze_results(plan, {}, Protocol::quick_protocol(), firmware);
  ASSERT_EQ(r.ablation.size(), ablations().size());
  bool seen = false;
  for (const AblationRow& a : r.ablation) {
    if (a.config != "tuned-obstacle-200") continue;
    EXPECT_EQ(a.changes, "obstacle threshold 20 cm (paper) instead of 30 cm");
    EXPECT_EQ(a.result.trials, 0);  // no trial ran: an empty group, not an error
    seen = true;
  }
  EXPECT_TRUE(seen);
  EXPECT_EQ(r.meta.firmware.at("tuned").at("obstacle_mm"), "300");
  EXPECT_TRUE(r.tracking.empty());  // the plan had no Table IV
  firmware.erase("tuned-binary");
  try {
    analyze_results(plan, {}, Protocol::quick_protocol(), firmware);
    ADD_FAILURE() << "an ablation without its configuration's dump was described";
  } catch (const lmsim::SimError& e) {
    EXPECT_NE(std::string(e.what()).find("'tuned-binary'"), std::string::npos) << e.what();
  }
}

}  // namespace
