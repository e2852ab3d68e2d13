#include "sim/experiment/oscillation.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lmsim::experiment {

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::TooFew: return "too few cycles";
    case Verdict::Irregular: return "irregular";
    case Verdict::Decaying: return "decaying";
    case Verdict::Sustained: return "sustained";
    case Verdict::Growing: return "growing";
  }
  return "?";
}

Oscillation analyze_oscillation(const std::vector<double>& t, const std::vector<double>& e,
                                const OscillationCriteria& c) {
  Oscillation o;
  const size_t n = std::min(t.size(), e.size());
  if (n < 3) return o;
  const double mean = std::accumulate(e.begin(), e.begin() + static_cast<long>(n), 0.0) / n;
  // Upward crossings: the last time x was <= 0 before it rose above +h, coming from below -h.
  std::vector<size_t> ups;
  int side = 0;  // -1 below -h, +1 above +h
  size_t last_nonpositive = 0;
  for (size_t i = 0; i < n; ++i) {
    const double x = e[i] - mean;
    if (x <= 0) last_nonpositive = i;
    if (x < -c.hysteresis_cm) {
      side = -1;
    } else if (x > c.hysteresis_cm) {
      if (side == -1) ups.push_back(last_nonpositive);
      side = 1;
    }
  }
  if (ups.size() < 2) return o;
  std::vector<double> periods, amplitudes;
  for (size_t k = 0; k + 1 < ups.size(); ++k) {
    periods.push_back(t[ups[k + 1]] - t[ups[k]]);
    const auto [lo, hi] = std::minmax_element(e.begin() + static_cast<long>(ups[k]),
                                              e.begin() + static_cast<long>(ups[k + 1]) + 1);
    amplitudes.push_back((*hi - *lo) / 2);
  }
  o.cycles = static_cast<int>(periods.size());
  o.period_s = std::accumulate(periods.begin(), periods.end(), 0.0) / periods.size();
  double var = 0;
  for (double p : periods) var += (p - o.period_s) * (p - o.period_s);
  o.period_cv = periods.size() > 1 ? std::sqrt(var / (periods.size() - 1)) / o.period_s : 0;
  o.amplitude_cm = std::accumulate(amplitudes.begin(), amplitudes.end(), 0.0) / amplitudes.size();
  const size_t third = std::max<size_t>(1, amplitudes.size() / 3);
  const double first = std::accumulate(amplitudes.begin(), amplitudes.begin() + static_cast<long>(third), 0.0) / third;
  const double last = std::accumulate(amplitudes.end() - static_cast<long>(third), amplitudes.end(), 0.0) / third;
  o.trend = first > 0 ? last / first : 0;
  if (o.cycles < c.min_cycles || o.amplitude_cm < c.min_amplitude_cm) o.verdict = Verdict::TooFew;
  else if (o.trend < c.min_trend) o.verdict = Verdict::Decaying;
  else if (o.trend > c.max_trend) o.verdict = Verdict::Growing;
  else if (o.period_cv > c.max_period_cv) o.verdict = Verdict::Irregular;
  else o.verdict = Verdict::Sustained;
  return o;
}

}  // namespace lmsim::experiment
