#include "sim/experiment/report_md_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/error.h"
#include "sim/experiment/analysis.h"
#include "results_fixtures.h"

namespace {

using namespace lmsim::experiment;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A summary with every field, its CI [lo, hi] (as stats::summarize makes them).
Summary summary(int n, double mean, double sd, double lo, double hi) {
  return lmsim::experiment::test::summary(n, mean, sd, lo, hi, lo, hi);
}

struct FixedCase {
  double v;
  int decimals;
  const char* text;
};

TEST(ReportMdFixed, RoundsToTheDecimalsAndNeverPrintsMinusZero) {
  const FixedCase cases[] = {
      {0.652, 2, "0.65"},   {0.656, 2, "0.66"},      {12.0, 0, "12"},       {1e6, 1, "1000000.0"},
      {-3.14159, 3, "-3.142"}, {-10.0, 0, "-10"},    {-100.0, 2, "-100.00"},
      {-0.05, 2, "-0.05"},  // a real negative below 1 keeps its sign
      {-0.06, 1, "-0.1"},
      {-0.004, 2, "0.00"},  // rounds to zero: no "-0.00"
      {-0.04, 1, "0.0"},    {-0.3, 0, "0"},          {-0.0, 2, "0.00"},
  };
  for (const FixedCase& c : cases) EXPECT_EQ(md::fixed(c.v, c.decimals), c.text) << c.v << " to " << c.decimals;
}

TEST(ReportMdFixed, NonFiniteIsADash) {
  EXPECT_EQ(md::fixed(kNan, 2), "-");
  EXPECT_EQ(md::fixed(kInf, 1), "-");
  EXPECT_EQ(md::fixed(-kInf, 0), "-");
}

TEST(ReportMdDuration, SecondsThenMinutesAndSeconds) {
  const std::pair<double, const char*> cases[] = {{0, "0 s"},           {59.4, "59 s"},        {59.6, "1 min 0 s"},
                                                  {432, "7 min 12 s"},  {344.2, "5 min 44 s"}, {3600, "60 min 0 s"}};
  for (const auto& [s, text] : cases) EXPECT_EQ(md::duration(s), text) << s;
}

TEST(ReportMdInterval, BracketsAPairElseDash) {
  EXPECT_EQ(md::interval(Interval{1.08, 1.28}, 2), "[1.08, 1.28]");
  EXPECT_EQ(md::interval(Interval{-0.004, 2.5}, 1), "[0.0, 2.5]");
  EXPECT_EQ(md::interval(-1.5, -0.25, 2), "[-1.50, -0.25]");
  EXPECT_EQ(md::interval(kNan, 1, 2), "[-, 1.00]");  // a bound that is not a number
}

TEST(ReportMdCount, TheNOrZero) {
  EXPECT_EQ(md::count(summary(7, 1, 0, 1, 1)), 7);
  EXPECT_EQ(md::count(Summary{}), 0);
}

TEST(ReportMdField, DashWhenNoSamplesOrNoValue) {
  Summary s = summary(3, 0.652, 0.091, 0.5, 0.8);
  EXPECT_EQ(md::field(s, &Summary::stddev), "0.09");
  EXPECT_EQ(md::field(s, &Summary::max, 1), "0.8");
  s.rmse_about_zero = kNan;  // what a JSON null reads as
  EXPECT_EQ(md::field(s, &Summary::rmse_about_zero), "-");
  Summary stray;  // n = 0 wins over a stray value
  stray.mean = 1;
  EXPECT_EQ(md::field(stray, &Summary::mean), "-");
}

TEST(ReportMdMean, MeanAloneWithSdAndWithCi) {
  const Summary two = summary(2, 0.652, 0.091, 0.62, 0.68);
  EXPECT_EQ(md::mean(two), "0.65");
  EXPECT_EQ(md::mean(two, 0), "1");
  EXPECT_EQ(md::mean_sd(two), "0.65 +- 0.09");
  EXPECT_EQ(md::mean_sd(two, 1), "0.7 +- 0.1");
  EXPECT_EQ(md::ci(two), "[0.62, 0.68]");
  EXPECT_EQ(md::ci(two, 1), "[0.6, 0.7]");
}

TEST(ReportMdMean, OneSampleHasNoSdNorCi) {
  const Summary one = summary(1, 0.652, 0, 0.652, 0.652);
  EXPECT_EQ(md::mean(one), "0.65");
  EXPECT_EQ(md::mean_sd(one), "0.65");
  EXPECT_EQ(md::ci(one), "-");
}

TEST(ReportMdMean, NoSamplesIsADashEverywhere) {
  const Summary none = lmsim::stats::summarize({});  // n = 0, what the analysis makes of no samples
  EXPECT_EQ(md::mean(none), "-");
  EXPECT_EQ(md::mean_sd(none), "-");
  EXPECT_EQ(md::ci(none), "-");
}

TEST(ReportMdMean, ReadsTheAnalysisSummaries) {
  const Summary s = lmsim::stats::summarize({0.6, 0.7});  // sd 0.0707, CI 0.65 +- 12.706 * 0.05
  EXPECT_EQ(md::mean_sd(s), "0.65 +- 0.07");
  EXPECT_EQ(md::ci(s, 1), "[0.0, 1.3]");
  EXPECT_EQ(md::field(s, &Summary::min), "0.60");
  EXPECT_EQ(md::field(s, &Summary::rmse_about_zero, 3), "0.652");
}

TEST(ReportMdPValue, TinyScientificOrThreeDecimals) {
  const std::pair<double, const char*> cases[] = {
      {0.5, "0.500"},        {0.0354938, "0.035"}, {0.001, "0.001"},     {0.000999, "1.0e-03"},
      {9.9e-08, "9.9e-08"}, {1e-10, "1.0e-10"},    {9.9e-11, "< 1e-10"}, {0, "< 1e-10"},
  };
  for (const auto& [p, text] : cases) EXPECT_EQ(md::p_value(p), text) << p;
  EXPECT_EQ(md::p_value(kNan), "-");
  EXPECT_EQ(md::p_value(kInf), "-");
}

TEST(ReportMdNumbers, ShortestWordsAndPercent) {
  EXPECT_EQ(md::num(0.4), "0.4");
  EXPECT_EQ(md::num(25), "25");
  EXPECT_EQ(md::num(0.255), "0.255");
  EXPECT_EQ(md::words(5), "five");
  EXPECT_EQ(md::words(10), "ten");
  EXPECT_EQ(md::words(12), "12");
  EXPECT_EQ(md::words(2.5), "2.5");
  EXPECT_EQ(md::pct(12.34, 1), "12.3 %");
}

// The manoeuvre's duration on the robot the dump describes, as the firmware
// times it: the paper's (124 mm, 90 deg at PWM 54, 100 mm) is its printed 2.9 s.
TEST(ReportMdFirmware, ManoeuvreTimeAndMissingDumps) {
  const ParamDump d = {{"stop_ms", "1000"},  {"reverse_mm", "124"}, {"turn_deg", "90"},   {"aside_mm", "100"},
                       {"return_deg", "0"},  {"pass_mm", "0"},      {"avoid_pwm", "100"}, {"turn_pwm", "54"},
                       {"cal_pwm", "70"},    {"cal_fast_pwm", "140"}, {"spin_ms", "2781"}, {"spin_fast_ms", "1195"},
                       {"track_mm", "140"}};
  EXPECT_NEAR(md::manoeuvre_s(d), 1.0 + 0.5 + 1.0 + 0.4, 0.02);
  ParamDump turning = d;
  turning["return_deg"] = "90";  // another second at PWM 54
  EXPECT_NEAR(md::manoeuvre_s(turning), 3.9, 0.03);
  EXPECT_TRUE(std::isnan(md::paper_speed_m_s(110)));
  ExperimentResults r;
  r.meta.firmware["tuned"] = d;
  EXPECT_EQ(&md::firmware(r, "tuned"), &r.meta.firmware.at("tuned"));
  try {
    md::firmware(r, "paper");
    ADD_FAILURE() << "no dump, no error";
  } catch (const lmsim::SimError& e) {
    EXPECT_NE(std::string(e.what()).find("'paper' (meta.firmware)"), std::string::npos) << e.what();
  }
}

TEST(ReportMdDoc, StreamsAndLinksFiguresOnlyWhenDrawn) {
  md::Doc with("results", true), without("results", false);
  for (md::Doc* d : {&with, &without}) {
    *d << "mean " << md::fixed(0.652, 2) << " cm, n = " << 3 << "\n";
    d->figure("error_time.png", "error over time");
    *d << "end";
  }
  EXPECT_EQ(with.str(), "mean 0.65 cm, n = 3\n![error over time](results/error_time.png)\n\nend");
  EXPECT_EQ(without.str(), "mean 0.65 cm, n = 3\nend");
}

}  // namespace
