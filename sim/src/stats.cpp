#include "sim/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace lmsim::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
constexpr double kEpsilon = 1e-15;   // continued-fraction stopping step
constexpr double kTiny = 1e-300;     // Lentz: stands in for a zero denominator
// Convergence takes O(sqrt(max(a, b))) steps at worst (NR 6.4); the t
// distribution needs at most a few thousand, so this bound only stops a runaway.
constexpr int kMaxIterations = 100000;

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

// Stirling's series remainder: lgamma(x) = (x - 1/2) ln x - x + ln(2 pi) / 2 + this;
// the next term, 1 / (1188 x^9), is below 1e-20 for x >= 100.
double stirling_tail(double x) {
  const double r = 1 / (x * x);
  return (1.0 / 12 - r * (1.0 / 360 - r * (1.0 / 1260 - r / 1680))) / x;
}

// ln B(a, b). lgamma(big + small) - lgamma(big) cancels nearly every digit when big
// is huge (t with df = 1e8: lgamma ~ 8e8, one ulp 1e-7), so for big >= 100 that
// difference comes from Stirling's series, written so nothing large cancels.
double log_beta(double a, double b) {
  const double small = std::min(a, b), big = std::max(a, b);
  if (big < 100) return log_gamma(a) + log_gamma(b) - log_gamma(a + b);
  const double lgamma_ratio = (big - 0.5) * std::log1p(small / big) +
                              small * std::log(big + small) - small +
                              stirling_tail(big + small) - stirling_tail(big);
  return log_gamma(small) - lgamma_ratio;
}

// I_x(a, b) with y = 1 - x given separately: the t distribution knows both
// exactly, and 1 - x computed here would lose the digits of a tiny tail.
double incomplete_beta(double a, double b, double x, double y) {
  if (x <= 0) return 0;
  if (y <= 0) return 1;
  // ln x near 0 from log1p(-y): a * ln x must stay exact when a is huge.
  const double log_x = x > 0.5 ? std::log1p(-y) : std::log(x);
  const double log_y = y > 0.5 ? std::log1p(-x) : std::log(y);
  const double front = std::exp(a * log_x + b * log_y - log_beta(a, b));
  // The fraction converges fast below the mean of Beta(a, b); above it, use
  // I_x(a, b) = 1 - I_y(b, a). Either way the small result is the direct one.
  if (x < (a + 1) / (a + b + 2)) return front * beta_continued_fraction(a, b, x) / a;
  return 1 - front * beta_continued_fraction(b, a, y) / b;
}

// Above this df the continued fraction, with a = df / 2, loses digits to
// cancellation (1e-11 relative at 5e6, 1e-9 at 1e8, 1e-6 at 1e10), so
// lower_tail switches to Fisher's expansion about the normal, next term O(1 / df^3).
constexpr double kFisherDf = 1e7;

// P(T <= t) for t <= 0, computed directly so that tiny tails keep their digits.
double lower_tail(double t, double df) {
  const double t2 = t * t;
  if (df > kFisherDf) {  // and df = infinity: the normal itself
    if (std::isinf(t2)) return 0;  // far below the smallest double
    const double g1 = (t2 + 1) * t / 4;
    const double g2 = (((3 * t2 - 7) * t2 - 5) * t2 - 3) * t / 96;
    const double pdf = std::exp(-t2 / 2) / std::sqrt(2 * kPi);
    return 0.5 * std::erfc(-t / std::sqrt(2.0)) - pdf * (g1 / df + g2 / (df * df));
  }
  if (std::isinf(t2)) {
    // |t| > 1e154: x = df / t^2 may underflow, but the tail (~|t|^-df) need not.
    // The leading term I_x(a, b) = x^a / (a B(a, b)) is then exact to the last digit.
    const double a = df / 2;
    const double log_x = std::log(df) - 2 * std::log(std::fabs(t));
    return 0.5 * std::exp(a * log_x - log_beta(a, 0.5)) / a;
  }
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
