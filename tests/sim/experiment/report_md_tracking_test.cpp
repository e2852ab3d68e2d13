// report_md_tracking.cpp: Table IV, the Fig. and Table V, through results_markdown().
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

// ---- Table IV

TEST(ReportMdTracking, RowsPerConfigurationPaperAndTunedFirst) {
  ExperimentResults r = base();
  // "alpha" sorts before "paper" in the JSON object; the table still lists paper and tuned first.
  Tracking alpha;
  alpha.pid = course_group(1, 0, lmsim::stats::summarize({0.7}), 1, 1, 1);
  alpha.onoff = course_group(1, 1, lmsim::stats::summarize({}), 1, 1, 1);
  r.tracking["alpha"] = alpha;
  const std::string t = section(report(r), "## Table IV");
  const std::vector<std::string> rows = {
      "| twin `paper` | on-off | 0/50 | 6.62 | 2.51 | 0.16 | 8.51 | [5.91, 7.33] |",
      "| twin `paper` | PID | 0/50 | 4.22 | 1.62 | 0.16 | 5.71 | [3.76, 4.68] |",
      "| twin `tuned` | on-off | 49/50 | 0.83 | 0.03 | 0.74 | 0.87 | [0.82, 0.83] |",
      "| twin `tuned` | PID | 50/50 | 0.55 | 0.09 | 0.36 | 0.79 | [0.53, 0.57] |",
      "| twin `alpha` | on-off | 1/1 | - | - | - | - | - |",  // no usable trial
      "| twin `alpha` | PID | 0/1 | 0.70 | 0.00 | 0.70 | 0.70 | - |",  // one trial: no CI
  };
  size_t at = t.find("| paper | PID | - | 1.18 | 0.34 | 0.6 | 2.2 | [1.06, 1.30] |\n");
  ASSERT_NE(at, std::string::npos) << t;
  for (const std::string& row : rows) {
    const size_t p = t.find(row + "\n");
    ASSERT_NE(p, std::string::npos) << row << "\n" << t;
    EXPECT_GT(p, at) << row;
    at = p;
  }
  const std::string welch = t.substr(t.find("| source | improvement (mean)"));
  EXPECT_TRUE(has(welch, "| twin `tuned` |"));
  EXPECT_FALSE(has(welch.substr(0, welch.find("\n\n")), "| twin `alpha` |")) << "alpha has no Welch test, so no row";
}

TEST(ReportMdTracking, WelchRowsWithPValueFormatting) {
  const std::string t = section(report(base()), "## Table IV");
  EXPECT_TRUE(has(t, "\n| twin `paper` | 36.2 % | 35.5 % | 5.67 | 83.7 | 9.9e-08 | 1.13 |\n"));
  EXPECT_TRUE(has(t, "\n| twin `tuned` | 33.4 % | -198.3 % | 21.63 | 59.9 | < 1e-10 | 4.33 |\n"));
}

TEST(ReportMdTracking, ReadsWhatTheAnalysisWrites) {
  using lmsim::experiment::test::course_trials;
  ExperimentResults r = base();
  r.tracking["tuned"] = analyze_tracking(course_trials({1, 2, 3, 4}), course_trials({3, 4, 5, 6}));
  const std::string t = section(report(r), "## Table IV");
  // mean 2.5, SD 1.291, CI 2.5 +- 3.1824 * 1.291 / 2; Welch t 2.19, df 6, p 0.0355, d 1.549
  EXPECT_TRUE(has(t, "| twin `tuned` | PID | 4/4 | 2.50 | 1.29 | 1.00 | 4.00 | [0.45, 4.55] |\n")) << t;
  EXPECT_TRUE(has(t, "| twin `tuned` | 44.4 % | 0.0 % | 2.19 | 6.0 | 0.035 | 1.55 |\n")) << t;
}

TEST(ReportMdTracking, DefaultParagraphWhenPidWins) {
  const std::string t = section(report(base()), "## Table IV");
  EXPECT_TRUE(has(t, "**Default (`tuned`).** PID beats on-off by 33.4 % in the mean (p < 1e-10, d = 4.33), less "
                     "than the paper's 43 %. "));
  EXPECT_FALSE(has(t, "On-off is not worse"));
  EXPECT_TRUE(has(t, "(SD 0.03 vs 0.09 cm)"));
  EXPECT_TRUE(has(t, "Completed: PID and on-off (50/50 and 49/50); the worst single camera frame was 4.6 cm (PID) and "
                     "5.4 cm (on-off)")) << t;
}

