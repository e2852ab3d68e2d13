#include "core/calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

// Fills 50 samples per surface; each surface cycles through its list.
lm::Calibrator filled(const std::vector<uint16_t>& white_l, const std::vector<uint16_t>& black_l,
                      const std::vector<uint16_t>& white_r, const std::vector<uint16_t>& black_r,
                      int n = 50) {
  lm::Calibrator c;
  for (int i = 0; i < n; ++i) {
    c.add_white(white_l[i % white_l.size()], white_r[i % white_r.size()]);
    c.add_black(black_l[i % black_l.size()], black_r[i % black_r.size()]);
  }
  return c;
}

TEST(Calibration, MidpointThresholdFromMeans) {
  struct Case { uint16_t white, black, threshold; };
  const Case cases[] = {{150, 800, 475}, {100, 900, 500}, {6, 1017, 511}, {300, 401, 350}};
  for (const auto& c : cases) {
    lm::Calibrator cal = filled({c.white}, {c.black}, {c.white}, {c.black});
    lm::Calibration out{};
    ASSERT_EQ(cal.verify(lm::CalLimits{}, &out).status, lm::CalStatus::Ok);
    EXPECT_EQ(out.left.white, c.white);
    EXPECT_EQ(out.left.black, c.black);
    EXPECT_EQ(lm::threshold(out.left), c.threshold);
    EXPECT_EQ(lm::threshold(out.right), c.threshold);
  }
}

TEST(Calibration, MeanIsRounded) {
  lm::SurfaceAccumulator a;
  a.add(100);
  a.add(101);
  EXPECT_EQ(a.mean(), 101);  // 100.5 rounds up
  a.add(100);
  EXPECT_EQ(a.mean(), 100);  // 100.33
}

// sigma < 8 LSB passes, sigma >= 8 fails: alternating +-s around a mean has sigma = s.
TEST(Calibration, SigmaBoundaryAtEightLsb) {
  struct Case { uint16_t spread; lm::CalStatus expected; };
  const Case cases[] = {{0, lm::CalStatus::Ok}, {7, lm::CalStatus::Ok}, {8, lm::CalStatus::Noisy},
                        {20, lm::CalStatus::Noisy}};
  for (const auto& c : cases) {
    const uint16_t m = 150;
    lm::Calibrator cal = filled({static_cast<uint16_t>(m - c.spread), static_cast<uint16_t>(m + c.spread)},
                                {800}, {150}, {800});
    lm::Calibration out{};
    const lm::CalCheck check = cal.verify(lm::CalLimits{}, &out);
    EXPECT_EQ(check.status, c.expected) << "spread " << c.spread;
    if (c.expected == lm::CalStatus::Noisy) {
      EXPECT_EQ(check.sensor, 0);
      EXPECT_EQ(check.surface, lm::Surface::White);
    }
  }
}

TEST(Calibration, SigmaMatchesDoubleComputation) {
  lm::SurfaceAccumulator a;
  std::vector<uint16_t> v;
  for (int i = 0; i < 50; ++i) v.push_back(static_cast<uint16_t>(500 + (i * 37) % 23));
  double sum = 0, sum2 = 0;
  for (uint16_t x : v) { a.add(x); sum += x; sum2 += double(x) * x; }
  const double mean = sum / v.size();
  const double sigma = std::sqrt(sum2 / v.size() - mean * mean);
  EXPECT_NEAR(a.sigma_x10() / 10.0, sigma, 0.11);
  EXPECT_EQ(a.mean(), static_cast<uint16_t>(std::lround(mean)));
}

TEST(Calibration, DistinctReasons) {
  lm::Calibration out{};
  // Too few samples on black, right sensor.
  {
    lm::Calibrator cal = filled({150}, {800}, {150}, {800}, 49);
    const auto check = cal.verify(lm::CalLimits{}, &out);
    EXPECT_EQ(check.status, lm::CalStatus::TooFewSamples);
  }
  // Noisy black on the right sensor.
  {
    lm::Calibrator cal = filled({150}, {800}, {150}, {770, 830});
    const auto check = cal.verify(lm::CalLimits{}, &out);
    EXPECT_EQ(check.status, lm::CalStatus::Noisy);
    EXPECT_EQ(check.sensor, 1);
    EXPECT_EQ(check.surface, lm::Surface::Black);
  }
  // Low contrast: both surfaces read nearly the same.
  {
    lm::Calibrator cal = filled({400}, {480}, {150}, {800});
    const auto check = cal.verify(lm::CalLimits{}, &out);
    EXPECT_EQ(check.status, lm::CalStatus::LowContrast);
    EXPECT_EQ(check.sensor, 0);
  }
  // Inverted: black reads lower than white.
  {
    lm::Calibrator cal = filled({150}, {800}, {800}, {150});
    const auto check = cal.verify(lm::CalLimits{}, &out);
    EXPECT_EQ(check.status, lm::CalStatus::Inverted);
    EXPECT_EQ(check.sensor, 1);
  }
}

