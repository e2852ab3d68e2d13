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
  const Case cases[] = {{150, 800, 475}, {100, 900, 500}, {0, 1023, 511}, {300, 401, 350}};
  for (const auto& c : cases) {
    lm::Calibrator cal = filled({c.white}, {c.black}, {c.white}, {c.black});
    lm::Calibration out{};
    ASSERT_EQ(cal.verify(lm::CalLimits{}, &out).status, lm::CalStatus::Ok);
    EXPECT_EQ(out.left.white, c.white);
    EXPECT_EQ(out.left.black, c.black);
    EXPECT_EQ(out.left.threshold, c.threshold);
    EXPECT_EQ(out.right.threshold, c.threshold);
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
  EXPECT_EQ(out.left.threshold, lm::default_calibration().left.threshold);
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
  EXPECT_STREQ(lm::cal_status_name(lm::CalStatus::Noisy), "noisy");
  EXPECT_STREQ(lm::cal_status_name(lm::CalStatus::Inverted), "inverted");
}

}  // namespace