// The sentences that depend on the data go the other way when the data does.
TEST(ReportMdTracking, DefaultParagraphFollowsTheImprovementTheSdsAndTheCompletions) {
  ExperimentResults r = base();
  Tracking& v = r.tracking["tuned"];
  v.improvement_mean_pct = 52.0;
  v.onoff.completed = 50;
  v.onoff.error_cm.stddev = 0.2;
  const std::string t = section(report(r), "## Table IV");
  EXPECT_TRUE(has(t, "(p < 1e-10, d = 4.33), as much as the paper's 43 % or more. ")) << t;
  EXPECT_TRUE(has(t, "The PID's error is also the more consistent from robot to robot (SD 0.09 vs 0.20 cm). ")) << t;
  EXPECT_FALSE(has(t, "is negative"));
  EXPECT_TRUE(has(t, "Both complete the course (50/50 and 50/50)")) << t;
}

TEST(ReportMdTracking, DefaultParagraphWhenOnOffIsNotWorse) {
  for (const double pid : {0.904, 0.829}) {  // worse, and a tie: PID must be strictly lower to "beat"
    ExperimentResults r = base();
    r.tracking = tracking(pid, 0.829);
    const std::string t = section(report(r), "## Table IV");
    EXPECT_FALSE(has(t, "PID beats on-off")) << pid;
    EXPECT_TRUE(has(t, "**Default (`tuned`).** On-off is not worse than PID here (0.83 vs " +
                           std::string(pid > 0.85 ? "0.90" : "0.83") + " cm). "))
        << t;
  }
}

TEST(ReportMdTracking, PaperParagraphFromItsRuns) {
  const std::string t = section(report(base()), "## Table IV");
  EXPECT_TRUE(has(t, "**`paper`.** 0/50 PID and 0/50 on-off trials completed; the robots got 0.46 m (PID) and 0.29 m "
                     "(on-off) along the line and spent 5.1 % and 2.3 % of the run following it;"));
}

// No on-off figure run: no sentence comparing RMSEs with "-".
TEST(ReportMdFigure, NoComparisonWithoutBothFigures) {
  ExperimentResults r = base();
  r.tracking["tuned"].figure->onoff.rmse_cm = Summary{};
  const std::string t = section(report(r), "## Table IV");
  EXPECT_FALSE(has(t, "On this short track the tuned PID's RMSE is")) << t;
}

TEST(ReportMdFigure, RmseTableOnlyForConfigurationsWithAFigure) {
  const std::string f = section(report(base()), "### The Fig.");
  EXPECT_TRUE(has(f, "| paper | 0.32 | 1.84 | 1 run |\n| twin `tuned` | 0.94 +- 0.19 | 0.94 +- 0.08 | 10 robots |\n")) << f;
  EXPECT_FALSE(has(f, "twin `paper`"));
}

struct FigCase {
  double pid_rmse, onoff_rmse;
  const char* comparison;
  bool whole_course;  // the sentence that points to Table IV instead
};

TEST(ReportMdFigure, SentenceFollowsTheRmse) {
  const FigCase cases[] = {
      {0.941, 0.938, "about the same as the on-off's (0.94 vs 0.94 cm). ", true},
      {0.978, 0.938, "about the same as the on-off's (0.98 vs 0.94 cm). ", true},  // within 0.05 cm
      {0.50, 0.938, "below the on-off's (0.50 vs 0.94 cm). ", false},
      {0.88, 0.938, "below the on-off's (0.88 vs 0.94 cm). ", false},  // just beyond 0.05 cm
      {1.30, 0.938, "above the on-off's (1.30 vs 0.94 cm). ", true},
  };
  for (const FigCase& c : cases) {
    ExperimentResults r = base();
    r.tracking = tracking(0.552, 0.829, c.pid_rmse, c.onoff_rmse);
    const std::string f = section(report(r), "### The Fig.");
    EXPECT_TRUE(has(f, std::string("On this short track the tuned PID's RMSE is ") + c.comparison)) << c.pid_rmse << "\n" << f;
    EXPECT_EQ(has(f, "Over the whole course the PID's mean error is lower (0.55 vs 0.83 cm, Table IV). "), c.whole_course)
        << c.pid_rmse;
  }
}

TEST(ReportMdFigure, WholeCourseSentenceSaysWhenPidIsNotLower) {
  ExperimentResults r = base();
  r.tracking = tracking(0.904, 0.829, 1.30, 0.938);
  const std::string f = section(report(r), "### The Fig.");
  EXPECT_TRUE(has(f, "Over the whole course the PID's mean error is not lower (0.90 vs 0.83 cm, Table IV). ")) << f;
}

TEST(ReportMdFigure, NoSentenceWithoutTheTunedFigure) {
  ExperimentResults r = base();
  r.tracking["tuned"].figure.reset();
  const std::string f = section(report(r), "### The Fig.");
  EXPECT_FALSE(has(f, "On this short track"));
  EXPECT_FALSE(has(f, "twin `tuned`"));
}