TEST(Calibration, FailedVerificationLeavesOutputUntouched) {
  lm::Calibration out = lm::default_calibration();
  lm::Calibrator cal = filled({800}, {150}, {800}, {150});
  EXPECT_NE(cal.verify(lm::CalLimits{}, &out).status, lm::CalStatus::Ok);
  EXPECT_EQ(out.left.white, lm::default_calibration().left.white);
  EXPECT_EQ(out.left.black, lm::default_calibration().left.black);
}

TEST(Calibration, AccumulatorCapsAtMaxSamples) {
  lm::SurfaceAccumulator a;
  for (int i = 0; i < 100; ++i) a.add(1023);
  EXPECT_EQ(a.count(), lm::SurfaceAccumulator::kMaxSamples);
  EXPECT_EQ(a.mean(), 1023);
  // Worst case spread at the cap does not overflow: half 0, half 1023.
  lm::SurfaceAccumulator b;
  for (int i = 0; i < 64; ++i) b.add(i % 2 ? 1023 : 0);
  EXPECT_NEAR(b.sigma_x10() / 10.0, 511.5, 0.2);
  EXPECT_GE(b.sigma_x10(), 80);
}

// The noise limit is exact at its edge: two levels 16 apart have sigma 8.0
// exactly (refused, "sigma < 8" is required), 15 apart 7.5 (accepted).
TEST(Calibration, NoiseLimitIsExactAtTheEdge) {
  for (const int step : {16, 15}) {
    lm::Calibrator cal;
    for (int i = 0; i < 50; ++i) {
      const uint16_t w = static_cast<uint16_t>(150 + (i % 2) * step);
      cal.add_white(w, w);
      cal.add_black(800, 800);
    }
    lm::Calibration out = lm::default_calibration();
    const lm::CalCheck c = cal.verify(lm::CalLimits{}, &out);
    EXPECT_EQ(c.status, step == 16 ? lm::CalStatus::Noisy : lm::CalStatus::Ok) << step;
  }
}

TEST(Calibration, StatusNames) {
  struct Case { lm::CalStatus s; const char* name; };
  const Case cases[] = {{lm::CalStatus::Ok, "ok"},
                        {lm::CalStatus::TooFewSamples, "too-few-samples"},
                        {lm::CalStatus::Noisy, "noisy"},
                        {lm::CalStatus::LowContrast, "low-contrast"},
                        {lm::CalStatus::Inverted, "inverted"},
                        {lm::CalStatus::NoSignal, "no-signal"}};
  for (const auto& c : cases) EXPECT_STREQ(lm::cal_status_name(c.s), c.name);
}

// V_th = (white + black) / 2, rounded down; no threshold is stored.
TEST(Calibration, ThresholdIsTheMidpoint) {
  struct Case { uint16_t white, black, threshold; };
  const Case cases[] = {{150, 800, 475}, {0, 1023, 511}, {100, 101, 100}, {1023, 1023, 1023}};
  for (const auto& c : cases) EXPECT_EQ(lm::threshold(lm::SensorCal{c.white, c.black}), c.threshold);
  static_assert(lm::threshold(lm::SensorCal{100, 900}) == 500, "constexpr");
  EXPECT_EQ(lm::threshold(lm::default_calibration().left), 475);
}

// No working module gives a mean within 5 LSB of either rail.
TEST(Calibration, AtRailTable) {
  struct Case { uint16_t mean; bool rail; };
  const Case cases[] = {{0, true}, {5, true}, {6, false}, {512, false}, {1017, false}, {1018, true}, {1023, true}};
  for (const auto& c : cases) EXPECT_EQ(lm::at_rail(c.mean), c.rail) << c.mean;
}

