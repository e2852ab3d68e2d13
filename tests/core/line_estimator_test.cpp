#include "core/line_estimator.h"

#include <gtest/gtest.h>

namespace {

const lm::Calibration& cal() {
  static const lm::Calibration c{{100, 900, 500}, {100, 900, 500}};
  return c;
}

// Paper: S = 1 when V > V_th, e = (S_L - S_R)/2; both white = lost.
TEST(LineEstimator, BinaryTruthTable) {
  struct Case { uint16_t l, r; int16_t e; bool seen; };
  const Case cases[] = {
      {100, 100, 0, false},   // both white
      {900, 100, 500, true},  // left on black: line to the left, e = +0.5
      {100, 900, -500, true},
      {900, 900, 0, true},    // both black
      {500, 100, 0, false},   // exactly at threshold is not black (V > V_th)
      {501, 100, 500, true},
  };
  lm::LineEstimator est;
  est.configure(lm::LineMode::Binary, cal());
  for (const auto& c : cases) {
    const lm::LineReading r = est.update(c.l, c.r);
    EXPECT_EQ(r.error_permille, c.e) << c.l << "," << c.r;
    EXPECT_EQ(r.seen, c.seen) << c.l << "," << c.r;
  }
}

TEST(LineEstimator, BlacknessMapsWhiteToZeroBlackToThousand) {
  const lm::SensorCal s{100, 900, 500};
  struct Case { uint16_t adc, permille; };
  const Case cases[] = {{0, 0}, {100, 0}, {500, 500}, {300, 250}, {900, 1000}, {1023, 1000}};
  for (const auto& c : cases) EXPECT_EQ(lm::blackness_permille(c.adc, s), c.permille) << c.adc;
  // Unusable calibration (black <= white) falls back to the threshold.
  EXPECT_EQ(lm::blackness_permille(600, lm::SensorCal{500, 500, 500}), 1000);
  EXPECT_EQ(lm::blackness_permille(400, lm::SensorCal{500, 500, 500}), 0);
}

TEST(LineEstimator, WeightedErrorIsHalfTheDifference) {
  struct Case { uint16_t l, r; int16_t e; };
  const Case cases[] = {{500, 100, 250}, {900, 100, 500}, {100, 340, -150}, {900, 900, 0}, {600, 500, 62}};
  for (const auto& c : cases) {
    lm::LineEstimator est;  // fresh: no history
    est.configure(lm::LineMode::Weighted, cal());
    est.reset();
    const lm::LineReading r = est.update(c.l, c.r);
    EXPECT_EQ(r.error_permille, c.e);
    EXPECT_TRUE(r.seen);
  }
}

// Placed on the line, the robot sees white on both sides: between, for up to
// kMaxBetweenSamples; a line that never shows up after that is lost.
TEST(LineEstimator, WeightedStartsBetweenThenTimesOut) {
  lm::LineEstimator est;
  est.configure(lm::LineMode::Weighted, cal());
  est.reset();
  for (int i = 0; i < lm::LineEstimator::kMaxBetweenSamples; ++i) {
    const lm::LineReading r = est.update(100, 100);
    ASSERT_TRUE(r.seen) << i;
    ASSERT_EQ(r.error_permille, 0);
  }
  const lm::LineReading r = est.update(100, 100);
  EXPECT_FALSE(r.seen);
  EXPECT_EQ(r.error_permille, 0);
  EXPECT_TRUE(est.update(340, 100).seen);  // touched again: tracking
}

TEST(LineEstimator, ForgetMeansLostUntilSeen) {
  lm::LineEstimator est;
  est.configure(lm::LineMode::Weighted, cal());
  est.reset();
  est.forget();
  EXPECT_FALSE(est.update(100, 100).seen);
}

// The straddling case: centred on a 2 cm line with 3 cm spacing reads white on
// both sides and must count as seen, not lost.
TEST(LineEstimator, WeightedCentredBetweenSensorsIsSeen) {
  lm::LineEstimator est;
  est.configure(lm::LineMode::Weighted, cal());
  est.update(340, 100);  // line touching the left sensor's inner edge (c = 300)
  for (int i = 0; i < lm::LineEstimator::kMaxBetweenSamples; ++i) {
    const lm::LineReading r = est.update(100, 100);
    ASSERT_TRUE(r.seen);
    ASSERT_EQ(r.error_permille, 0);
  }
}

// After a sensor was mostly over the line, both-white means it slipped outside:
// lost, holding full error toward that side.
// The weighted estimator's reading of events, step by step (cal: white 100,
// black 900, so adc 500 = half black, 900 = all black).
TEST(LineEstimator, WeightedFollowsWhereTheLineCameFrom) {
  struct Step { uint16_t l, r; bool seen; int16_t e; const char* why; };
  const Step steps[] = {
      {500, 100, true, 250, "from the gap onto the left sensor: as read"},
      {900, 100, true, 500, "past its middle"},
      {400, 100, true, 500, "an edge again, sliding outward: hold full scale"},
      {100, 100, false, 1000, "gone outside the left sensor: lost, turn harder"},
      {100, 100, false, 1000, "still lost"},
      {400, 100, true, 500, "back from outside: full scale until past the middle"},
      {900, 100, true, 500, "the middle"},
      {500, 100, true, 250, "falling on the inner edge: as read"},
      {100, 100, true, 0, "into the gap: between"},
      {100, 500, true, -250, "onto the right sensor from the gap"},
      {100, 900, true, -500, "past its middle"},
      {100, 100, false, -1000, "lost right"},
      {500, 100, true, 250, "seen on the other side: it swept across the gap, as read"},
  };
  lm::LineEstimator est;
  est.configure(lm::LineMode::Weighted, cal());
  est.reset();
  for (const auto& st : steps) {
    const lm::LineReading r = est.update(st.l, st.r);
    EXPECT_EQ(r.seen, st.seen) << st.why;
    EXPECT_EQ(r.error_permille, st.e) << st.why;
  }
}

TEST(LineEstimator, ResetForgetsTheSide) {
  lm::LineEstimator est;
  est.configure(lm::LineMode::Weighted, cal());
  est.update(500, 100);
  est.update(900, 100);
  est.update(100, 100);  // lost to the left
  est.reset();
  const lm::LineReading r = est.update(100, 100);
  EXPECT_TRUE(r.seen);
  EXPECT_EQ(r.error_permille, 0);
}

}  // namespace
