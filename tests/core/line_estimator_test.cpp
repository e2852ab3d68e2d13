#include "core/line_estimator.h"

#include <gtest/gtest.h>

namespace {

constexpr uint16_t kTickMs = 20;  // tuned: 50 Hz
constexpr int kBetweenTicks = lm::LineEstimator::kBetweenMs / kTickMs;  // 30
constexpr int kStartTicks = lm::LineEstimator::kStartMs / kTickMs;      // 15

const lm::Calibration& cal() {
  static const lm::Calibration c{{100, 900}, {100, 900}};  // threshold 500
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
  est.configure(lm::LineMode::Binary, cal(), 50);
  for (const auto& c : cases) {
    const lm::LineReading r = est.update(c.l, c.r);
    EXPECT_EQ(r.error_permille, c.e) << c.l << "," << c.r;
    EXPECT_EQ(r.seen, c.seen) << c.l << "," << c.r;
  }
}

TEST(LineEstimator, BlacknessMapsWhiteToZeroBlackToThousand) {
  const lm::SensorCal s{100, 900};
  struct Case { uint16_t adc, permille; };
  const Case cases[] = {{0, 0}, {100, 0}, {500, 500}, {300, 250}, {899, 998}, {900, 1000}, {1023, 1000}};
  for (const auto& c : cases) EXPECT_EQ(lm::blackness_permille(c.adc, s), c.permille) << c.adc;
  // Unusable calibration (black <= white) falls back to the threshold.
  EXPECT_EQ(lm::blackness_permille(600, lm::SensorCal{500, 500}), 1000);
  EXPECT_EQ(lm::blackness_permille(400, lm::SensorCal{500, 500}), 0);
  EXPECT_EQ(lm::blackness_permille(500, lm::SensorCal{600, 400}), 0);     // inverted: threshold 500
  EXPECT_EQ(lm::blackness_permille(501, lm::SensorCal{600, 400}), 1000);
}

// scale = 1000 * 256 / span, 16 bits; 0 (binary fallback) below a 4-count span.
TEST(LineEstimator, BlacknessScaleTable) {
  struct Case { uint16_t white, black, scale; };
  const Case cases[] = {{100, 900, 320}, {0, 1023, 250}, {100, 104, 64000}, {100, 103, 0},
                        {500, 500, 0},   {900, 100, 0},  {150, 800, 393}};
  for (const auto& c : cases)
    EXPECT_EQ(lm::blackness_scale(lm::SensorCal{c.white, c.black}), c.scale) << c.white << ".." << c.black;
}

// The 16-bit scale truncates: a reading is never above the exact ratio and at
// most span/256 + 1 permille below it (under 5 for any 10-bit span).
TEST(LineEstimator, BlacknessCloseToExact) {
  const lm::SensorCal cals[] = {{100, 900}, {0, 1023}, {150, 800}, {300, 307}, {40, 1000}};
  for (const auto& c : cals) {
    for (uint16_t adc = c.white; adc <= c.black; ++adc) {
      const double exact = 1000.0 * (adc - c.white) / (c.black - c.white);
      const uint16_t got = lm::blackness_permille(adc, c);
      ASSERT_LE(got, exact + 1e-9) << adc;  // truncated, never above
      ASSERT_GE(got, exact - ((c.black - c.white) / 256.0 + 1.0)) << adc;
    }
  }
}

TEST(LineEstimator, WeightedErrorIsHalfTheDifference) {
  struct Case { uint16_t l, r; int16_t e; };
  const Case cases[] = {{500, 100, 250}, {900, 100, 500}, {100, 340, -150}, {900, 900, 0}, {600, 500, 62}};
  for (const auto& c : cases) {
    lm::LineEstimator est;  // fresh: no history
    est.configure(lm::LineMode::Weighted, cal(), kTickMs);
    est.reset();
    const lm::LineReading r = est.update(c.l, c.r);
    EXPECT_EQ(r.error_permille, c.e);
    EXPECT_TRUE(r.seen);
  }
}

// Placed on the line, the robot sees white on both sides: between, for
// kStartMs; a line that no sensor touches by then is lost (a robot put down
// away from the line does not drive on blind). In ticks of the configured period.
TEST(LineEstimator, WeightedStartsBetweenThenTimesOutAfterStartMs) {
  struct Case { uint16_t tick_ms; int ticks; };
  const Case cases[] = {{10, 30}, {20, 15}, {50, 6}, {100, 3}, {300, 1}, {1000, 1}};
  for (const auto& c : cases) {
    lm::LineEstimator est;
    est.configure(lm::LineMode::Weighted, cal(), c.tick_ms);
    est.reset();
    for (int i = 0; i < c.ticks; ++i) {
      const lm::LineReading r = est.update(100, 100);
      ASSERT_TRUE(r.seen) << c.tick_ms << " ms, tick " << i;
      ASSERT_EQ(r.error_permille, 0);
    }
    const lm::LineReading r = est.update(100, 100);
    EXPECT_FALSE(r.seen) << c.tick_ms << " ms";
    EXPECT_EQ(r.error_permille, 0);  // never seen on either side
    EXPECT_TRUE(est.update(340, 100).seen);  // touched again: tracking
  }
}

// Once a sensor has seen the line, both-white counts as between for kBetweenMs.
TEST(LineEstimator, WeightedBetweenLastsBetweenMsOnceSeen) {
  struct Case { uint16_t tick_ms; int ticks; };
  const Case cases[] = {{10, 60}, {20, 30}, {50, 12}, {100, 6}, {1000, 1}};
  for (const auto& c : cases) {
    lm::LineEstimator est;
    est.configure(lm::LineMode::Weighted, cal(), c.tick_ms);
    est.reset();
    est.update(340, 100);  // the left sensor's inner edge: confirmed
    for (int i = 0; i < c.ticks; ++i) ASSERT_TRUE(est.update(100, 100).seen) << c.tick_ms << " ms, tick " << i;
    EXPECT_FALSE(est.update(100, 100).seen) << c.tick_ms << " ms";
  }
}

// The between time grows as (255 / base_pwm)^2 up to kBetweenMaxMs: the
// robot drives the same distance at any speed before a guess expires, and a
// slow one on a well-trimmed straight keeps the line between its sensors for
// seconds.
TEST(LineEstimator, WeightedBetweenTimeScalesWithTheSpeed) {
  struct Case { uint8_t base_pwm; uint16_t tick_ms; int ticks; };
  const Case cases[] = {{255, 20, 30}, {200, 20, 48}, {150, 20, 86}, {100, 20, 100}, {60, 20, 100},
                        {0, 20, 100},  {150, 10, 173}, {255, 50, 12}, {100, 10, 200}};
  for (const auto& c : cases) {
    lm::LineEstimator est;
    est.configure(lm::LineMode::Weighted, cal(), c.tick_ms, c.base_pwm);
    est.reset();
    est.update(340, 100);  // confirmed
    for (int i = 0; i < c.ticks; ++i) ASSERT_TRUE(est.update(100, 100).seen) << int(c.base_pwm) << " " << i;
    EXPECT_FALSE(est.update(100, 100).seen) << int(c.base_pwm) << " at " << c.tick_ms << " ms";
  }
}

// A sensor grey with the line's edge (kNearPermille of the contrast or more,
// under kSeenPermille) says the line is still there: the between count starts
// again, so a robot running straight with the line between its sensors keeps
// it however long the straight; a floor white on both for kBetweenMs is lost.
TEST(LineEstimator, WeightedGreyEdgeKeepsTheLineBetween) {
  lm::LineEstimator est;
  est.configure(lm::LineMode::Weighted, cal(), kTickMs);
  est.reset();
  ASSERT_TRUE(est.update(340, 100).seen);  // confirmed (300 permille)
  // 100 + 80 = 100 permille of 800: grey enough; 100 + 79 is not.
  for (int k = 0; k < 10 * kBetweenTicks; ++k) {
    const lm::LineReading r = k % 2 ? est.update(180, 100) : est.update(100, 180);
    ASSERT_TRUE(r.seen) << k;
    ASSERT_EQ(r.error_permille, 0) << k;
  }
  for (int i = 0; i < kBetweenTicks; ++i) ASSERT_TRUE(est.update(179, 100).seen) << i;
  EXPECT_FALSE(est.update(100, 179).seen);
}

// A touch restarts the between count.
TEST(LineEstimator, WeightedTouchRestartsTheBetweenCount) {
  lm::LineEstimator est;
  est.configure(lm::LineMode::Weighted, cal(), kTickMs);
  est.reset();
  for (int k = 0; k < 5; ++k) {
    ASSERT_TRUE(est.update(340, 100).seen);
    for (int i = 0; i < kBetweenTicks; ++i) ASSERT_TRUE(est.update(100, 100).seen) << k << "," << i;
  }
  EXPECT_FALSE(est.update(100, 100).seen);
}

// configure() again (a new tick period) changes the limits.
TEST(LineEstimator, ReconfigureChangesTheLimits) {
  lm::LineEstimator est;
  est.configure(lm::LineMode::Weighted, cal(), 20);
  est.configure(lm::LineMode::Weighted, cal(), 100);
  est.reset();
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(est.update(100, 100).seen);
  EXPECT_FALSE(est.update(100, 100).seen);
  EXPECT_EQ(&est.calibration(), &cal());  // keeps a reference
}

TEST(LineEstimator, ForgetMeansLostUntilSeen) {
  lm::LineEstimator est;
  est.configure(lm::LineMode::Weighted, cal(), kTickMs);
  est.reset();
  est.forget();
  EXPECT_FALSE(est.update(100, 100).seen);
}

// The straddling case: centred on a 2 cm line with 3 cm spacing reads white on
// both sides and must count as seen, not lost.
TEST(LineEstimator, WeightedCentredBetweenSensorsIsSeen) {
  lm::LineEstimator est;
  est.configure(lm::LineMode::Weighted, cal(), kTickMs);
  est.update(340, 100);  // line touching the left sensor's inner edge (c = 300)
  for (int i = 0; i < kBetweenTicks; ++i) {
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
      {100, 100, true, 150, "into the gap: between, a little of the turn toward it kept (kBackPermille)"},
      {100, 100, true, 150, "still between"},
      {100, 500, true, -250, "onto the right sensor from the gap"},
      {100, 100, true, 0, "back into the gap from the gap side: between, straight"},
      {100, 500, true, -250, "onto the right sensor again"},
      {100, 900, true, -500, "past its middle"},
      {100, 100, false, -1000, "lost right"},
      {500, 100, true, 250, "seen on the other side: it swept across the gap, as read"},
  };
  lm::LineEstimator est;
  est.configure(lm::LineMode::Weighted, cal(), kTickMs);
  est.reset();
  for (const auto& st : steps) {
    const lm::LineReading r = est.update(st.l, st.r);
    EXPECT_EQ(r.seen, st.seen) << st.why;
    EXPECT_EQ(r.error_permille, st.e) << st.why;
  }
}

// A line back from outside that went inward is between for kBackMs at most:
// in a hairpin the line comes back under the outer sensor and leaves it again
// the way it came (the robot turning too slowly), which reads the same. Then
// it is lost on that side; from the gap it keeps the long kBetweenMs.
TEST(LineEstimator, WeightedBetweenAfterALineFromOutsideLastsBackMs) {
  constexpr int kBackTicks = lm::LineEstimator::kBackMs / kTickMs;  // 15
  for (const bool right : {false, true}) {
    lm::LineEstimator est;
    est.configure(lm::LineMode::Weighted, cal(), kTickMs, 150);
    est.reset();
    auto read = [&](uint16_t outer) { return right ? est.update(100, outer) : est.update(outer, 100); };
    const int16_t side = right ? -1 : 1;
    read(500);
    read(900);
    ASSERT_FALSE(read(100).seen);  // lost outside
    read(400);                     // back from outside
    read(900);
    read(500);                     // past the middle, falling
    for (int i = 0; i < kBackTicks; ++i) {
      const lm::LineReading r = read(100);
      ASSERT_TRUE(r.seen) << right << " " << i;
      ASSERT_EQ(r.error_permille, side * lm::LineEstimator::kBackPermille) << i;
    }
    const lm::LineReading lost = read(100);
    EXPECT_FALSE(lost.seen) << right;
    EXPECT_EQ(lost.error_permille, side * lm::LineEstimator::kLostPermille);
    // From the gap (no loss before): between for the long limit (86 ticks at PWM 150).
    est.reset();
    read(500);  // onto the sensor from the gap, not past its middle
    for (int i = 0; i < 5 * kBackTicks; ++i) ASSERT_TRUE(read(100).seen) << right << " " << i;
  }
}

TEST(LineEstimator, ResetForgetsTheSide) {
  lm::LineEstimator est;
  est.configure(lm::LineMode::Weighted, cal(), kTickMs);
  est.update(500, 100);
  est.update(900, 100);
  est.update(100, 100);  // lost to the left
  est.reset();
  const lm::LineReading r = est.update(100, 100);
  EXPECT_TRUE(r.seen);
  EXPECT_EQ(r.error_permille, 0);
  for (int i = 1; i < kStartTicks; ++i) ASSERT_TRUE(est.update(100, 100).seen);  // the start window again
  EXPECT_FALSE(est.update(100, 100).seen);
}

}  // namespace