// A mean at a rail on any surface is NoSignal, named by sensor and surface,
// and it is checked before noise and contrast.
TEST(Calibration, NoSignalNamesSensorAndSurface) {
  struct Case { uint16_t wl, bl, wr, br; uint8_t sensor; lm::Surface surface; };
  const Case cases[] = {
      {1023, 1023, 150, 800, 0, lm::Surface::White},  // dead LED / open pull-up: the 5 V rail
      {150, 1020, 150, 800, 0, lm::Surface::Black},
      {150, 800, 0, 800, 1, lm::Surface::White},      // a signal wire pulled out, floating low
      {150, 800, 150, 3, 1, lm::Surface::Black},      // also inverted: NoSignal wins
  };
  for (const auto& c : cases) {
    lm::Calibrator cal = filled({c.wl}, {c.bl}, {c.wr}, {c.br});
    lm::Calibration out = lm::default_calibration();
    const lm::CalCheck check = cal.verify(lm::CalLimits{}, &out);
    EXPECT_EQ(check.status, lm::CalStatus::NoSignal) << c.wl << "," << c.bl << "," << c.wr << "," << c.br;
    EXPECT_EQ(check.sensor, c.sensor);
    EXPECT_EQ(check.surface, c.surface);
    EXPECT_EQ(out.left.white, 150);  // untouched
  }
  // Noisy around a rail mean is still NoSignal: the rail check comes first.
  // 46 samples at 0 and 4 at 33: mean 2.64 (rail), sigma 8.9 (noisy).
  std::vector<uint16_t> floating(11, 0);
  floating.push_back(33);
  lm::Calibrator noisy = filled(floating, {800}, {150}, {800});
  ASSERT_GE(noisy.white(0).sigma_x10(), 80);
  lm::Calibration out{};
  EXPECT_EQ(noisy.verify(lm::CalLimits{}, &out).status, lm::CalStatus::NoSignal);
}

// add(sensor, surface, sample) feeds one accumulator, as add_white/add_black feed two.
TEST(Calibration, AddFeedsOneSensorAndSurface) {
  lm::Calibrator c;
  c.add(0, lm::Surface::White, 100);
  c.add(0, lm::Surface::White, 102);
  c.add(1, lm::Surface::Black, 900);
  EXPECT_EQ(c.white(0).count(), 2);
  EXPECT_EQ(c.white(0).mean(), 101);
  EXPECT_EQ(c.white(1).count(), 0);
  EXPECT_EQ(c.black(0).count(), 0);
  EXPECT_EQ(c.black(1).count(), 1);
  EXPECT_EQ(c.black(1).mean(), 900);
  EXPECT_EQ(c.white_count(), 2);  // the left sensor's counts
  EXPECT_EQ(c.black_count(), 0);
  // Per-sensor samples reach verify exactly as paired ones do.
  lm::Calibrator single, paired;
  for (int i = 0; i < 50; ++i) {
    for (uint8_t s = 0; s < 2; ++s) {
      single.add(s, lm::Surface::White, static_cast<uint16_t>(150 + s + i % 3));
      single.add(s, lm::Surface::Black, static_cast<uint16_t>(800 - s - i % 2));
    }
    paired.add_white(static_cast<uint16_t>(150 + i % 3), static_cast<uint16_t>(151 + i % 3));
    paired.add_black(static_cast<uint16_t>(800 - i % 2), static_cast<uint16_t>(799 - i % 2));
  }
  lm::Calibration a{}, b{};
  ASSERT_EQ(single.verify(lm::CalLimits{}, &a).status, lm::CalStatus::Ok);
  ASSERT_EQ(paired.verify(lm::CalLimits{}, &b).status, lm::CalStatus::Ok);
  EXPECT_EQ(a.left.white, b.left.white);
  EXPECT_EQ(a.right.white, b.right.white);
  EXPECT_EQ(a.left.black, b.left.black);
  EXPECT_EQ(a.right.black, b.right.black);
}

TEST(Calibration, ResetBlackKeepsWhite) {
  lm::Calibrator c = filled({150}, {800}, {150}, {800});
  c.reset_black();
  EXPECT_EQ(c.white_count(), 50);
  EXPECT_EQ(c.black_count(), 0);
  EXPECT_EQ(c.black(1).count(), 0);
  c.reset();
  EXPECT_EQ(c.white_count(), 0);
  EXPECT_EQ(c.white(1).count(), 0);
}

}  // namespace
