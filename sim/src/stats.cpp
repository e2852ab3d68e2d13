#include "sim/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace lmsim::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEpsilon = 1e-15;   // continued-fraction stopping step
constexpr double kTiny = 1e-300;     // Lentz: stands in for a zero denominator
// Convergence takes O(sqrt(max(a, b))) steps (NR 6.4); t with df = 1e9 needs
// a few thousand, so this bound only stops a runaway.
constexpr int kMaxIterations = 1000000;

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("lmsim::stats: ") + what);
}

// The continued fraction for I_x(a, b), evaluated by the modified Lentz method
// (Numerical Recipes, betacf): pairs of even and odd terms d_2m, d_2m+1.
double beta_continued_fraction(double a, double b, double x) {
  const double qab = a + b;
  const double qap = a + 1;
  const double qam = a - 1;
  double c = 1;
  double d = 1 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1 / d;
  double h = d;
  for (int m = 1; m <= kMaxIterations; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));  // even step
    d = 1 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));  // odd step
    d = 1 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1 / d;
    const double step = d * c;
    h *= step;
    if (std::fabs(step - 1) < kEpsilon) break;
  }
  return h;
}

// I_x(a, b) with y = 1 - x given separately: the t distribution knows both
// exactly, and 1 - x computed here would lose the digits of a tiny tail.
double incomplete_beta(double a, double b, double x, double y) {
  if (x <= 0) return 0;
  if (y <= 0) return 1;
  const double front = std::exp(log_gamma(a + b) - log_gamma(a) - log_gamma(b) +
                                a * std::log(x) + b * std::log(y));
  // The fraction converges fast below the mean of Beta(a, b); above it, use
  // I_x(a, b) = 1 - I_y(b, a). Either way the small result is the direct one.
  if (x < (a + 1) / (a + b + 2)) return front * beta_continued_fraction(a, b, x) / a;
  return 1 - front * beta_continued_fraction(b, a, y) / b;
}

// P(T <= t) for t <= 0, computed directly so that tiny tails keep their digits.
double lower_tail(double t, double df) {
  if (std::isinf(df)) return 0.5 * std::erfc(-t / std::sqrt(2.0));
  const double t2 = t * t;
  if (std::isinf(t2)) return 0;  // below 1e-154 for any df >= 1; treated as 0
  return 0.5 * incomplete_beta(df / 2, 0.5, df / (df + t2), t2 / (df + t2));
}

}  // namespace

Summary summarize(const std::vector<double>& x) {
  Summary s;
  if (x.empty()) return s;
  s.n = x.size();
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  s.min = *lo;
  s.max = *hi;
  const double n = static_cast<double>(s.n);
  double sum = 0, sum_sq = 0;
  for (double v : x) {
    sum += v;
    sum_sq += v * v;
  }
  s.rmse_about_zero = std::sqrt(sum_sq / n);
  if (s.min == s.max) {  // constant: exact mean, SD exactly 0 (not 1e-17 of roundoff)
    s.mean = s.min;
  } else {
    s.mean = sum / n;
    double ss = 0;  // two-pass: no cancellation as in sum_sq - n * mean^2
    for (double v : x) ss += (v - s.mean) * (v - s.mean);
    s.stddev = std::sqrt(ss / (n - 1));
  }
  double half = 0;
  if (s.n >= 2) half = student_t_quantile(0.975, n - 1) * s.stddev / std::sqrt(n);
  s.ci95_low = s.mean - half;
  s.ci95_high = s.mean + half;
  return s;
}

double log_gamma(double x) { return std::lgamma(x); }

double regularized_incomplete_beta(double a, double b, double x) {
  require(a > 0 && b > 0, "incomplete beta needs a, b > 0");
  require(x >= 0 && x <= 1, "incomplete beta needs x in [0, 1]");
  return incomplete_beta(a, b, x, 1 - x);
}

double student_t_cdf(double t, double df) {
  require(df > 0, "t distribution needs df > 0");
  require(!std::isnan(t), "t is NaN");
  return t <= 0 ? lower_tail(t, df) : 1 - lower_tail(-t, df);
}

