#include "sim/experiment/report_text.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "sim/experiment/analysis.h"
#include "results_fixtures.h"

namespace {

using lmsim::experiment::test::summary;
using lmsim::experiment::test::tune_results;

using lmsim::experiment::test::course;
using namespace lmsim::experiment;

std::string results_text(const ExperimentResults& r) {
  std::ostringstream out;
  print_results(out, r);
  return out.str();
}

std::string tune_text(const Tune& t) {
  std::ostringstream out;
  print_tune(out, t);
  return out.str();
}

ExperimentResults with_tracking(const Tracking& t, const std::string& config = "tuned") {
  ExperimentResults r;
  r.tracking[config] = t;
  return r;
}

// The table lines that start with `first`, with each run of padding reduced to
// one space: "tuned pid 3 2 0.50 ..." (the cells in order, whatever the widths).
std::vector<std::string> rows(const std::string& text, const std::string& first) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::string squeezed;
    for (char c : line)
      if (c != ' ' || (!squeezed.empty() && squeezed.back() != ' ')) squeezed += c;
    if (!squeezed.empty() && squeezed.back() == ' ') squeezed.pop_back();
    if (squeezed.rfind(first + " ", 0) == 0) out.push_back(squeezed);
  }
  return out;
}

std::string row(const std::string& text, const std::string& first) {
  const std::vector<std::string> r = rows(text, first);
  return r.empty() ? "no line starting with " + first : r.front();
}

Tracking tuned_tracking() {
  Tracking t;
  t.pid = course(3, 2, summary(3, 0.5, 0.1, 0.4, 0.6, 0.25, 0.75));
  t.onoff = course(3, 3, summary(3, 0.8, 0.05, 0.75, 0.85, 0.68, 0.92));
  t.welch = Welch{4.243, 2.94, 0.0123, 0.0246};
  t.cohens_d = 3.79;
  t.improvement_mean_pct = 37.5;
  t.improvement_sd_pct = -100.0;
  Figure f;
  f.pid.rmse_cm = summary(2, 0.944, 0.19, 0.8, 1.1, 0.5, 1.4);
  f.onoff.rmse_cm = summary(2, 1.206, 0.08, 1.1, 1.3, 1.0, 1.4);
  t.figure = f;
  return t;
}

TEST(ReportTextTracking, TwinRowsBesideThePrintedOnes) {
  const std::string s = results_text(with_tracking(tuned_tracking()));
  EXPECT_NE(s.find("Table IV - tracking error at base PWM 150"), std::string::npos);
  EXPECT_EQ(row(s, "printed on-off"), "printed on-off 50 - 2.08 0.52 1.20 3.50 [1.94, 2.22]");
  EXPECT_EQ(row(s, "printed PID"), "printed PID 50 - 1.18 0.34 0.60 2.20 [1.06, 1.30]");
  // n = trials, done = completed, then mean, sd, min, max and the CI
  EXPECT_EQ(row(s, "tuned pid"), "tuned pid 3 2 0.50 0.10 0.40 0.60 [0.25, 0.75]");
  EXPECT_EQ(row(s, "tuned onoff"), "tuned onoff 3 3 0.80 0.05 0.75 0.85 [0.68, 0.92]");
}

