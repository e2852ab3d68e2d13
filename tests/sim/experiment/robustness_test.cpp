// `lmsim experiment robustness` (robustness.h): its plan, its sweep points,
// and the analysis of one cell from hand-made records.
#include "sim/experiment/robustness.h"

#include <gtest/gtest.h>

#include <set>

#include "sim/experiment/protocol.h"
#include "sim/world/robot_spec.h"
#include "sim/world/track.h"

namespace {

using namespace lmsim;
using namespace lmsim::experiment;

Plan full_plan() {
  Plan plan;
  add_robustness(plan, Protocol::full(), resolve_config("tuned"), "fw.elf", 1);
  return plan;
}

TEST(ExperimentRobustness, FullPlanHasEveryRobotTrackAndPwm) {
  const Protocol p = Protocol::full();
  const Plan plan = full_plan();
  size_t sweep_robots = 0;
  for (const world::EnvelopeParam& e : world::envelope()) sweep_robots += sweep_values(e, p.robustness_sweep_points).size();
  EXPECT_EQ(plan.groups.size(), (2 + sweep_robots) * 2 * p.robustness_pwms.size());
  EXPECT_GE(p.robustness_joint_n, 20);
  EXPECT_EQ(p.robustness_pwms, (std::vector<int>{100, 150, 200, 255}));
  for (const char* track : {"paper", "curves15"})
    for (int pwm : p.robustness_pwms) {
      const std::string v = std::string("/") + track + "/pwm" + std::to_string(pwm);
      const Group* nominal = plan.find("robustness/tuned/nominal" + v);
      const Group* joint = plan.find("robustness/tuned/joint" + v);
      ASSERT_NE(nominal, nullptr) << v;
      ASSERT_NE(joint, nullptr) << v;
      EXPECT_EQ(nominal->trials.size(), static_cast<size_t>(p.robustness_nominal_n));
      EXPECT_EQ(joint->trials.size(), static_cast<size_t>(p.robustness_joint_n));
      EXPECT_EQ(joint->trials[3].base_pwm, pwm);
      EXPECT_EQ(world::Track::from_json_text(nominal->trials[0].track_json, "t").name(), track);
      EXPECT_NE(plan.find("robustness/tuned/battery_v=6.5" + v), nullptr);
    }
  const Group* box = plan.find("robustness/tuned/nominal/paper/pwm150");
  EXPECT_FALSE(world::Track::from_json_text(box->trials[0].track_json, "t").obstacles().empty());
}

TEST(ExperimentRobustness, JointRobotsDifferPerTrialAndKeepTheirTapeAcrossTracks) {
  const Plan plan = full_plan();
  const Group* paper = plan.find("robustness/tuned/joint/paper/pwm100");
  const Group* curves = plan.find("robustness/tuned/joint/curves15/pwm255");
  std::set<std::string> robots;
  for (size_t i = 0; i < paper->trials.size(); ++i) {
    const TrialSpec& a = paper->trials[i];
    const TrialSpec& b = curves->trials[i];
    EXPECT_EQ(a.robot_json, b.robot_json);  // the same robot, so one calibration
    EXPECT_EQ(calibration_key(a), calibration_key(b));
    EXPECT_EQ(world::Track::from_json_text(a.track_json, "a").line_width_cm(),
              world::Track::from_json_text(b.track_json, "b").line_width_cm());
    robots.insert(a.robot_json);
    EXPECT_EQ(world::parse_robot_json(a.robot_json, "r").name, "joint-" + std::to_string(a.seed));
  }
  EXPECT_EQ(robots.size(), paper->trials.size());
}

TEST(ExperimentRobustness, SweepRobotsChangeOneParameter) {
  const Plan plan = full_plan();
  const Group* g = plan.find("robustness/tuned/motor_gain.left=0.85/paper/pwm150");
  ASSERT_NE(g, nullptr);
  const world::RobotSpec r = world::parse_robot_json(g->trials[0].robot_json, "r");
  EXPECT_EQ(r.motor_gain[0], 0.85);
  EXPECT_EQ(r.motor_gain[1], 1.0);
  EXPECT_EQ(r.battery_v, world::RobotSpec{}.battery_v);
  const Group* tape = plan.find("robustness/tuned/line_width_cm=1.8/curves15/pwm150");
  ASSERT_NE(tape, nullptr);
  EXPECT_EQ(world::Track::from_json_text(tape->trials[0].track_json, "t").line_width_cm(), 1.8);
}

TEST(ExperimentRobustness, SweepValuesSpanTheRangeWithoutTheNominal) {
  const world::EnvelopeParam& battery = *world::envelope_param("battery_v");  // 6.5 .. 8.4, nominal 7.4
  EXPECT_EQ(sweep_values(battery, 2), (std::vector<double>{6.5, 8.4}));
  const std::vector<double> four = sweep_values(battery, 4);
  ASSERT_EQ(four.size(), 4u);
  EXPECT_EQ(four.front(), 6.5);
  EXPECT_EQ(four.back(), 8.4);
  const world::EnvelopeParam& left = *world::envelope_param("motor_gain.left");  // 0.85 .. 1.15, nominal 1
  EXPECT_EQ(sweep_values(left, 3), (std::vector<double>{0.85, 1.15}));
  EXPECT_EQ(sweep_robot_name(left, 0.85), "motor_gain.left=0.85");
}

TEST(ExperimentRobustness, QuickPlanIsSmall) {
  Plan plan;
  add_robustness(plan, Protocol::quick_protocol(), resolve_config("tuned"), "fw.elf", 1);
  size_t trials = 0;
  for (const Group& g : plan.groups) trials += g.trials.size();
  EXPECT_LE(trials, 20u);
  EXPECT_GT(trials, 0u);
}

TEST(ExperimentRobustness, CellCountsCompletionsTheBoxAndLaps) {
  std::vector<TrialRecord> r(4);
  r[0].completed = true, r[0].obstacle_met = true, r[0].obstacle_avoided = true;
  r[0].error_frames = 10, r[0].error_mean_cm = 1.0, r[0].run_time_s = 40, r[0].progress_cm = 1900;
  r[1].completed = true, r[1].obstacle_met = true, r[1].obstacle_avoided = true;
  r[1].error_frames = 10, r[1].error_mean_cm = 2.0, r[1].run_time_s = 30, r[1].progress_cm = 1900;
  r[2].obstacle_met = true, r[2].end_reason = "stuck (no progress for 30 s, state AVOID)";
  r[2].error_frames = 10, r[2].error_mean_cm = 3.0, r[2].run_time_s = 80, r[2].progress_cm = 1000;
  r[3].ok = false, r[3].error = "calibration: cal auto failed";
  const RobustnessCell c = analyze_robustness_cell("paper", 200, r);
  EXPECT_EQ(c.track, "paper");
  EXPECT_EQ(c.pwm, 200);
  EXPECT_EQ(c.trials, 4);
  EXPECT_EQ(c.ran, 3);
  EXPECT_EQ(c.completed, 2);
  EXPECT_EQ(c.met_box, 3);
  EXPECT_EQ(c.passed_box, 2);
  EXPECT_DOUBLE_EQ(c.error_cm.mean, 2.0);
  EXPECT_DOUBLE_EQ(c.lap_s.mean, 35);
  EXPECT_DOUBLE_EQ(c.lap_s.min, 30);
  EXPECT_DOUBLE_EQ(c.progress_m_mean, 16);
  EXPECT_EQ(c.end_reasons, (std::map<std::string, int>{{"stuck", 1}}));
}

TEST(ExperimentRobustness, AnalysisReadsTheGroups) {
  Protocol p = Protocol::quick_protocol();
  Plan plan;
  add_robustness(plan, p, resolve_config("tuned"), "fw.elf", 1);
  Results res;
  for (const Group& g : plan.groups) {
    std::vector<TrialRecord> recs(g.trials.size());
    for (TrialRecord& t : recs) t.completed = g.variant.rfind("joint", 0) != 0;  // only the joint robots fail
    res[g.name] = recs;
  }
  const Robustness r = analyze_robustness(p, "tuned", res);
  ASSERT_EQ(r.nominal.size(), 2 * p.robustness_pwms.size());
  EXPECT_EQ(r.nominal[0].completed, r.nominal[0].trials);
  EXPECT_EQ(r.joint[0].completed, 0);
  EXPECT_EQ(r.joint[0].trials, p.robustness_joint_n);
  EXPECT_EQ(r.sweep.size(), 2u);  // one key, two points
  EXPECT_EQ(r.sweep[0].param, "motor_gain.left");
}

}  // namespace
