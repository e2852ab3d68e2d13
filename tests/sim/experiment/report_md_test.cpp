#include "sim/experiment/report_md.h"

#include <gtest/gtest.h>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "sim/experiment/analysis.h"
#include "results_fixtures.h"
#include "trial_fixtures.h"

namespace {

using lmsim::experiment::test::paper_dump;
using lmsim::experiment::test::summary;
using lmsim::experiment::test::tune_results;
using lmsim::experiment::test::tuned_dump;

using namespace lmsim::experiment;

Meta meta() {
  Meta m;
  m.command = "lmsim experiment all --out docs/results";
  m.run.trials_run = 1450;
  m.run.simulated_s = 46800;
  m.elf = std::string(LM_SOURCE_DIR) + "/build/avr/bin/linemaster.elf";
  m.elf_fingerprint = "42572 B, fnv1a64 1c76";
  m.base_seed = 7;
  m.quick = false;
  m.wall_time_s = 344.2;
  m.jobs = 2;
  m.cpu_time_s = 683.4;
  m.load_average_1min = 1.96;
  m.firmware = {{"paper", paper_dump()}, {"tuned", tuned_dump()}, {"tuned-paper-fsm", paper_dump()}};
  m.firmware["tuned-paper-fsm"]["kp"] = "100.000";  // the tuned line following, the printed manoeuvre
  return m;
}

CourseGroup course_group(int trials, int completed, const Summary& error_cm, double progress_m, double follow,
                         double worst) {
  CourseGroup g = lmsim::experiment::test::course(trials, completed, error_cm);
  g.progress_m_mean = progress_m;
  g.follow_fraction = follow;
  g.worst_frame_cm = worst;
  return g;
}

Figure figure(double pid_rmse, double onoff_rmse) {
  Figure f;
  f.pid.rmse_cm = summary(10, pid_rmse, 0.19, 0.6, 1.3, 0.8, 1.1);
  f.onoff.rmse_cm = summary(10, onoff_rmse, 0.08, 0.8, 1.1, 0.9, 1.0);
  return f;
}

Tracking comparison(const CourseGroup& pid, const CourseGroup& onoff, const Welch& w, double d, double mean_pct,
                    double sd_pct) {
  Tracking t;
  t.pid = pid;
  t.onoff = onoff;
  t.welch = w;
  t.cohens_d = d;
  t.improvement_mean_pct = mean_pct;
  t.improvement_sd_pct = sd_pct;
  return t;
}

// The tracking section as the analysis writes it: the paper as printed and the tuned firmware.
std::map<std::string, Tracking> tracking(double pid_cm = 0.552, double onoff_cm = 0.829, double fig_pid = 0.941,
                                         double fig_onoff = 0.938) {
  Tracking tuned = comparison(course_group(50, 50, summary(50, pid_cm, 0.091, 0.36, 0.79, 0.53, 0.57), 18.1, 0.99, 4.61),
                              course_group(50, 49, summary(50, onoff_cm, 0.031, 0.74, 0.87, 0.82, 0.834), 18.1, 0.99, 5.38),
                              Welch{21.634, 59.92, 1e-12, 2e-12}, 4.331, 33.41, -198.3);
  tuned.figure = figure(fig_pid, fig_onoff);
  const Tracking paper = comparison(course_group(50, 0, summary(50, 4.22, 1.62, 0.16, 5.71, 3.76, 4.68), 0.46, 0.051, 9.1),
                                    course_group(50, 0, summary(50, 6.62, 2.51, 0.16, 8.51, 5.91, 7.33), 0.29, 0.023, 9.9),
                                    Welch{5.67, 83.7, 9.9e-8, 2e-7}, 1.13, 36.2, 35.5);
  return {{"paper", paper}, {"tuned", tuned}};
}

// One speed row, enough for a report without tracking.
std::vector<SpeedRow> speed_rows_for_closing() {
  SpeedRow r;
  r.pwm = 100;
  r.trials = 2;
  r.completed = 2;
  r.completion = 1;
  r.error_cm = summary(2, 0.5, 0, 0.5, 0.5, 0.5, 0.5);
  r.straight_speed_m_s = summary(2, 0.25, 0, 0.25, 0.25, 0.25, 0.25);
  r.course_speed_m_s = summary(2, 0.24, 0, 0.24, 0.24, 0.24, 0.24);
  r.rmse_pooled_cm = 0.7;
  return {r};
}

// The smallest results every report has: the run and Table IV.
ExperimentResults base() {
  ExperimentResults r;
  r.meta = meta();
  r.tracking = tracking();
  r.paper_checks = paper_consistency();
  return r;
}

std::string report(const ExperimentResults& r, bool figures = false) { return results_markdown(r, "results", figures); }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// From the heading `title` ("## ..." or "### ...") to the next heading of its level or above.
std::string section(const std::string& md, const std::string& title) {
  const size_t level = title.find_first_not_of('#');
  const size_t b = md.find(title);
  if (b == std::string::npos) return "";
  for (size_t e = md.find("\n#", b + 1); e != std::string::npos; e = md.find("\n#", e + 1)) {
    const size_t hashes = md.find_first_not_of('#', e + 1) - (e + 1);
    if (hashes <= level && md[e + 1 + hashes] == ' ') return md.substr(b, e - b);
  }
  return md.substr(b);
}

// The line that starts with `prefix`, without its newline.
std::string line(const std::string& md, const std::string& prefix) {
  const std::string text = "\n" + md;
  const size_t b = text.find("\n" + prefix);
  if (b == std::string::npos) return "no line starting with " + prefix;
  const size_t e = text.find('\n', b + 1);
  return text.substr(b + 1, e == std::string::npos ? std::string::npos : e - b - 1);
}

// ---- the header, the reproduction note, the closing

TEST(ReportMdHeader, RunTableFromTheMeta) {
  const std::string md = report(base());
  EXPECT_EQ(md.rfind("# The paper's evaluation, reproduced on the digital twin\n", 0), 0u);
  EXPECT_TRUE(has(md, "Generated by `lmsim experiment all --out docs/results` (1450 distinct trials). Do not edit"));
  EXPECT_EQ(line(md, "| firmware |"), "| firmware | `build/avr/bin/linemaster.elf` (42572 B, fnv1a64 1c76) |");
  EXPECT_TRUE(has(line(md, "| seeds |"), "base seed 7: trial *i* of every group uses seed 7 x 1000 + *i*"));
  EXPECT_EQ(line(md, "| protocol |"), "| protocol | full (the paper's n) |");
  EXPECT_EQ(line(md, "| wall time |"),
            "| wall time | 5 min 44 s on 2 worker processes; 683 s of CPU (1-minute load average at the end: 2.0) |");
  EXPECT_EQ(line(md, "| simulated |"), "| simulated | 13.0 h of robot time |");
  EXPECT_TRUE(has(md, "The run recorded here used seed 7 and 2 processes"));
}

// A run that could not read the load average says nothing rather than "-1.0".
TEST(ReportMdHeader, LoadAverageNotRecorded) {
  ExperimentResults r = base();
  r.meta.load_average_1min.reset();
  EXPECT_EQ(line(report(r), "| wall time |"),
            "| wall time | 5 min 44 s on 2 worker processes; 683 s of CPU (1-minute load average at the end: -) |");
}

TEST(ReportMdHeader, QuickRunTuneTrialsAndAPathOutsideTheTree) {
  ExperimentResults r = base();
  r.meta.quick = true;
  r.meta.tune_run = RunStats{};
  r.meta.tune_run->trials_run = 50;
  r.meta.elf = "/opt/fw/linemaster.elf";
  const std::string md = report(r);
  EXPECT_TRUE(has(md, "(1450 distinct trials + 50 for the tuning check). Do not edit"));
  EXPECT_EQ(line(md, "| protocol |"), "| protocol | **quick** (a few trials per group: a smoke test, not results) |");
  EXPECT_EQ(line(md, "| firmware |"), "| firmware | `/opt/fw/linemaster.elf` (42572 B, fnv1a64 1c76) |");
}

TEST(ReportMdClosing, TrackingFiguresAndWallTime) {
  const std::string c = section(report(base()), "## Closing note");
  EXPECT_EQ(line(c, "Mean tracking error"),
            "Mean tracking error at base PWM 150 (per-trial mean |lateral error|, n = 50 each): **paper as printed 4.22 "
            "cm** (over the first 5.1 % of the run, before it lost the line; 0/50 completed), **default (tuned PID) 0.55 "
            "cm** (50/50), **on-off 0.83 cm** (49/50); the paper reports 1.18 cm (PID) and 2.08 cm (on-off). The full "
            "run took **5 min 44 s** of wall time on 2 processes (683 s of CPU).");
}

// `lmsim experiment speed --out DIR` (no tracking at all) and `tracking --config
// tuned` (no paper) write a report too; the closing note says what there is.
TEST(ReportMdClosing, WithoutTrackingOrWithoutThePaper) {
  ExperimentResults r;
  r.meta = meta();
  r.speed["tuned"] = speed_rows_for_closing();
  r.paper_checks = paper_consistency();
  std::string c;
  ASSERT_NO_THROW(c = section(report(r), "## Closing note"));
  EXPECT_EQ(line(c, "The full run"), "The full run took **5 min 44 s** of wall time on 2 processes (683 s of CPU).");
  r = base();
  r.tracking.erase("paper");
  ASSERT_NO_THROW(c = section(report(r), "## Closing note"));
  EXPECT_EQ(line(c, "Mean tracking error"),
            "Mean tracking error at base PWM 150 (per-trial mean |lateral error|, n = 50 each): **default (tuned PID) "
            "0.55 cm** (50/50), **on-off 0.83 cm** (49/50); the paper reports 1.18 cm (PID) and 2.08 cm (on-off). The "
            "full run took **5 min 44 s** of wall time on 2 processes (683 s of CPU).");
}

// ---- which sections there are

TEST(ReportMdSections, OnlyTrackingLeavesTheOtherTablesOut) {
  const std::string md = report(base());
  for (const char* present : {"## Key figures", "## Table IV", "### The Fig.", "## What the twin cannot tell",
                              "## Reproducing", "## Closing note"})
    EXPECT_TRUE(has(md, present)) << present;
  for (const char* absent : {"## Table V ", "## Table VI ", "## Table VII ", "## Table VIII", "## Ziegler-Nichols",
                             "## Ablations", "Every parameter on which",
                             "**Speed sweep**", "**Detection**", "**State machine**", "**Power**",
                             "Ziegler-Nichols on the twin**"})
    EXPECT_FALSE(has(md, absent)) << absent;
}

TEST(ReportMdSections, FigureLinksOnlyWhenDrawn) {
  EXPECT_TRUE(has(report(base(), true), "![lateral error over the first 10 s, PID vs on-off](results/error_time.png)\n"));
  EXPECT_FALSE(has(report(base(), false), "!["));
}

// ---- Key figures

TEST(ReportMdKeyFigures, TrackingWithThePaperAsPrinted) {
  const std::string k = section(report(base()), "## Key figures");
  EXPECT_EQ(line(k, "- **Tracking"),
            "- **Tracking at PWM 150** (Table IV, mean |lateral error| per trial, n = 50): paper **1.18 cm** (on-off "
            "2.08); twin, tuned PID **0.55 cm** (50/50 completed), tuned on-off **0.83 cm** (49/50); the paper's "
            "algorithm as printed **4.22 cm over the 5.1 % of the run it spent following, 0/50 completed, 0.46 m along "
            "the line on average**.");
  EXPECT_TRUE(has(k, "- **The paper's algorithm as printed cannot follow a line**"));
}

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

// ---- Table VIII

Power power(const std::array<double, 5>& mode_s) {
  TrialRecord t;
  for (size_t i = 0; i < mode_s.size(); ++i) t.mode_s[i] = mode_s[i];
  return analyze_power({t});
}

TEST(ReportMdPower, DutyAndWeightedCurrentPerConfiguration) {
  ExperimentResults r = base();
  r.power = {{"tuned", power({64.4, 16.4, 11.3, 7.8, 0.1})}, {"paper", power({4.4, 0, 0, 95.4, 0.2})}};
  const std::string p = section(report(r), "## Table VIII");
  EXPECT_TRUE(has(p, "| mode | current (mA) | paper duty | paper weighted (mA) | twin `paper` duty | weighted (mA) | "
                     "twin `tuned` duty | weighted (mA) |\n|---|---|---|---|---|---|---|---|\n"))
      << p;
  EXPECT_EQ(line(p, "| Following (straight)"), "| Following (straight) | 380 | 60 % | 228.0 | 4.4 % | 16.7 | 64.4 % | 244.7 |");
  EXPECT_EQ(line(p, "| Search/rotation"), "| Search/rotation | 480 | 5 % | 24.0 | 95.4 % | 457.9 | 7.8 % | 37.4 |");
  // 0.644 * 380 + 0.164 * 450 + 0.113 * 520 + 0.078 * 480 + 0.001 * 85 = 414.8 mA; 2200 / that = 5.30 h
  EXPECT_EQ(line(p, "| **weighted average**"), "| **weighted average** | | | **412** (rows: 407.8) | | **475** | | **415** |");
  EXPECT_EQ(line(p, "| **runtime on 2200 mAh**"), "| **runtime on 2200 mAh** | | | **5.2 h** | | **4.63 h** | | **5.30 h** |");
  EXPECT_TRUE(has(p, "**Default.** One lap of the paper track is 64 % straights, 16 % curves, 11 % avoiding its one box "
                     "and 8 % in the recovery spiral"));
  EXPECT_TRUE(has(p, "**`paper`.** 95 % of its time is spent spinning in SEARCH"));
}

TEST(ReportMdPower, OnlyTheConfigurationsRun) {
  ExperimentResults r = base();
  r.power = {{"paper", power({4.4, 0, 0, 95.4, 0.2})}};
  const std::string md = report(r);
  const std::string p = section(md, "## Table VIII");
  EXPECT_FALSE(has(p, "twin `tuned`"));
  EXPECT_FALSE(has(p, "**Default.**"));
  EXPECT_TRUE(has(p, "**`paper`.**"));
  EXPECT_FALSE(has(section(md, "## Key figures"), "**Power**"));
}

// ---- the tuning check

TEST(ReportMdTune, SweepAndGainsTables) {
  ExperimentResults r = base();
  r.tune = tune_results(true);
  const std::string t = section(report(r), "## Ziegler-Nichols");
  EXPECT_TRUE(has(t, "configuration `tuned`, base PWM 150, `set ki 0`, `set kd 0`, Kp raised over a geometric grid, 3 "
                     "robots per Kp on a 10 m straight started 1 cm off the line; the lateral error after the first 4 s"));
  EXPECT_EQ(line(t, "| 4.8 |"), "| 4.8 | 0/3 | lost the line | - | - | - |");  // no robot on the line: no measures
  EXPECT_EQ(line(t, "| 19.0 |"), "| 19.0 | 3/3 | sustained | 1.79 | 1.80 | 1.18 |");
  EXPECT_EQ(line(t, "| twin: ZN first |"), "| twin: ZN first | 19.0 | 1.79 | 11.42 | 12.74 | 2.549 | 0/10 | 2.19 |");
  EXPECT_EQ(line(t, "| twin: ZN edge |"), "| twin: ZN edge | 215.3 | 0.57 | 129.16 | 453.30 | 9.204 | - | - |");
  EXPECT_EQ(line(t, "| twin: shipped |"), "| twin: shipped |  |  | 100.00 | 10.00 | 10.000 | - | - |");
}

TEST(ReportMdTune, WhatTheTwinFound) {
  ExperimentResults r = base();
  r.tune = tune_results(true);
  std::string md = report(r);
  std::string t = section(md, "## Ziegler-Nichols");
  EXPECT_TRUE(has(t, "**What the twin found.** Below Kp = 19.0 the robot drifts"));
  EXPECT_TRUE(has(t, "(1.79 s at Kp 19.0, 0.57 s at Kp 215.3)"));
  EXPECT_TRUE(has(t, "the stability edge (at Kp 256.0: lost the line) is the closer analogue"));
  EXPECT_FALSE(has(t, "No Kp of the grid"));
  EXPECT_EQ(line(section(md, "## Key figures"), "- **Ziegler-Nichols"),
            "- **Ziegler-Nichols on the twin**: the first sustained oscillation at Kp = 19.0 (T = 1.79 s), the loop's "
            "stability edge at Kp = 215.3 (T = 0.57 s); the paper: K_u = 8.5, T_u = 0.4 s.");

  r.tune = tune_results(false);
  md = report(r);
  t = section(md, "## Ziegler-Nichols");
  EXPECT_TRUE(has(t, "**What the twin found.** No Kp of the grid gave a sustained oscillation by the criterion above."));
  EXPECT_FALSE(has(t, "Below Kp ="));
  EXPECT_EQ(line(section(md, "## Key figures"), "- **Ziegler-Nichols"),
            "- **Ziegler-Nichols on the twin**: no Kp of the grid gave a sustained oscillation; the paper: K_u = 8.5, "
            "T_u = 0.4 s.");
}

TEST(ReportMdTune, NoSweepNoSection) {
  ExperimentResults r = base();
  r.tune = tune_results(true);
  r.tune->points.clear();
  EXPECT_FALSE(has(report(r), "## Ziegler-Nichols"));
}

// ---- ablations and the differences table

AblationResult result(const std::string& protocol, int trials, int a, int b, double x, double y) {
  return lmsim::experiment::test::ablation_result(protocol, trials, a, b, x, y);
}

std::vector<AblationRow> ablations(double gap_cm) {
  return {{"tuned-paper-gains", "tracking", "Kp 4.8, Ki 22, Kd 0.18 (paper)", result("tracking", 10, 0, 0, 2.844, 1.04),
           result("tracking", 10, 10, 0, 0.548, 18.1)},
          {"tuned-paper-avoid", "encounter", "the printed manoeuvre", result("encounter", 50, 0, 0, gap_cm, 0),
           result("encounter", 50, 48, 1, 11.57, 0)},
          {"tuned-no-search-timeout", "lineloss-unrecoverable", "search spins forever (paper)",
           result("lineloss-unrecoverable", 10, 0, 0, 21.4, 2.85), result("lineloss-unrecoverable", 10, 7, 0, 15.2, 1.93)}};
}

TEST(ReportMdAblation, OneRowPerAblationInItsProtocolsWords) {
  ExperimentResults r = base();
  r.ablation = ablations(11.9);
  const std::string a = section(report(r), "## Ablations");
  EXPECT_TRUE(has(a, "and runs 10 robots - the same robots"));
  EXPECT_EQ(line(a, "| `tuned-paper-gains` |"),
            "| `tuned-paper-gains` | Kp 4.8, Ki 22, Kd 0.18 (paper) | course at PWM 150: completed 0/10 (default 10/10), "
            "mean error 2.84 cm (default 0.55), 1.0 m along the line on average (default 18.1) |");
  EXPECT_EQ(line(a, "| `tuned-paper-avoid` |"),
            "| `tuned-paper-avoid` | the printed manoeuvre | box encounters: got past 0/50 (default 48/50), touched the "
            "box in 0 (default 1), braked 11.9 cm from it (default 11.6 cm) |");
  EXPECT_EQ(line(a, "| `tuned-no-search-timeout` |"),
            "| `tuned-no-search-timeout` | search spins forever (paper) | a corner it cannot recover from (145 deg): "
            "stopped by itself in 0/10 (default 7/10), 21 s spinning (default 15 s, 1.9 mAh) before the run ended |");
}

TEST(ReportMdAblation, NoStopGapIsADash) {
  ExperimentResults r = base();
  r.ablation = ablations(-1);  // analyze_ablation's value when no trial braked
  const std::string a = section(report(r), "## Ablations");
  EXPECT_TRUE(has(a, "touched the box in 0 (default 1), braked - from it (default 11.6 cm) |")) << a;
}

// The traced runs of both presets (the table appears where they were drawn) and the dumps it lists.
void dumps(ExperimentResults& r, const ParamDump& paper, const ParamDump& tuned) {
  r.pictures = {{"paper/paper-track", Picture{}}, {"tuned/paper-track", Picture{}}};
  ParamDump p = paper_dump(), t = tuned_dump();
  for (const auto& [k, v] : paper) p[k] = v;
  for (const auto& [k, v] : tuned) t[k] = v;
  r.meta.firmware["paper"] = p;
  r.meta.firmware["tuned"] = t;
}

TEST(ReportMdDifferences, OnlyConfiguredParametersThatDiffer) {
  ExperimentResults r = base();
  r.ablation = ablations(11.9);
  dumps(r,
        {{"kp", "4.800"}, {"samples", "1"}, {"base", "150"}, {"zeta", "1"}, {"white_l", "300"}, {"black_r", "900"},
         {"th_l", "600"}, {"only_paper", "1"}},
        {{"kp", "100.000"}, {"samples", "5"}, {"base", "150"}, {"zeta", "2"}, {"white_l", "310"}, {"black_r", "880"},
         {"th_l", "595"}});
  r.meta.firmware["tuned"].erase("only_paper");
  const std::string c = section(report(r), "## Configurations compared");
  ASSERT_TRUE(has(c, "| parameter | paper | tuned | why | measured: the tuned default with this reverted, same robots |"));
  // A reason and, where its ablation ran, what reverting it measured.
  EXPECT_EQ(line(c, "| `kp` |"),
            "| `kp` | 4.800 | 100.000 | in PWM per unit error: 4.8 x 0.5 = 2.4 PWM is below the motors' ~17 PWM dead "
            "band | `tuned-paper-gains`: course at PWM 150: completed 0/10 (default 10/10), mean error 2.84 cm (default "
            "0.55), 1.0 m along the line on average (default 18.1) |");
  EXPECT_TRUE(has(line(c, "| `samples` |"), "| `samples` | 1 | 5 | all five samples of the median"));
  // the window, the lag and the shortest glimpse from the dumps' samples and tick_ms (5 x 50 ms)
  EXPECT_TRUE(has(line(c, "| `samples` |"), "a 250 ms window that lags the line by 100 ms and erases a glimpse of it "
                                            "shorter than 150 ms | - |"));  // tuned-samples-1 did not run
  EXPECT_EQ(line(c, "| `zeta` |"), "| `zeta` | 1 | 2 | (no reason recorded: add it to report_md_tables.cpp) | - |");
  // Equal values, the per-robot calibration and a parameter only one side has are not differences.
  for (const char* p : {"`base`", "`white_l`", "`black_r`", "`th_l`", "`only_paper`"}) EXPECT_FALSE(has(c, p)) << p;
}

TEST(ReportMdDifferences, NeedsBothParameterDumps) {
  ExperimentResults r = base();
  dumps(r, {{"kp", "4.800"}}, {{"kp", "100.000"}});
  r.pictures.erase("tuned/paper-track");
  EXPECT_FALSE(has(report(r), "Every parameter on which"));
}

// ---- the paper's own numbers

TEST(ReportMdConsistency, ThePapersArithmetic) {
  ExperimentResults r = base();
  r.paper_checks = paper_consistency();
  const std::string c = section(report(r), "## What the paper's own numbers say");
  EXPECT_TRUE(has(c, "that gives [1.083, 1.277]. The on-off CI matches ([1.932, 2.228] vs the printed [1.94, 2.22])"));
  EXPECT_TRUE(has(c, "(pooled SD) is 2.05, not 2.34."));
  EXPECT_TRUE(has(c, "has df = 84.4 (t = 10.24)."));
  EXPECT_TRUE(has(c, "do follow from the table (43.3 %, 34.6 %)."));
  EXPECT_TRUE(has(c, "is not the mean of its four rows (95.75 %)"));
  EXPECT_TRUE(has(c, "(e.g. detect to avoid [1.16, 1.24])"));
  EXPECT_TRUE(has(c, "add up to 407.8 mA, not 412 mA, and 2200 mAh / 412 mA is 5.34 h"));
}

}  // namespace