// ---- Table V

SpeedRow speed_row(int pwm, int completed, double error_cm, const std::map<std::string, int>& places = {}) {
  const double v = pwm / 400.0;
  SpeedRow r;
  r.pwm = pwm;
  r.trials = 40;
  r.ran = 40;
  r.completed = completed;
  r.completion = completed / 40.0;
  r.straight_speed_m_s = summary(40, v - 0.01, 0.01, v - 0.02, v, v - 0.012, v - 0.008);
  r.course_speed_m_s = summary(40, v - 0.003, 0.01, v - 0.02, v, v - 0.01, v);
  r.error_cm = summary(40, error_cm, 0.081, error_cm - 0.1, error_cm + 0.3, error_cm - 0.02, error_cm + 0.02);
  r.rmse_pooled_cm = error_cm + 0.237;
  r.failure_places = places;
  return r;
}

std::vector<SpeedRow> speed(const std::vector<double>& errors, int done_175 = 38, int done_200 = 30) {
  const int pwms[] = {100, 125, 150, 175, 200};
  std::vector<SpeedRow> rows;
  for (size_t i = 0; i < errors.size(); ++i)
    rows.push_back(speed_row(pwms[i], i == 3 ? done_175 : i == 4 ? done_200 : 40, errors[i]));
  return rows;
}

TEST(ReportMdSpeed, TwinRowsUnderThePapersRowForTheirPwm) {
  ExperimentResults r = base();
  r.speed["tuned"] = speed({0.523, 0.6, 0.61, 0.7, 0.9});
  const std::string s = section(report(r), "## Table V ");
  EXPECT_TRUE(has(s, "| 100 | paper | 0.25 | - | 0.80 | 0.27 | 1.5 | 0.89 | (40 trials) |\n"
                     "| 100 | twin `tuned` | 0.24 | 0.25 | 0.52 | 0.08 | 0.82 | 0.76 | 40/40 |\n"
                     "| 125 | paper |"))
      << s;
  EXPECT_TRUE(has(s, "| 200 | paper | 0.55 | - | 1.89 | 0.49 | 3.7 | 2.04 | (40 trials) |\n"
                     "| 200 | twin `tuned` | 0.49 | 0.50 | 0.90 | 0.08 | 1.20 | 1.14 | 30/40 |\n"))
      << s;
  const std::string k = section(report(r), "## Key figures");
  EXPECT_EQ(line(k, "- **Speed sweep**"),
            "- **Speed sweep** (tuned): completion 100: 100 % 125: 100 % 150: 100 % 175: 95 % 200: 75 %; error 0.52 0.60 "
            "0.61 0.70 0.90 cm.");
}

TEST(ReportMdSpeed, ErrorGrowingSteadily) {
  ExperimentResults r = base();
  r.speed["tuned"] = speed({0.52, 0.6, 0.6, 0.7, 0.9});  // equal neighbours still count as growing
  const std::string s = section(report(r), "## Table V ");
  EXPECT_TRUE(has(s, "The error grows with speed as in the paper (0.52 / 0.60 / 0.60 / 0.70 / 0.90 cm), and completion "
                     "falls: 38/40 at PWM 175 and 30/40 at PWM 200."))
      << s;
  EXPECT_FALSE(has(s, "does not grow steadily"));
}

TEST(ReportMdSpeed, ErrorNotGrowingSteadily) {
  ExperimentResults r = base();
  r.speed["tuned"] = speed({0.52, 0.6, 0.54, 2.76, 1.47});
  const std::string s = section(report(r), "## Table V ");
  EXPECT_TRUE(has(s, "The error is higher at PWM 200 than at PWM 100 but does not grow steadily as in the paper "
                     "(0.52 / 0.60 / 0.54 / 2.76 / 1.47 cm at PWM 100 / 125 / 150 / 175 / 200)"))
      << s;
  EXPECT_FALSE(has(s, "grows with speed as in the paper"));
}

TEST(ReportMdSpeed, WhereTheFailedTrialsEnded) {
  ExperimentResults r = base();
  r.speed["tuned"] = speed({0.52, 0.6, 0.6, 0.7, 0.9});
  r.speed["tuned"][3].failure_places = {{"R15 right 135 deg at s = 13.2 m", 1}, {"a straight", 6}};
  const std::string s = section(report(r), "## Table V ");
  EXPECT_TRUE(has(s, "Where the failed trials lost the line for good: R15 right 135 deg at s = 13.2 m (1), a straight "
                     "(6) at PWM 175; none at PWM 200."))
      << s;
}

