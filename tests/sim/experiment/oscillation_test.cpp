#include "sim/experiment/oscillation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace lmsim::experiment;

constexpr double kPi = 3.14159265358979323846;

// amplitude(t) * sin(2 pi t / period) + offset + noise, sampled at 240 Hz for duration_s.
struct Trace {
  std::vector<double> t, e;
};
Trace wave(double period_s, double amp0, double amp1, double duration_s, double noise = 0, double offset = 0) {
  Trace tr;
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, noise > 0 ? noise : 1);
  for (double t = 0; t < duration_s; t += 1.0 / 240) {
    const double a = amp0 + (amp1 - amp0) * t / duration_s;
    tr.t.push_back(t);
    tr.e.push_back(a * std::sin(2 * kPi * t / period_s) + offset + (noise > 0 ? n(rng) : 0));
  }
  return tr;
}

TEST(ExperimentOscillation, VerdictsTable) {
  struct Case {
    const char* what;
    Trace trace;
    Verdict verdict;
  };
  const Case cases[] = {
      {"steady 0.5 s, 1 cm", wave(0.5, 1, 1, 10), Verdict::Sustained},
      {"steady with noise and an offset", wave(0.7, 0.8, 0.8, 12, 0.05, 0.4), Verdict::Sustained},
      {"decaying to a tenth", wave(0.5, 2, 0.2, 10), Verdict::Decaying},
      {"growing fourfold", wave(0.5, 0.5, 2, 10), Verdict::Growing},
      {"three cycles only", wave(1.0, 1, 1, 3.2), Verdict::TooFew},
      {"noise alone", wave(1.0, 0, 0, 10, 0.05), Verdict::TooFew},
      {"too small to be more than noise", wave(0.5, 0.1, 0.1, 10), Verdict::TooFew},
  };
  for (const Case& c : cases) {
    const Oscillation o = analyze_oscillation(c.trace.t, c.trace.e);
    EXPECT_EQ(o.verdict, c.verdict) << c.what << ": " << verdict_name(o.verdict) << " trend " << o.trend;
  }
}

TEST(ExperimentOscillation, MeasuresPeriodAndAmplitude) {
  const Trace tr = wave(0.4, 1.5, 1.5, 8);
  const Oscillation o = analyze_oscillation(tr.t, tr.e);
  EXPECT_EQ(o.verdict, Verdict::Sustained);
  EXPECT_NEAR(o.period_s, 0.4, 0.005);
  EXPECT_NEAR(o.amplitude_cm, 1.5, 0.01);
  EXPECT_LT(o.period_cv, 0.02);
  EXPECT_GE(o.cycles, 18);
  EXPECT_NEAR(o.trend, 1.0, 0.02);
}

TEST(ExperimentOscillation, IrregularPeriodsAreNotSustained) {
  // Cycles alternating between 0.3 s and 1.2 s.
  Trace tr;
  double t = 0;
  for (int k = 0; k < 12; ++k) {
    const double p = k % 2 ? 1.2 : 0.3;
    for (double u = 0; u < p; u += 1.0 / 240) {
      tr.t.push_back(t + u);
      tr.e.push_back(std::sin(2 * kPi * u / p));
    }
    t += p;
  }
  const Oscillation o = analyze_oscillation(tr.t, tr.e);
  EXPECT_EQ(o.verdict, Verdict::Irregular) << o.period_cv;
}

TEST(ExperimentOscillation, EmptyAndShortTraces) {
  EXPECT_EQ(analyze_oscillation({}, {}).verdict, Verdict::TooFew);
  EXPECT_EQ(analyze_oscillation({0, 1}, {0, 1}).verdict, Verdict::TooFew);
}

}  // namespace
