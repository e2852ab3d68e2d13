#include "sim/stats.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

// Reference values: printed t tables where they exist (4-6 digits), closed
// forms (df = 1, 2; I_x(a, 1), I_x(1, b)), and, where a value is given to more
// digits, mpmath 1.3 at 30 digits (betainc(..., regularized=True), findroot on
// the CDF), which shares no code with sim/src/stats.cpp.

namespace {

namespace st = lmsim::stats;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// --- regularized incomplete beta ---------------------------------------------

TEST(StatsIncompleteBeta, KnownValues) {
  struct Case { double a, b, x, expected; };
  const Case cases[] = {
      {2, 3, 0.5, 0.6875},  // binomial sum: 6x^2(1-x)^2 + 4x^3(1-x) + x^4 = 11/16
      {0.5, 0.5, 0.3, 0.369010119565545},  // arcsine law: 2/pi * asin(sqrt(0.3))
      {5, 10, 0.2, 0.1298396258304},       // mpmath
      {10, 5, 0.7, 0.58420118621935},      // mpmath
      {2.5, 1.5, 0.9, 0.90211935705862},   // mpmath
      {100, 100, 0.5, 0.5},                // symmetric
      {100, 120, 0.45, 0.447801230147708}, // mpmath
      {3, 4, 0, 0},
      {3, 4, 1, 1},
  };
  for (const auto& c : cases) {
    EXPECT_NEAR(st::regularized_incomplete_beta(c.a, c.b, c.x), c.expected, 1e-12)
        << "I_" << c.x << "(" << c.a << ", " << c.b << ")";
  }
  EXPECT_NEAR(2 / kPi * std::asin(std::sqrt(0.3)), 0.369010119565545, 1e-14);  // the row above
}

// Closed forms and the reflection I_x(a, b) = 1 - I_{1-x}(b, a), over a grid.
TEST(StatsIncompleteBeta, ClosedFormsAndReflection) {
  const double xs[] = {0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99};
  const double shapes[] = {0.5, 1, 2, 3.5, 10, 40};
  for (double x : xs) {
    EXPECT_NEAR(st::regularized_incomplete_beta(1, 1, x), x, 1e-14);
    for (double s : shapes) {
      EXPECT_NEAR(st::regularized_incomplete_beta(s, 1, x), std::pow(x, s), 1e-13) << s << " " << x;
      EXPECT_NEAR(st::regularized_incomplete_beta(1, s, x), 1 - std::pow(1 - x, s), 1e-13)
          << s << " " << x;
      for (double b : shapes) {
        EXPECT_NEAR(st::regularized_incomplete_beta(s, b, x),
                    1 - st::regularized_incomplete_beta(b, s, 1 - x), 1e-13)
            << s << " " << b << " " << x;
      }
    }
  }
}

TEST(StatsIncompleteBeta, RejectsBadArguments) {
  EXPECT_THROW(st::regularized_incomplete_beta(0, 1, 0.5), std::invalid_argument);
  EXPECT_THROW(st::regularized_incomplete_beta(1, -1, 0.5), std::invalid_argument);
  EXPECT_THROW(st::regularized_incomplete_beta(1, 1, 1.5), std::invalid_argument);
}

TEST(StatsLogGamma, KnownValues) {
  struct Case { double x, expected; };
  const Case cases[] = {
      {1, 0}, {2, 0}, {3, std::log(2.0)}, {11, std::log(3628800.0)},  // (n-1)!
      {0.5, 0.5 * std::log(kPi)},                                      // Gamma(1/2) = sqrt(pi)
  };
  for (const auto& c : cases) EXPECT_NEAR(st::log_gamma(c.x), c.expected, 1e-13) << c.x;
}

// --- Student t -----------------------------------------------------------------

// Two-sided critical values as printed in t tables.
TEST(StatsStudentT, QuantilesMatchPublishedTables) {
  struct Case { double p, df, expected; };
  const Case cases[] = {
      {0.975, 1, 12.7062},  {0.975, 9, 2.26216}, {0.975, 49, 2.00958},
      {0.975, 98, 1.98447}, {0.95, 10, 1.81246}, {0.995, 30, 2.75000},
      {0.975, 2, 4.30265},  {0.975, 5, 2.57058}, {0.975, 14, 2.14479},
      {0.9995, 3, 12.9240}, {0.99, 20, 2.52798}, {0.9, 3, 1.63774},
      {0.975, 1e6, 1.95997},  // approaches z_0.975 = 1.959964
  };
  for (const auto& c : cases) {
    EXPECT_NEAR(st::student_t_quantile(c.p, c.df), c.expected, 1e-4) << c.p << ", df " << c.df;
    EXPECT_NEAR(st::student_t_quantile(1 - c.p, c.df), -c.expected, 1e-4) << c.p << ", df " << c.df;
  }
}

// The same with the digits a table leaves off (mpmath), to 1e-9 relative.
TEST(StatsStudentT, QuantilesToNineDigits) {
  struct Case { double p, df, expected; };
  const Case cases[] = {
      {0.975, 1, 12.7062047362},   {0.975, 9, 2.2621571628},   {0.975, 49, 2.00957523713},
      {0.975, 98, 1.98446745451},  {0.95, 10, 1.81246112281},  {0.995, 30, 2.74999565357},
      {0.975, 1e6, 1.95996635681}, {0.975, 1e8, 1.95996400826}, {0.6, 4.5, 0.268751835542175},
      {1e-10, 5, -156.825592708894},
  };
  for (const auto& c : cases) {
    EXPECT_NEAR(st::student_t_quantile(c.p, c.df), c.expected, 1e-9 * std::fabs(c.expected))
        << c.p << ", df " << c.df;
  }
}

// df = 1 (Cauchy): F(t) = 1/2 + atan(t)/pi; df = 2: F(t) = 1/2 + t / (2 sqrt(2 + t^2)).
TEST(StatsStudentT, CdfMatchesClosedForms) {
  const double ts[] = {-1e6, -300, -12.7, -3, -1, -0.25, 0, 0.1, 1, 2.5, 40, 1e5};
  for (double t : ts) {
    EXPECT_NEAR(st::student_t_cdf(t, 1), 0.5 + std::atan(t) / kPi, 1e-14) << t;
    EXPECT_NEAR(st::student_t_cdf(t, 2), 0.5 + t / (2 * std::sqrt(2 + t * t)), 1e-14) << t;
  }
  // Far tails keep relative precision: P(T <= -1e6), df 1, is 1 / (pi * 1e6) to 1e-12.
  EXPECT_NEAR(st::student_t_cdf(-1e6, 1) * kPi * 1e6, 1, 1e-10);
}

TEST(StatsStudentT, CdfKnownValues) {
  struct Case { double t, df, expected; };
  const Case cases[] = {
      {1, 1, 0.75},
      {2, 5, 0.949030260585071},       // mpmath
      {-1.5, 10, 0.0822536632227201},  // mpmath
      {3, 30, 0.997305017967174},      // mpmath
      {0.5, 2.5, 0.671151040065143},   // mpmath, non-integer df
      {-50, 3, 8.80857602063599e-6},   // mpmath, a far tail
      {-10, 84.42234647, 2.75762962554319e-16},  // mpmath: below 1 - cdf's resolution
      {-3, 0.01, 0.479959961822687},       // mpmath: df < 1, tails ~ |t|^-df
      {-1e6, 0.01, 0.422646653435816},     // mpmath
      {-1e200, 0.3, 3.49500723383858e-61},  // mpmath: t^2 overflows a double
      {-1e300, 1, 3.18309886183791e-301},   // Cauchy: 1 / (pi * 1e300)
  };
  for (const auto& c : cases) {
    EXPECT_NEAR(st::student_t_cdf(c.t, c.df), c.expected, 1e-12 * c.expected)
        << c.t << ", df " << c.df;
  }
}

TEST(StatsStudentT, CdfSymmetricAndMonotone) {
  const double dfs[] = {1, 2.5, 7, 30, 1000, 1e6, kInf};
  for (double df : dfs) {
    EXPECT_DOUBLE_EQ(st::student_t_cdf(0, df), 0.5) << df;
    double previous = 0;
    for (double t = -20; t <= 20; t += 0.37) {
      const double f = st::student_t_cdf(t, df);
      EXPECT_NEAR(f + st::student_t_cdf(-t, df), 1, 1e-14) << t << ", df " << df;
      EXPECT_GE(f, previous) << t << ", df " << df;
      previous = f;
    }
    EXPECT_EQ(st::student_t_cdf(-kInf, df), 0);
    EXPECT_EQ(st::student_t_cdf(kInf, df), 1);
  }
}

// As df grows the t distribution becomes the standard normal: Phi(1.96) = 0.975002104852,
// and at df = 1e6, P(T <= 1.96) = 0.975001966209 (mpmath), 1.4e-7 short of it.
TEST(StatsStudentT, LargeDfApproachesNormal) {
  EXPECT_NEAR(st::student_t_cdf(1.96, kInf), 0.975002104851780, 1e-14);
  EXPECT_NEAR(st::student_t_cdf(1.96, 1e6), 0.975001966208585, 1e-11);
  EXPECT_NEAR(st::student_t_cdf(1.96, 1e12), 0.975002104851780, 1e-12);
}

// Either side of df = 1e7, where the CDF switches from the incomplete beta to
// Fisher's expansion about the normal; mpmath values, relative tolerance.
TEST(StatsStudentT, LargeDfTails) {
  struct Case { double t, df, expected, tolerance; };
  const Case cases[] = {
      {-2, 5e6, 0.022750158943665, 1e-9},
      {-10, 1e6, 7.63930538408912e-24, 1e-10},
      {-1.96, 2e7, 0.0249979020804386, 1e-12},
      {-5, 1e8, 2.86652055063364e-7, 1e-12},
      {-10, 1e8, 7.62004731512392e-24, 1e-12},
      {-0.5, 1e12, 0.308537538726042, 1e-14},
  };
  for (const auto& c : cases) {
    EXPECT_NEAR(st::student_t_cdf(c.t, c.df), c.expected, c.tolerance * c.expected)
        << c.t << ", df " << c.df;
  }
  EXPECT_NEAR(st::student_t_quantile(0.975, kInf), 1.959963985, 1e-9);
}

TEST(StatsStudentT, QuantileInvertsCdf) {
  const double ps[] = {1e-12, 1e-6, 0.001, 0.025, 0.3, 0.5, 0.7, 0.975, 0.999999};
  const double dfs[] = {1, 3, 9.5, 49, 1e4};
  for (double df : dfs) {
    for (double p : ps) {
      const double q = st::student_t_quantile(p, df);
      EXPECT_NEAR(st::student_t_cdf(q, df), p, 1e-12 * std::max(p, 1e-3))
          << p << ", df " << df;
    }
  }
  // Cauchy: F^-1(p) = tan(pi (p - 1/2)) = 318309.886...
  EXPECT_NEAR(st::student_t_quantile(0.999999, 1), std::tan(kPi * (0.999999 - 0.5)), 1e-4);
  EXPECT_EQ(st::student_t_quantile(0, 5), -kInf);
  EXPECT_EQ(st::student_t_quantile(1, 5), kInf);
  EXPECT_THROW(st::student_t_quantile(1.5, 5), std::invalid_argument);
  EXPECT_THROW(st::student_t_quantile(0.5, 0), std::invalid_argument);
  EXPECT_THROW(st::student_t_cdf(1, -2), std::invalid_argument);
}

// --- summarize -------------------------------------------------------------------

TEST(StatsSummarize, SmallSamples) {
  struct Case {
    std::vector<double> x;
    size_t n;
    double mean, stddev, min, max, ci_low, ci_high, rms;
  };
  const Case cases[] = {
      {{}, 0, 0, 0, 0, 0, 0, 0, 0},
      {{4.5}, 1, 4.5, 0, 4.5, 4.5, 4.5, 4.5, 4.5},
      // n = 2: mean 2, s = sqrt(2), half width = 12.7062047 * sqrt(2) / sqrt(2) = 12.7062047
      {{1, 3}, 2, 2, std::sqrt(2.0), 1, 3, 2 - 12.7062047362, 2 + 12.7062047362, std::sqrt(5.0)},
      // mean 3, s^2 = (4+1+0+1+4)/4 = 2.5, half = 2.7764451052 * sqrt(2.5 / 5) (t_{0.975,4})
      {{5, 1, 3, 2, 4}, 5, 3, std::sqrt(2.5), 1, 5, 3 - 1.9632432, 3 + 1.9632432, std::sqrt(11.0)},
      {{-2, -2, -2}, 3, -2, 0, -2, -2, -2, -2, 2},  // RMS about zero ignores the sign
  };
  for (const auto& c : cases) {
    const st::Summary s = st::summarize(c.x);
    EXPECT_EQ(s.n, c.n);
    EXPECT_DOUBLE_EQ(s.mean, c.mean) << "n " << c.n;
    EXPECT_DOUBLE_EQ(s.stddev, c.stddev) << "n " << c.n;
    EXPECT_EQ(s.min, c.min);
    EXPECT_EQ(s.max, c.max);
    EXPECT_NEAR(s.ci95_low, c.ci_low, 1e-6) << "n " << c.n;
    EXPECT_NEAR(s.ci95_high, c.ci_high, 1e-6) << "n " << c.n;
    EXPECT_DOUBLE_EQ(s.rmse_about_zero, c.rms) << "n " << c.n;
  }
}

// A constant sample has SD exactly 0, not roundoff: 1.1 * 3 / 3 != 1.1 in binary.
TEST(StatsSummarize, ConstantSampleHasExactlyZeroSpread) {
  const st::Summary s = st::summarize({1.1, 1.1, 1.1});
  EXPECT_EQ(s.mean, 1.1);
  EXPECT_EQ(s.stddev, 0);
  EXPECT_EQ(s.ci95_low, 1.1);
  EXPECT_EQ(s.ci95_high, 1.1);
}

// Two-pass variance: a large offset does not swamp a small spread.
TEST(StatsSummarize, LargeOffsetKeepsPrecision) {
  const st::Summary s = st::summarize({1e9 + 1, 1e9 + 2, 1e9 + 3});
  EXPECT_DOUBLE_EQ(s.mean, 1e9 + 2);
  EXPECT_NEAR(s.stddev, 1, 1e-9);
}

// --- Welch t-test ----------------------------------------------------------------

// Wikipedia, "Welch's t-test", example 1 (n = 15 each). By hand:
//   a: sum 312.3, mean 20.82;      sum x^2 6612.23, SS = 6612.23 - 312.3^2/15 = 110.144,
//      s^2 = 110.144 / 14 = 7.8674286, s^2/n = 0.52449524
//   b: sum 344.8, mean 22.986667;  sum x^2 7979.18, SS = 7979.18 - 344.8^2/15 = 53.377333,
//      s^2 = 53.377333 / 14 = 3.8126667, s^2/n = 0.25417778
//   se^2 = 0.52449524 + 0.25417778 = 0.77867302, se = 0.88242451
//   t = (20.82 - 22.986667) / 0.88242451 = -2.1666667 / 0.88242451 = -2.4553564
//   df = se^4 / ((0.52449524^2 + 0.25417778^2) / 14) = 0.60633167 / 0.02426440 = 24.988529
//   p two-tailed = 0.0213780 (quoted, rounded, as t = -2.46, p = 0.021; df 24.99, not 24.9);
//   p one-tailed for H1 mean(a) > mean(b) = 1 - 0.0213780 / 2 = 0.9893110 (mpmath agrees).
//   Cohen's d: pooled s^2 = (110.144 + 53.377333) / 28 = 5.8400476, d = -2.1666667 / 2.4166604
//   = -0.8965694.
const std::vector<double> kWikiA = {27.5, 21.0, 19.0, 23.6, 17.0, 17.9, 16.9, 20.1,
                                    21.9, 22.6, 23.1, 19.6, 19.0, 21.7, 21.4};
const std::vector<double> kWikiB = {27.1, 22.0, 20.8, 23.4, 23.4, 23.5, 25.8, 22.0,
                                    24.8, 20.2, 21.9, 22.1, 22.9, 20.5, 24.4};

TEST(StatsWelch, WikipediaExample) {
  const st::WelchResult w = st::welch_t_test(kWikiA, kWikiB);
  EXPECT_NEAR(w.mean_diff, -2.1666667, 1e-7);
  EXPECT_NEAR(w.t, -2.4553564, 1e-7);
  EXPECT_NEAR(w.df, 24.988529, 1e-6);
  EXPECT_NEAR(w.p_two_tailed, 0.0213780014629, 1e-10);
  EXPECT_NEAR(w.p_one_tailed, 0.989310999269, 1e-10);

  const st::WelchResult r = st::welch_t_test(kWikiB, kWikiA);  // swapped: H1 now holds
  EXPECT_NEAR(r.t, 2.4553564, 1e-7);
  EXPECT_NEAR(r.p_one_tailed, 0.0106890007315, 1e-10);
  EXPECT_NEAR(r.p_two_tailed, w.p_two_tailed, 1e-15);
}

TEST(StatsWelch, FromSummaryMatchesRawData) {
  const st::Summary a = st::summarize(kWikiA), b = st::summarize(kWikiB);
  const st::WelchResult raw = st::welch_t_test(kWikiA, kWikiB);
  const st::WelchResult sum = st::welch_from_summary(a.mean, a.stddev, a.n, b.mean, b.stddev, b.n);
  EXPECT_DOUBLE_EQ(sum.t, raw.t);
  EXPECT_DOUBLE_EQ(sum.df, raw.df);
  EXPECT_DOUBLE_EQ(sum.p_one_tailed, raw.p_one_tailed);
}

// Equal n and SDs: with v = s^2/n, df = (2v)^2 / (2 v^2 / (n - 1)) = 2n - 2, the pooled df.
TEST(StatsWelch, EqualVariancesGivePooledDf) {
  const st::WelchResult w = st::welch_from_summary(10, 2, 20, 9, 2, 20);
  EXPECT_NEAR(w.df, 38, 1e-12);
  EXPECT_NEAR(w.t, 1 / std::sqrt(8.0 / 20), 1e-12);  // 1 / sqrt(4/20 + 4/20)
}

// No spread: the sign of the difference decides, and nothing is NaN.
TEST(StatsWelch, ZeroVarianceTable) {
  struct Case {
    std::vector<double> a, b;
    double t, p_one, p_two;
  };
  const Case cases[] = {
      {{2, 2, 2}, {1, 1}, kInf, 0, 0},
      {{1, 1}, {2, 2, 2}, -kInf, 1, 0},
      {{3, 3}, {3, 3, 3}, 0, 0.5, 1},
      {{5}, {5}, 0, 0.5, 1},  // n = 1 each: df = 0, still no NaN
  };
  for (const auto& c : cases) {
    const st::WelchResult w = st::welch_t_test(c.a, c.b);
    EXPECT_EQ(w.t, c.t);
    EXPECT_EQ(w.p_one_tailed, c.p_one);
    EXPECT_EQ(w.p_two_tailed, c.p_two);
    EXPECT_FALSE(std::isnan(w.df));
  }
}

// One sample without spread: df = n - 1 of the other, t from its SE alone.
TEST(StatsWelch, OneSampleWithoutSpread) {
  const st::WelchResult w = st::welch_t_test({1, 2, 3, 4, 5}, {0, 0, 0});
  EXPECT_NEAR(w.df, 4, 1e-12);
  EXPECT_NEAR(w.t, 3 / std::sqrt(2.5 / 5), 1e-12);
  const st::WelchResult one = st::welch_t_test({1, 2, 3, 4, 5}, {0});  // n = 1 has s = 0
  EXPECT_NEAR(one.df, 4, 1e-12);
}

TEST(StatsWelch, RejectsEmptyOrInconsistentSamples) {
  EXPECT_THROW(st::welch_t_test({}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(st::welch_from_summary(1, 0.5, 1, 0, 1, 10), std::invalid_argument);  // n 1, SD > 0
  EXPECT_THROW(st::welch_from_summary(1, -1, 5, 0, 1, 10), std::invalid_argument);
}

// --- Cohen's d -------------------------------------------------------------------

TEST(StatsCohensD, KnownValues) {
  EXPECT_NEAR(st::cohens_d(kWikiA, kWikiB), -0.896569390704, 1e-10);  // see the Welch comment
  struct Case { double m1, s1; size_t n1; double m2, s2; size_t n2; double expected; };
  const Case cases[] = {
      {10, 2, 20, 9, 2, 20, 0.5},     // equal SDs: d = diff / s
      {5, 1, 10, 4, 3, 10, 1 / std::sqrt(5.0)},  // pooled s^2 = (9 * 1 + 9 * 9) / 18 = 5
      {5, 1, 4, 4, 3, 10, 1 / std::sqrt(84.0 / 12)},  // (3 * 1 + 9 * 9) / 12 = 7: n-weighted
      {3, 0, 5, 3, 0, 5, 0},          // no spread, same mean
      {4, 0, 5, 3, 0, 5, kInf},       // no spread, different means
      {3, 0, 5, 4, 0, 5, -kInf},
  };
  for (const auto& c : cases) {
    EXPECT_DOUBLE_EQ(st::cohens_d_from_summary(c.m1, c.s1, c.n1, c.m2, c.s2, c.n2), c.expected)
        << c.m1 << " vs " << c.m2;
  }
  EXPECT_EQ(st::cohens_d({7}, {7}), 0);  // n = 1 each: no dof, no NaN
  EXPECT_THROW(st::cohens_d({1, 2}, {}), std::invalid_argument);
}

// --- improvement and percentile ----------------------------------------------------

TEST(StatsImprovement, Table) {
  struct Case { double baseline, value, expected; };
  const Case cases[] = {
      {2.08, 1.18, 43.269230769},  // the paper's headline 43.3 %
      {10, 10, 0}, {10, 12, -20}, {4, 0, 100}, {-2, -1, 50},
  };
  for (const auto& c : cases) {
    EXPECT_NEAR(st::improvement_percent(c.baseline, c.value), c.expected, 1e-8);
  }
  EXPECT_THROW(st::improvement_percent(0, 1), std::invalid_argument);
}

TEST(StatsPercentile, Table) {
  const std::vector<double> x = {15, 20, 35, 40, 50};  // already sorted; ranks 0..4
  struct Case { std::vector<double> x; double p, expected; };
  const Case cases[] = {
      {x, 0, 15}, {x, 100, 50}, {x, 50, 35},
      {x, 25, 20},     // rank 1
      {x, 40, 29},     // rank 1.6: 20 + 0.6 * 15
      {x, 90, 46},     // rank 3.6: 40 + 0.6 * 10
      {{50, 15, 40, 20, 35}, 40, 29},  // order does not matter
      {{7}, 0, 7}, {{7}, 63, 7}, {{7}, 100, 7},
      {{1, 2}, 50, 1.5}, {{1, 2}, 99, 1.99},
  };
  for (const auto& c : cases) {
    EXPECT_NEAR(st::percentile(c.x, c.p), c.expected, 1e-12) << "p " << c.p;
  }
  EXPECT_THROW(st::percentile({}, 50), std::invalid_argument);
  EXPECT_THROW(st::percentile(x, -1), std::invalid_argument);
  EXPECT_THROW(st::percentile(x, 100.5), std::invalid_argument);
}

// --- the paper's Table IV, from its summary statistics -------------------------------

// Baseline 2.08 +- 0.52, tuned 1.18 +- 0.34, n = 50 each. By hand:
//   se^2 = 0.52^2/50 + 0.34^2/50 = 0.005408 + 0.002312 = 0.00772, se = 0.0878635
//   t = 0.90 / 0.0878635 = 10.2432
//   df = 0.00772^2 / ((0.005408^2 + 0.002312^2) / 49) = 5.95984e-5 / 7.05955e-7 = 84.42
//   p one-tailed = P(T_84.42 >= 10.243) = 8.977e-17 (mpmath)
//   pooled SD = sqrt((0.52^2 + 0.34^2) / 2) = sqrt(0.193) = 0.439318, d = 0.90 / 0.439318 = 2.0486
//   The paper's d = 2.34 would need a pooled SD of 0.90 / 2.34 = 0.3846 (or a mean
//   difference of 2.34 * 0.4393 = 1.028); it matches no usual variant (Glass's delta with
//   either SD gives 1.73 or 2.65, Hedges' g 2.033).
//   95 % CI, tuned: 1.18 -+ t_{0.975,49} * 0.34 / sqrt(50) = 1.18 -+ 2.0095752 * 0.0480833
//   = 1.18 -+ 0.0966269 -> [1.0834, 1.2766]. The paper's [1.06, 1.30] has half width 0.12,
//   which with n = 50 needs SD 0.422 (or, with SD 0.34, n = 33).
//   Baseline: 2.08 -+ 2.0095752 * 0.52 / sqrt(50) = 2.08 -+ 0.1477824 -> [1.9322, 2.2278].
TEST(StatsPaper, TableFourFromSummaryStatistics) {
  const st::WelchResult w = st::welch_from_summary(2.08, 0.52, 50, 1.18, 0.34, 50);
  EXPECT_NEAR(w.t, 10.2431577061, 1e-9);
  EXPECT_NEAR(w.df, 84.42234647, 1e-7);
  EXPECT_NEAR(w.p_one_tailed, 8.97718038102e-17, 1e-8 * 8.97718038102e-17);
  EXPECT_NEAR(w.p_two_tailed, 1.7954360762e-16, 1e-8 * 1.7954360762e-16);

  EXPECT_NEAR(st::cohens_d_from_summary(2.08, 0.52, 50, 1.18, 0.34, 50), 2.04863154123, 1e-10);
  EXPECT_NEAR(st::improvement_percent(2.08, 1.18), 43.3, 0.05);
}

// summarize() gives the t-based interval: build a sample with exactly mean 1.18 and
// SD 0.34 (n = 50: 25 at 1.18 - h, 25 at 1.18 + h, h = 0.34 * sqrt(49/50)).
TEST(StatsPaper, ConfidenceIntervalIsTBased) {
  struct Case { double mean, sd, low, high; };
  const Case cases[] = {
      {1.18, 0.34, 1.0833731, 1.2766269},  // paper prints [1.06, 1.30]
      {2.08, 0.52, 1.9322176, 2.2277824},
  };
  for (const auto& c : cases) {
    const double h = c.sd * std::sqrt(49.0 / 50.0);
    std::vector<double> x;
    for (int i = 0; i < 25; ++i) {
      x.push_back(c.mean - h);
      x.push_back(c.mean + h);
    }
    const st::Summary s = st::summarize(x);
    EXPECT_NEAR(s.mean, c.mean, 1e-12);
    EXPECT_NEAR(s.stddev, c.sd, 1e-12);
    EXPECT_NEAR(s.ci95_low, c.low, 1e-7);
    EXPECT_NEAR(s.ci95_high, c.high, 1e-7);
  }
}

}  // namespace