TEST(ReportMdSpeed, NoDiscussionWithoutAllFiveSpeeds) {
  ExperimentResults r = base();
  r.speed["tuned"] = speed({0.52, 0.6, 0.6, 0.7});
  r.speed["paper"] = speed({2.69, 3.35});
  for (SpeedRow& row : r.speed["paper"]) row.completed = 0;
  const std::string s = section(report(r), "## Table V ");
  EXPECT_TRUE(has(s, "| 175 | twin `tuned` |"));
  EXPECT_FALSE(has(s, "| 200 | twin `tuned` |"));
  EXPECT_TRUE(has(s, "| 125 | twin `paper` |"));
  EXPECT_FALSE(has(s, "| 150 | twin `paper` |"));
  EXPECT_FALSE(has(s, "**Default.**"));
  EXPECT_TRUE(has(s, "**`paper`.** No trial at any speed completed (80 trials)")) << s;
}

TEST(ReportMdSpeed, PaperTrialsThatCompletedAreCounted) {
  ExperimentResults r = base();
  r.speed["paper"] = speed({2.69, 3.35});
  r.speed["paper"][1].completed = 3;
  r.speed["paper"][0].completed = 0;
  const std::string s = section(report(r), "## Table V ");
  EXPECT_TRUE(has(s, "**`paper`.** 3 of 80 trials over all speeds completed.")) << s;
  EXPECT_FALSE(has(s, "No trial at any speed completed"));
}

TEST(ReportMdSpeed, ErrorFallingWithSpeedIsNotCalledHigherAtTheTop) {
  ExperimentResults r = base();
  r.speed["tuned"] = speed({1.0, 0.9, 0.8, 0.7, 0.6});
  const std::string s = section(report(r), "## Table V ");
  EXPECT_TRUE(has(s, "The error does not grow with speed as in the paper (1.00 / 0.90 / 0.80 / 0.70 / 0.60 cm")) << s;
  EXPECT_FALSE(has(s, "higher at PWM 200"));
}

TEST(ReportMdSpeed, EveryTrialCompletedSaysSoAndNothingAboutFailures) {
  ExperimentResults r = base();
  r.speed["tuned"] = speed({0.52, 0.6, 0.6, 0.7, 0.9}, 40, 40);
  const std::string s = section(report(r), "## Table V ");
  EXPECT_TRUE(has(s, ", and every trial completed at PWM 175 (40/40) and 200 (40/40).\n")) << s;
  EXPECT_FALSE(has(s, "completion falls"));
  EXPECT_FALSE(has(s, "failed trials"));
}

// Only PWM 200 lost robots: the paragraph says so, not "the two highest speeds".
TEST(ReportMdSpeed, OnlyTheTopSpeedFailing) {
  ExperimentResults r = base();
  r.speed["tuned"] = speed({0.52, 0.6, 0.6, 0.7, 0.9}, 40, 30);
  const std::string s = section(report(r), "## Table V ");
  EXPECT_TRUE(has(s, "the twin says that at PWM 200 this sensor layout")) << s;
  EXPECT_TRUE(has(s, "so the error at PWM 200 understates the difficulty.")) << s;
  EXPECT_FALSE(has(s, "the two highest speeds"));
}

// The paragraph reads each speed's own row, whatever the order.
TEST(ReportMdSpeed, ParagraphReadsRowsByPwm) {
  ExperimentResults r = base();
  const std::vector<SpeedRow> rows = speed({0.52, 0.6, 0.6, 0.7, 0.9});
  r.speed["tuned"] = {rows[4], rows[3], rows[2], rows[1], rows[0]};
  const std::string s = section(report(r), "## Table V ");
  EXPECT_TRUE(has(s, "(0.24 / 0.36 / 0.49 m/s at PWM 100 / 150 / 200")) << s;
  EXPECT_TRUE(has(s, "38/40 at PWM 175 and 30/40 at PWM 200")) << s;
}

// Twin rows go under the paper's row for their own PWM, whatever the array's order or gaps.
TEST(ReportMdSpeed, RowsMatchedByPwmNotPosition) {
  ExperimentResults r = base();
  r.speed["tuned"] = {speed_row(200, 30, 0.9), speed_row(100, 40, 0.52)};
  const std::string s = section(report(r), "## Table V ");
  EXPECT_TRUE(has(s, "| 100 | twin `tuned` | 0.24 | 0.25 | 0.52 |")) << s;
  EXPECT_TRUE(has(s, "| 200 | twin `tuned` | 0.49 | 0.50 | 0.90 |")) << s;
  EXPECT_FALSE(has(s, "| 125 | twin `tuned` |"));
}

}  // namespace
