// report_md_sonar.cpp: Tables VI and VII, through results_markdown().
#include "sim/experiment/report_md.h"

#include <gtest/gtest.h>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "sim/experiment/analysis.h"
#include "report_md_fixtures.h"
#include "trial_fixtures.h"

namespace {

using namespace lmsim::experiment;
using namespace lmsim::experiment::test;

// ---- Table VI

Obstacle obstacle_config(double threshold_cm) {
  Obstacle o;
  for (const double d : {10.0, 20.0, 30.0, 40.0}) {
    BenchRow row;
    row.distance_cm = d;
    row.encounters = 25;
    row.detection_pct = 99.28;
    row.debounced_pct = 100;
    row.recognized_pct = d < threshold_cm ? 100.0 : 0.0;
    row.threshold_cm = threshold_cm;
    if (d < threshold_cm) row.reaction_ms = summary(25, 203.4, 10, 190, 220, 198.2, 208.6);
    o.rows.push_back(row);
  }
  FalsePositives& fp = o.false_positives;
  fp.runs = 10;
  fp.pings = 9759;
  fp.near_pings = 3;
  fp.false_positive_pct = 0.03074;
  fp.km = 0.184;
  fp.hours = 0.135;
  fp.false_detect_entries = 0;
  fp.false_avoid_entries = 1;
  return o;
}

// `lmsim experiment obstacle --config paper --out DIR`: no tuned rows.
TEST(ReportMdObstacle, OnlyThePaperConfiguration) {
  ExperimentResults r = base();
  r.obstacle["paper"] = obstacle_config(20);
  std::string o;
  ASSERT_NO_THROW(o = section(report(r), "## Table VI "));
  EXPECT_TRUE(has(o, "**Response.** On the stand the robot (`paper`) brakes 203 ms after")) << o;
  // With both, the sentence is about the shipped firmware, whatever the name order.
  r.obstacle["paper"].rows[0].reaction_ms.mean = 251.0;
  r.obstacle["tuned"] = obstacle_config(25);
  o = section(report(r), "## Table VI ");
  EXPECT_TRUE(has(o, "**Response.** On the stand the robot brakes 203 ms after")) << o;
}

// Twin rows go under the paper's row for their own distance.
TEST(ReportMdObstacle, RowsMatchedByDistanceNotPosition) {
  ExperimentResults r = base();
  r.obstacle["tuned"] = obstacle_config(25);
  std::vector<BenchRow>& rows = r.obstacle["tuned"].rows;
  rows = {rows[0], rows[3]};  // 10 and 40 cm only
  const std::string o = section(report(r), "## Table VI ");
  EXPECT_TRUE(has(o, "| 40 cm | twin `tuned` (threshold 25 cm) | 99.3 | 100 | 0 |")) << o;
  EXPECT_FALSE(has(o, "| 20 cm | twin `tuned`")) << o;
}

TEST(ReportMdObstacle, RowsFalsePositivesAndResponse) {
  ExperimentResults r = base();
  r.obstacle["tuned"] = obstacle_config(25);
  const std::string md = report(r);
  const std::string o = section(md, "## Table VI ");
  EXPECT_TRUE(has(o, "| 10 cm | paper | 99.2 | - | - | 0.3 | 45 | [44.2, 45.8] | 25 |\n"
                     "| 10 cm | twin `tuned` (threshold 25 cm) | 99.3 | 100 | 100 | 0.03 | 203 | [198, 209] | 25 |\n"))
      << o;
  // beyond the threshold: no DETECT, so no reaction time
  EXPECT_TRUE(has(o, "| 40 cm | paper | 89.6 | - | - | 1.4 | 58 | [56.8, 59.2] | 25 |\n"
                     "| 40 cm | twin `tuned` (threshold 25 cm) | 99.3 | 100 | 0 | 0.03 | - | - | 25 |\n"))
      << o;
  EXPECT_TRUE(has(o, "- `tuned`: false positives 3 of 9759 pings (0.031 %) on the obstacle-free course (10 runs, 0.18 "
                     "km, 8.1 min); false DETECT entries 0, false AVOIDs 1.\n"))
      << o;
  EXPECT_TRUE(has(o, "**Response.** On the stand the robot brakes 203 ms after the first ping"));
  EXPECT_EQ(line(section(md, "## Key figures"), "- **Detection**"),
            "- **Detection** (tuned, per ping): 10 cm 99.3 % 20 cm 99.3 % 30 cm 99.3 % 40 cm 99.3 % (paper 99.2 / 98.5 / "
            "95.7 / 89.6 %); reaction from the first near ping to the brake 203 ms (paper 45 ms).");
}

// ---- Table VII

FsmTiming metric(const Summary& s, double success_pct) { return {s, success_pct}; }

Fsm fsm_tuned() {
  Fsm f;
  f.encounters = 50;
  f.reached = 50;
  f.line_losses = 50;
  f.detect_to_avoid = metric(summary(50, 1.1, 0.0, 1.1, 1.1, 1.1, 1.1), 100);
  f.detect_to_brake = metric(summary(50, 0.1, 0.0, 0.1, 0.1, 0.1, 0.1), 100);
  f.avoid_completion = metric(summary(49, 6.2, 0.0, 6.2, 6.2, 6.2, 6.2), 98);
  f.reacquisition = metric(summary(48, 2.237, 0.73, 1.5, 4.0, 2.03, 2.45), 96);
  f.recovery = metric(summary(37, 0.171, 0.12, 0.05, 0.5, 0.13, 0.21), 74);
  f.threshold_to_brake_ms = summary(50, 303.2, 65.1, 200, 450, 284.9, 321.6);
  f.stop_gap_cm = summary(50, 11.62, 2.71, 5, 16, 10.8, 12.4);
  f.encounters_with_contact_pct = 2.0;
  f.encounters_looped_pct = 0.0;
  f.encounters_completed_pct = 96.0;
  return f;
}

// The printed manoeuvre: no line losses run, and braking without a valid threshold crossing.
Fsm fsm_paper_fsm() {
  Fsm f = fsm_tuned();
  f.reached = 48;
  f.line_losses = 0;
  f.avoid_completion = metric(summary(50, 2.9, 0.0, 2.9, 2.9, 2.9, 2.9), 74);
  f.reacquisition = metric(summary(50, 1.87, 0.06, 1.8, 2.0, 1.86, 1.89), 0);
  f.recovery = metric(Summary{}, 0);
  f.threshold_to_brake_ms = Summary{};
  f.stop_gap_cm = summary(50, 6.71, 2.04, 3, 10, 6.1, 7.3);
  f.encounters_with_contact_pct = 26.0;
  f.encounters_completed_pct = 0.0;
  return f;
}

TEST(ReportMdFsm, RowsWithTrialsFromEncountersOrLineLosses) {
  ExperimentResults r = base();
  r.fsm = {{"tuned", fsm_tuned()}, {"tuned-paper-fsm", fsm_paper_fsm()}};
  const std::string f = section(report(r), "## Table VII ");
  EXPECT_TRUE(has(f, "| Detect to avoid | paper | 1.20 | 0.15 | 100 % | [1.16, 1.24] | 50 |\n"
                     "| Detect to avoid | twin `tuned` | 1.10 | 0.00 | 100 % | [1.10, 1.10] | 50 |\n"
                     "| Detect to avoid | twin `tuned-paper-fsm` | 1.10 | 0.00 | 100 % | [1.10, 1.10] | 50 |\n"))
      << f;
  EXPECT_TRUE(has(f, "| Line reacquisition | twin `tuned` | 2.24 | 0.73 | 96 % | [2.03, 2.45] | 50 |\n")) << f;
  // Recovery counts line losses; a configuration that ran none has no row.
  EXPECT_TRUE(has(f, "| Recovery from loss | paper | 3.50 | 0.80 | 94 % | [3.28, 3.72] | 50 |\n"
                     "| Recovery from loss | twin `tuned` | 0.17 | 0.12 | 74 % | [0.13, 0.21] | 50 |\n\n"))
      << f;
  EXPECT_FALSE(has(f, "| Recovery from loss | twin `tuned-paper-fsm`"));
}

TEST(ReportMdFsm, MoreTableOneColumnPerConfiguration) {
  ExperimentResults r = base();
  r.fsm = {{"tuned", fsm_tuned()}, {"tuned-paper-fsm", fsm_paper_fsm()}};
  const std::string f = section(report(r), "## Table VII ");
  EXPECT_TRUE(has(f, "| more (encounters) | twin `tuned` | twin `tuned-paper-fsm` | \n|---|---|---|\n")) << f;
  EXPECT_EQ(line(f, "| reached the box"), "| reached the box and braked | 50/50 | 48/50 | ");
  EXPECT_EQ(line(f, "| DETECT to the brake"), "| DETECT to the brake (s) | 0.10 | 0.10 | ");
  EXPECT_EQ(line(f, "| sonar within"), "| sonar within the threshold to the brake (ms) | 303 +- 65 [285, 322] | - | ");
  EXPECT_EQ(line(f, "| front of the robot"), "| front of the robot to the box at the stop (cm) | 11.6 +- 2.7 | 6.7 +- 2.0 | ");
  EXPECT_EQ(line(f, "| touched the box"), "| touched the box | 2 % | 26 % | ");
  EXPECT_EQ(line(f, "| followed the line"), "| followed the line to its end | 96 % | 0 % | ");
}

TEST(ReportMdFsm, ParagraphsPerConfigurationPresent) {
  ExperimentResults r = base();
  r.fsm = {{"tuned", fsm_tuned()}};
  std::string md = report(r);
  std::string f = section(md, "## Table VII ");
  EXPECT_TRUE(has(f, "**Default.** Detect to avoid takes 1.10 s: 0.10 s of confirmation")) << f;
  EXPECT_TRUE(has(f, "so avoid completion is 6.20 s against the paper's 3.1 s"));
  EXPECT_TRUE(has(f, "reacquisition 2.24 s (96 % past the box and back on the line). From the sonar truly being within 25 "
                     "cm to the brake takes 303 ms; the robot stops 11.6 cm short of the box. Line losses at the hairpin "
                     "are recovered in 0.17 s by spinning toward the side the line was last seen (74 % then followed"));
  EXPECT_FALSE(has(f, "**The printed manoeuvre"));
  EXPECT_FALSE(has(f, "**`paper`.**"));
  EXPECT_EQ(line(section(md, "## Key figures"), "- **State machine**"),
            "- **State machine** (tuned, n = 50): detect to avoid 1.10 s, avoid completion 6.20 s, reacquisition 2.24 s "
            "(96 %), recovery from a line loss 0.17 s (74 %); paper 1.2 / 3.1 / 2.8 / 3.5 s.");

  Fsm paper = fsm_tuned();
  paper.recovery = metric(summary(40, 1.99, 4.92, 0.1, 20, 0.42, 3.56), 0);
  r.fsm = {{"paper", paper}, {"tuned-paper-fsm", fsm_paper_fsm()}};
  md = report(r);
  f = section(md, "## Table VII ");
  EXPECT_FALSE(has(f, "**Default.**"));
  EXPECT_TRUE(has(f, "**The printed manoeuvre (`tuned-paper-fsm`)** on a robot that can follow the line: braked before "
                     "the box in 100 % of the encounters, stopping 6.7 cm from it (20 cm threshold), touched it in 26 %, "
                     "and got past it and back on the line in 0 %."))
      << f;
  EXPECT_TRUE(has(f, "Its avoid completion (2.90 s) matches"));
  EXPECT_TRUE(has(f, "the spin found the line again in 1.99 s in 40 of 50 trials"));
  EXPECT_FALSE(has(section(md, "## Key figures"), "**State machine**"));
}

TEST(ReportMdFsm, ReadsWhatTheAnalysisWrites) {
  const std::vector<TrialRecord> enc = lmsim::experiment::test::two_encounters();
  ExperimentResults r = base();
  r.fsm["tuned"] = analyze_fsm(enc, {});
  const std::string f = section(report(r), "## Table VII ");
  EXPECT_TRUE(has(f, "| Avoid completion | twin `tuned` | 2.90 | 0.00 | 50 % | [2.90, 2.90] | 2 |\n")) << f;
  EXPECT_TRUE(has(f, "| Line reacquisition | twin `tuned` | 1.00 | 0.00 | 50 % | [1.00, 1.00] | 2 |\n")) << f;
  EXPECT_FALSE(has(f, "| Recovery from loss | twin"));
  EXPECT_EQ(line(f, "| sonar within"), "| sonar within the threshold to the brake (ms) | 250 +- 0 [250, 250] | ");
  EXPECT_EQ(line(f, "| touched the box"), "| touched the box | 50 % | ");
}

}  // namespace