TEST(ReportTextTracking, WelchAndFigureLines) {
  const std::string s = results_text(with_tracking(tuned_tracking()));
  EXPECT_NE(s.find("    tuned: improvement 37.5 % (mean), -100.0 % (sd); Welch t 4.24, df 2.9, p (one-tailed) 0.012; "
                   "Cohen's d 3.79\n"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("    tuned: Fig. (two 90 deg curves, first 10 s) RMSE pid 0.94 cm, on-off 1.21 cm  (paper 0.32 / 1.84)\n"),
            std::string::npos)
      << s;
}

TEST(ReportTextTracking, NoWelchNoFigureWhenTheAnalysisHasNone) {
  Tracking t = tuned_tracking();
  t.welch.reset();
  t.figure.reset();
  const std::string s = results_text(with_tracking(t));
  EXPECT_EQ(s.find("tuned: improvement"), std::string::npos);
  EXPECT_EQ(s.find("tuned: Fig."), std::string::npos);
  EXPECT_NE(s.find("printed: improvement 43.3 %"), std::string::npos);
}

TEST(ReportTextTracking, EmptyGroupIsDashes) {
  // What analyze_tracking writes for a group with no usable trial.
  const Tracking t = analyze_tracking({}, {});
  const std::string s = results_text(with_tracking(t, "paper"));
  EXPECT_EQ(row(s, "paper pid"), "paper pid 0 0 - - - - -");
}

TEST(ReportTextTracking, ReadsWhatTheAnalysisWrites) {
  std::vector<TrialRecord> pid(4), onoff(4);
  for (int i = 0; i < 4; ++i) {
    pid[i].error_frames = onoff[i].error_frames = 100;
    pid[i].error_mean_cm = 1 + i;  // 1..4: mean 2.5, sd 1.29, CI 2.5 +- 3.182 * 1.291 / 2
    onoff[i].error_mean_cm = 3 + i;
    pid[i].completed = i < 3;
  }
  const std::string s = results_text(with_tracking(analyze_tracking(pid, onoff)));
  EXPECT_EQ(row(s, "tuned pid"), "tuned pid 4 3 2.50 1.29 1.00 4.00 [0.45, 4.55]");
  EXPECT_NE(s.find("tuned: improvement 44.4 % (mean), 0.0 % (sd); Welch t 2.19, df 6.0, p (one-tailed) 0.035; "
                   "Cohen's d 1.55"),
            std::string::npos)
      << s;
}

SpeedRow speed_row(int pwm, int trials, double completion) {
  SpeedRow r;
  r.pwm = pwm;
  r.trials = trials;
  r.completion = completion;
  r.straight_speed_m_s = summary(4, 0.2449, 0.01, 0.23, 0.26, 0.23, 0.26);
  r.course_speed_m_s = summary(4, 0.251, 0.01, 0.24, 0.26, 0.24, 0.26);
  r.error_cm = summary(4, 0.523, 0.081, 0.41, 0.816, 0.4, 0.65);
  r.rmse_pooled_cm = 0.7549;
  return r;
}

TEST(ReportTextSpeed, RowsPerPwmWithCompletionPercent) {
  SpeedRow slow = speed_row(200, 4, 0.75);
  slow.straight_speed_m_s = Summary{};  // no trial reached the straight
  ExperimentResults r;
  r.speed["tuned"] = {speed_row(100, 4, 1.0), slow};
  const std::string s = results_text(r);
  EXPECT_EQ(row(s, "printed"), "printed 100 40 - 0.25 - 0.80 0.27 1.5 0.89");
  const std::vector<std::string> twin = rows(s, "tuned");
  ASSERT_EQ(twin.size(), 2u) << s;
  EXPECT_EQ(twin[0], "tuned 100 4 100% 0.24 0.25 0.52 0.08 0.82 0.75");
  EXPECT_EQ(twin[1], "tuned 200 4 75% - 0.25 0.52 0.08 0.82 0.75");
}

Obstacle obstacle_config() {
  Obstacle o;
  BenchRow near, far;
  near.distance_cm = 10;
  near.encounters = 25;
  near.detection_pct = 99.3;
  near.recognized_pct = 100;
  near.braked_pct = 96;
  near.reaction_ms = summary(24, 203.4, 10, 190, 220, 198.2, 208.6);
  far.distance_cm = 40;
  far.encounters = 25;
  far.detection_pct = 99.28;
  o.rows = {near, far};
  o.false_positives.false_positive_pct = 0.0307;
  o.false_positives.near_pings = 3;
  o.false_positives.pings = 9759;
  o.false_positives.false_detect_entries = 1;
  o.false_positives.km = 0.184;
  return o;
}

TEST(ReportTextObstacle, RowsAndFalsePositiveLine) {
  ExperimentResults r;
  r.obstacle["tuned"] = obstacle_config();
  const std::string s = results_text(r);
  const std::vector<std::string> twin = rows(s, "tuned");
  ASSERT_EQ(twin.size(), 2u) << s;
  EXPECT_EQ(twin[0], "tuned 10 25 99.3 0.03 100 96 203 [198, 209]");
  EXPECT_EQ(twin[1], "tuned 40 25 99.3 0.03 0 0 - -");  // no reaction: dashes
  EXPECT_NE(s.find("    tuned: false positives = near readings on the obstacle-free course: 3 of 9759 pings; "
                   "false DETECT entries 1 over 0.18 km\n"),
            std::string::npos)
      << s;
}

FsmTiming fsm_metric(int n, double mean, double success) {
  return {n ? summary(n, mean, 0.123, mean - 0.2, mean + 0.2, mean - 0.05, mean + 0.05) : Summary{}, success};
}

TEST(ReportTextFsm, FiveMetricsInOrder) {
  Fsm f;
  f.detect_to_avoid = fsm_metric(50, 1.1, 100);
  f.avoid_completion = fsm_metric(50, 6.2, 98);
  f.reacquisition = fsm_metric(48, 2.24, 96);
  f.recovery = fsm_metric(0, 0, 0);
  f.detect_to_brake = fsm_metric(50, 0.1, 100);
  ExperimentResults r;
  r.fsm["tuned"] = f;
  const std::string s = results_text(r);
  const std::vector<std::string> twin = rows(s, "tuned");
  ASSERT_EQ(twin.size(), 5u) << s;
  EXPECT_EQ(twin[0], "tuned Detect to avoid 1.10 0.12 100% [1.05, 1.15]");
  EXPECT_EQ(twin[1], "tuned Avoid completion 6.20 0.12 98% [6.15, 6.25]");
  EXPECT_EQ(twin[2], "tuned Line reacquisition 2.24 0.12 96% [2.19, 2.29]");
  EXPECT_EQ(twin[3], "tuned Recovery from loss - - 0% -");
  EXPECT_EQ(twin[4], "tuned (DETECT to brake) 0.10 0.12 100% [0.05, 0.15]");
}

Power power_config(double straight, double search, double ma, double h) {
  Power p;
  for (double d : {straight, 16.42, 11.1, search, 0.05}) p.modes.push_back(PowerMode{"", 0, d, 0, 0});
  p.weighted_ma = ma;
  p.runtime_h = h;
  return p;
}

TEST(ReportTextPower, OneColumnPerConfiguration) {
  ExperimentResults r;
  r.power = {{"tuned", power_config(64.46, 7.9, 415.3, 5.297)}, {"paper", power_config(4.4, 95.4, 475.2, 4.63)}};
  const std::string s = results_text(r);
  // configurations in name order: paper before tuned
  EXPECT_EQ(row(s, "mode"), "mode mA printed % paper % tuned %");
  EXPECT_EQ(row(s, "Following (straight)"), "Following (straight) 380 60 4.4 64.5");
  EXPECT_EQ(row(s, "Search/rotation"), "Search/rotation 480 5 95.4 7.9");
  EXPECT_EQ(row(s, "weighted (mA)"), "weighted (mA) 412 475 415");
  EXPECT_EQ(row(s, "runtime (h)"), "runtime (h) 5.2 4.6 5.3");
}

AblationResult tracking_result(int trials, int completed, double error_cm, double progress_m) {
  return lmsim::experiment::test::ablation_result("tracking", trials, completed, 0, error_cm, progress_m);
}

AblationResult encounter_result(int trials, int avoided, int contact, double gap_cm) {
  return lmsim::experiment::test::ablation_result("encounter", trials, avoided, contact, gap_cm, 0);
}

AblationResult lineloss_result(int trials, int gave_up, double search_s) {
  return lmsim::experiment::test::ablation_result("lineloss-unrecoverable", trials, gave_up, 0, search_s, 0);
}

TEST(ReportTextAblation, OneSentencePerProtocol) {
  ExperimentResults r;
  r.ablation = {
      {"tuned-binary", "tracking", "-", tracking_result(10, 1, 0.493, 13.94), tracking_result(10, 10, 0.548, 18.1)},
      {"tuned-no-forgive", "encounter", "-", encounter_result(50, 47, 2, 11.63), encounter_result(50, 48, 1, 11.57)},
      {"tuned-no-search-timeout", "lineloss-unrecoverable", "-", lineloss_result(10, 0, 21.4),
       lineloss_result(10, 7, 15.2)}};
  const std::string s = results_text(r);
  EXPECT_NE(s.find("  tuned-binary: completed 1/10 (default 10), error 0.49 cm (default 0.55), progress 13.9 m\n"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("  tuned-no-forgive: avoided 47/50 (default 48), contact 2 (default 1), stop gap 11.6 cm (default 11.6)\n"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("  tuned-no-search-timeout: stopped 0/10 (default 7), searching 21 s (default 15)\n"), std::string::npos)
      << s;
}

TEST(ReportTextSections, OnlyThoseInTheResults) {
  EXPECT_EQ(results_text(ExperimentResults{}), "");
  ExperimentResults r;
  r.speed["tuned"] = {speed_row(150, 4, 1.0)};
  r.paper_checks = paper_consistency();
  const std::string s = results_text(r);
  EXPECT_NE(s.find("Table V - speed sweep"), std::string::npos);
  for (const char* absent : {"Table IV", "Table VI", "Table VII", "Table VIII", "Ablations", "Ziegler"})
    EXPECT_EQ(s.find(absent), std::string::npos) << absent;
}

TEST(ReportTextTune, PointsAndGainsTable) {
  const std::string s = tune_text(tune_results(true));
  EXPECT_NE(s.find("Ziegler-Nichols Type 2 on the twin (config tuned, base PWM 150, Ki = Kd = 0, 10 m straight)\n"),
            std::string::npos)
      << s;
  EXPECT_EQ(row(s, "19.0"), "19.0 3/3 sustained 1.79 1.80 1.18");
  EXPECT_EQ(row(s, "4.8"), "4.8 0/3 lost the line 0.00 0.00 0.00");
  // K_u and T_u only for the ZN sets; the course columns only where it ran
  EXPECT_EQ(row(s, "twin: ZN first"), "twin: ZN first 19.0 1.79 11.42 12.74 2.549 2.19 0/10");
  EXPECT_EQ(row(s, "twin: ZN edge"), "twin: ZN edge 215.3 0.57 129.16 453.30 9.204 - -");
  EXPECT_EQ(row(s, "twin: shipped"), "twin: shipped 100.00 10.00 10.000 - -");
  EXPECT_NE(s.find("  stability edge: at Kp 256.0: lost the line\n"), std::string::npos);
  EXPECT_EQ(s.find("no Kp of the grid"), std::string::npos);
}

TEST(ReportTextTune, NothingFoundSaysSo) {
  const std::string s = tune_text(tune_results(false));
  EXPECT_NE(s.find("  no Kp of the grid gave a sustained oscillation\n"), std::string::npos);
  EXPECT_EQ(s.find("stability edge"), std::string::npos);
}

TEST(ReportTextTune, PartOfTheResults) {
  ExperimentResults r;
  r.tune = tune_results(true);
  EXPECT_EQ(results_text(r), tune_text(tune_results(true)));
}

}  // namespace
