// Statistics over simulated trials, the ones the paper reports: mean, sample
// SD, t-based 95 % CI, one-tailed Welch t-test, Cohen's d, improvement %.
// Pure <cmath>; the Student t distribution comes from the regularized
// incomplete beta function (continued fraction, Numerical Recipes' betacf),
// and above df = 1e7 from Fisher's expansion about the normal.
//
//   namespace st = lmsim::stats;
//   std::vector<double> baseline = ..., tuned = ...;  // e.g. RMS lateral error per lap, cm
//   st::Summary s = st::summarize(tuned);      // s.mean, s.stddev, [s.ci95_low, s.ci95_high]
//   st::WelchResult w = st::welch_t_test(baseline, tuned);
//   bool better = w.p_one_tailed < 0.05;       // H1: mean(baseline) > mean(tuned)
//   double d = st::cohens_d(baseline, tuned);
//   double pct = st::improvement_percent(st::summarize(baseline).mean, s.mean);
//                                              // means 2.08 -> 1.18 give 43.3 (%)
//
// Inputs are assumed finite. Functions that cannot give a meaningful number
// (an empty sample, p out of range, a zero baseline) throw std::invalid_argument
// rather than return NaN; summarize() alone accepts n = 0, since Summary says n.
#pragma once
#include <cstddef>
#include <vector>

namespace lmsim::stats {

struct Summary {
  size_t n = 0;
  double mean = 0;
  double stddev = 0;  // sample SD (divides by n - 1); 0 when n < 2
  double min = 0;
  double max = 0;
  double ci95_low = 0;   // mean -+ t_{0.975, n-1} * stddev / sqrt(n);
  double ci95_high = 0;  // [mean, mean] when n = 1
  double rmse_about_zero = 0;  // sqrt(mean(x^2)): RMS of errors whose target is 0
};

// n = 0: every field 0. n = 1: stddev 0, CI [mean, mean].
Summary summarize(const std::vector<double>& x);

// ln|Gamma(x)|, x > 0.
double log_gamma(double x);

// I_x(a, b) for a, b > 0, x in [0, 1]: ~1e-14 relative while a, b <= ~1e3;
// digits go as max(a, b) grows (~1e-11 at 2.5e6).
double regularized_incomplete_beta(double a, double b, double x);

// P(T <= t) for Student's t with df > 0 degrees of freedom (df need not be an
// integer; df = infinity is the standard normal). The small side is never
// 1 - (something near 1), so tails keep their relative precision: ~1e-14 up
// to df = 300, ~1e-11 up to 1e7; above, ~1e-12 for |t| <= 10, 1e-9 at |t| = 20.
double student_t_cdf(double t, double df);

// The t with student_t_cdf(t, df) = p, p in (0, 1); p = 0 / 1 give -inf / +inf.
double student_t_quantile(double p, double df);

struct WelchResult {
  double t = 0;
  double df = 0;            // Welch-Satterthwaite
  double p_one_tailed = 0;  // H1: mean(a) > mean(b)
  double p_two_tailed = 0;
  double mean_diff = 0;     // mean(a) - mean(b)
};

// Welch's unequal-variance t-test. Both variances 0: t = +-inf (p one-tailed
// 0 or 1, two-tailed 0) or, with equal means, t = 0 (p 0.5 and 1); df is then
// n_a + n_b - 2, since the Satterthwaite formula is 0 / 0. Needs n >= 1 each.
WelchResult welch_t_test(const std::vector<double>& a, const std::vector<double>& b);

// The same test from published summary statistics (s = sample SD).
WelchResult welch_from_summary(double mean_a, double sd_a, size_t n_a,
                               double mean_b, double sd_b, size_t n_b);

// (mean a - mean b) / pooled SD, pooled with n - 1 weights. Pooled SD 0: 0 if
// the means are equal, else +-inf. Needs n >= 1 each.
double cohens_d(const std::vector<double>& a, const std::vector<double>& b);
double cohens_d_from_summary(double mean_a, double sd_a, size_t n_a,
                             double mean_b, double sd_b, size_t n_b);

// 100 * (baseline - value) / baseline: how much lower value is, in percent.
double improvement_percent(double baseline, double value);

// The p-th percentile, p in [0, 100], interpolating linearly between order
// statistics at rank p / 100 * (n - 1) (numpy's default, R's type 7).
double percentile(std::vector<double> x, double p);

}  // namespace lmsim::stats