double student_t_quantile(double p, double df) {
  require(df > 0, "t distribution needs df > 0");
  require(p >= 0 && p <= 1, "quantile needs p in [0, 1]");
  if (p == 0) return -kInf;
  if (p == 1) return kInf;
  if (p == 0.5) return 0;
  // Search t >= 0 with P(T <= -t) = tail; 1 - p is exact for p >= 0.5.
  const double tail = p < 0.5 ? p : 1 - p;
  double lo = 0, hi = 1;
  while (lower_tail(-hi, df) > tail) {  // double until bracketed
    lo = hi;
    hi *= 2;
    if (std::isinf(hi)) return p < 0.5 ? -kInf : kInf;
  }
  // Bisection: the tail is monotone, so this cannot diverge; ~55 halvings.
  for (int i = 0; i < 200 && hi - lo > 4 * std::numeric_limits<double>::epsilon() * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (lower_tail(-mid, df) > tail ? lo : hi) = mid;
  }
  const double t = 0.5 * (lo + hi);
  return p < 0.5 ? -t : t;
}

WelchResult welch_from_summary(double mean_a, double sd_a, size_t n_a,
                               double mean_b, double sd_b, size_t n_b) {
  require(n_a >= 1 && n_b >= 1, "Welch test needs at least one value per sample");
  require(sd_a >= 0 && sd_b >= 0, "Welch test needs SD >= 0");
  require((sd_a == 0 || n_a >= 2) && (sd_b == 0 || n_b >= 2), "an SD > 0 needs n >= 2");
  const double na = static_cast<double>(n_a), nb = static_cast<double>(n_b);
  const double va_n = sd_a * sd_a / na, vb_n = sd_b * sd_b / nb;  // squared standard errors
  const double se2 = va_n + vb_n;
  WelchResult r;
  r.mean_diff = mean_a - mean_b;
  if (se2 == 0) {  // no spread at all: the sign of the difference decides
    r.t = r.mean_diff > 0 ? kInf : r.mean_diff < 0 ? -kInf : 0;
    r.df = na + nb - 2;
    r.p_one_tailed = r.t > 0 ? 0 : r.t < 0 ? 1 : 0.5;
    r.p_two_tailed = r.t == 0 ? 1 : 0;
    return r;
  }
  r.t = r.mean_diff / std::sqrt(se2);
  // Satterthwaite; a sample without spread adds nothing (and may have n = 1).
  const double term_a = va_n == 0 ? 0 : va_n * va_n / (na - 1);
  const double term_b = vb_n == 0 ? 0 : vb_n * vb_n / (nb - 1);
  r.df = se2 * se2 / (term_a + term_b);
  r.p_one_tailed = student_t_cdf(-r.t, r.df);  // P(T >= t), without 1 - cdf
  r.p_two_tailed = 2 * student_t_cdf(-std::fabs(r.t), r.df);
  return r;
}

WelchResult welch_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  const Summary sa = summarize(a), sb = summarize(b);
  return welch_from_summary(sa.mean, sa.stddev, sa.n, sb.mean, sb.stddev, sb.n);
}

double cohens_d_from_summary(double mean_a, double sd_a, size_t n_a,
                             double mean_b, double sd_b, size_t n_b) {
  require(n_a >= 1 && n_b >= 1, "Cohen's d needs at least one value per sample");
  require(sd_a >= 0 && sd_b >= 0, "Cohen's d needs SD >= 0");
  const double dof = static_cast<double>(n_a) + static_cast<double>(n_b) - 2;
  const double pooled_var =
      dof > 0 ? ((n_a - 1.0) * sd_a * sd_a + (n_b - 1.0) * sd_b * sd_b) / dof : 0;
  const double diff = mean_a - mean_b;
  if (pooled_var == 0) return diff == 0 ? 0 : std::copysign(kInf, diff);
  return diff / std::sqrt(pooled_var);
}

double cohens_d(const std::vector<double>& a, const std::vector<double>& b) {
  const Summary sa = summarize(a), sb = summarize(b);
  return cohens_d_from_summary(sa.mean, sa.stddev, sa.n, sb.mean, sb.stddev, sb.n);
}

double improvement_percent(double baseline, double value) {
  require(baseline != 0, "improvement needs a non-zero baseline");
  return 100 * (baseline - value) / baseline;
}

double percentile(std::vector<double> x, double p) {
  require(!x.empty(), "percentile of an empty sample");
  require(p >= 0 && p <= 100, "percentile needs p in [0, 100]");
  std::sort(x.begin(), x.end());
  const double rank = p / 100 * static_cast<double>(x.size() - 1);
  const size_t below = static_cast<size_t>(rank);
  if (below + 1 >= x.size()) return x.back();
  const double frac = rank - static_cast<double>(below);
  return x[below] + frac * (x[below + 1] - x[below]);
}

}  // namespace lmsim::stats
