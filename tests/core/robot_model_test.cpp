#include "core/robot_model.h"

#include <gtest/gtest.h>

namespace {

// The nominal robot: one turn in 2781 ms at PWM 70 (129 deg/s), in 1195 ms at
// PWM 140 (301 deg/s), 14 cm wheel track.
const lm::Robot kNominal = lm::nominal_robot();

lm::Robot with_trim(int16_t trim_permille) {
  lm::Robot r = kNominal;
  r.trim_permille = trim_permille;
  return r;
}

// w(p): the straight line through (70, 360/2.781 s) and (140, 360/1.195 s),
// 0 at and below the dead band (~17 PWM).
TEST(RobotModel, SpinRateTable) {
  struct Case { uint8_t pwm; int32_t deg_s; };
  const Case cases[] = {
      {70, 129},   // 360000 / 2781
      {140, 301},  // 360000 / 1195
      {54, 90},    // the paper's turn duty: ~90 degrees in 1 s
      {100, 202},
      {255, 583},  // extrapolated
      {18, 2},
      {17, 0},     // the dead band
      {0, 0},      // never negative
  };
  for (const auto& c : cases) EXPECT_EQ(lm::spin_rate_deg_s(kNominal, c.pwm), c.deg_s) << int(c.pwm);
}

TEST(RobotModel, SpinRateEdgeCases) {
  lm::Robot same = kNominal;
  same.cal_fast_pwm = same.cal_pwm;  // one duty measured: a constant rate
  EXPECT_EQ(lm::spin_rate_deg_s(same, 200), 129);
  lm::Robot unmeasured = kNominal;
  unmeasured.spin_slow_ms = 0;
  unmeasured.spin_fast_ms = 0;
  EXPECT_EQ(lm::spin_rate_deg_s(unmeasured, 100), 0);
  lm::Robot swapped = kNominal;  // fast duty given first: the same line
  swapped.cal_pwm = 140;
  swapped.cal_fast_pwm = 70;
  swapped.spin_slow_ms = 1195;
  swapped.spin_fast_ms = 2781;
  EXPECT_EQ(lm::spin_rate_deg_s(swapped, 70), 129);
  EXPECT_EQ(lm::spin_rate_deg_s(swapped, 140), 301);
}

// Ticks for an angle: deg / (w tick), rounded, at least 1; 0 for 0; 0xFFFF
// when the duty does not turn the robot; at most 0xFFFE otherwise.
TEST(RobotModel, TurnTicksTable) {
  struct Case { uint16_t deg; uint8_t pwm; uint16_t tick_ms; uint16_t ticks; };
  const Case cases[] = {
      {90, 54, 50, 20},       // the paper: 1 s
      {90, 54, 20, 50},       // tuned tick: still 1 s
      {360, 70, 20, 140},     // one turn at cal_pwm: 2.8 s (2781 ms)
      {360, 140, 20, 60},     // one turn at cal_fast_pwm: 1.2 s (1195 ms)
      {180, 140, 20, 30},
      {0, 140, 20, 0},        // 0 skips the phase
      {1, 140, 20, 1},        // less than half a tick: still one
      {90, 10, 20, 0xFFFF},   // below the dead band: never gets there
      {90, 54, 0, 1000},      // tick 0 taken as 1 ms
      {65535, 18, 1000, 32768},
      {65535, 18, 10, 0xFFFE},  // capped below the "never" value
  };
  for (const auto& c : cases)
    EXPECT_EQ(lm::turn_ticks(kNominal, c.deg, c.pwm, c.tick_ms), c.ticks)
        << c.deg << " deg at " << int(c.pwm) << ", " << c.tick_ms << " ms";
}

// Ticks for a distance: v(p) = w(p) pi/180 track/2; at PWM 100 the nominal
// robot's wheels make 246 mm/s, at 140 367 mm/s (docs/twin.md: 0.369 m/s).
TEST(RobotModel, MoveTicksTable) {
  lm::Robot wide = kNominal;
  wide.wheel_track_mm = 280;  // the same turn rate on twice the track: twice the wheel speed
  struct Case { const lm::Robot* r; uint16_t mm; uint8_t pwm; uint16_t tick_ms; uint16_t ticks; };
  const Case cases[] = {
      {&kNominal, 124, 100, 50, 10},  // the paper's reverse: 0.5 s
      {&kNominal, 100, 100, 50, 8},   // the paper's forward: 0.4 s
      {&kNominal, 80, 100, 20, 16},   // tuned reverse
      {&kNominal, 220, 100, 20, 45},  // tuned aside
      {&kNominal, 450, 100, 20, 91},  // tuned pass
      {&kNominal, 367, 140, 1000, 1},
      {&kNominal, 3670, 140, 100, 100},
      {&kNominal, 0, 100, 20, 0},
      {&kNominal, 100, 10, 20, 0xFFFF},
      {&wide, 124, 100, 50, 5},
  };
  for (const auto& c : cases)
    EXPECT_EQ(lm::move_ticks(*c.r, c.mm, c.pwm, c.tick_ms), c.ticks)
        << c.mm << " mm at " << int(c.pwm) << ", " << c.tick_ms << " ms, track " << c.r->wheel_track_mm;
}

// left x (1 - t/2), right x (1 + t/2), t = trim / 1000, clamped to +-255;
// the brake flag is kept.
TEST(RobotModel, TrimTable) {
  struct Case { int16_t trim; lm::MotorCommand in, out; };
  const Case cases[] = {
      {0, {150, 150, false}, {150, 150, false}},
      {100, {100, 100, false}, {95, 105, false}},
      {100, {-100, -100, false}, {-95, -105, false}},  // reversing: the same wheel faster
      {-200, {150, 150, false}, {165, 135, false}},
      {500, {200, 200, false}, {150, 250, false}},
      {100, {255, 255, false}, {243, 255, false}},     // right clamped at 255
      {-500, {-255, -255, false}, {-255, -192, false}},
      {100, {-54, 54, false}, {-52, 56, false}},       // truncated toward zero
      {300, {0, 0, true}, {0, 0, true}},               // a brake stays a brake
  };
  for (const auto& c : cases) {
    EXPECT_EQ(lm::trimmed(with_trim(c.trim), c.in), c.out)
        << c.trim << ": " << c.in.left_pwm << "," << c.in.right_pwm;
  }
}

TEST(RobotModel, StraightIsBothWheelsTrimmed) {
  struct Case { int16_t trim; int16_t pwm; lm::MotorCommand out; };
  const Case cases[] = {{0, 100, {100, 100, false}},
                        {100, 100, {95, 105, false}},
                        {100, -100, {-95, -105, false}},
                        {-100, 0, {0, 0, false}}};
  for (const auto& c : cases) EXPECT_EQ(lm::straight(with_trim(c.trim), c.pwm), c.out) << c.trim << " " << c.pwm;
}

// The trim that drives straight with the duties a run gave: left/right =
// (1 - t/2)/(1 + t/2), t = 2 (right - left) / (left + right), clamped to +-500.
TEST(RobotModel, TrimFromWheelsTable) {
  struct Case { uint32_t left, right; int16_t trim; };
  const Case cases[] = {
      {1000, 1000, 0},
      {950, 1050, 100},   // the right wheel had to run 10 % faster
      {1050, 950, -100},
      {100, 0, -500},     // clamped
      {0, 100, 500},
      {0, 0, 0},          // nothing summed: no trim
      {4194304, 4456448, 60},    // sums past 2^20 are scaled down: the same ratio
  };
  for (const auto& c : cases) EXPECT_EQ(lm::trim_from_wheels(c.left, c.right), c.trim) << c.left << " " << c.right;
}

// The trim found from the duties drives the same wheel ratio open loop.
TEST(RobotModel, TrimReproducesTheWheelRatio) {
  struct Case { uint32_t left, right; };
  for (const Case c : {Case{9000, 11000}, Case{10500, 9500}, Case{10000, 10000}, Case{8000, 12000}}) {
    const lm::MotorCommand s = lm::straight(with_trim(lm::trim_from_wheels(c.left, c.right)), 100);
    EXPECT_NEAR(100.0 * s.left_pwm / s.right_pwm, 100.0 * c.left / c.right, 1.0) << c.left << " " << c.right;
  }
}

// Settings `set` accepts (cal_pwm 20, cal_fast_pwm 21, spin_ms 30000,
// spin_fast_ms 100, track 500) extrapolate to 843192 deg/s at PWM 255; w *
// track * 355 would overflow int32 (UBSan: signed integer overflow). The rate
// is capped for the distance: a very fast robot needs the minimum, 1 tick.
TEST(RobotModel, MoveTicksDoesNotOverflowAtLegalSettings) {
  const lm::Robot r{30000, 100, 0, 500, 20, 21, 0, 0};
  ASSERT_EQ(lm::spin_rate_deg_s(r, 255), 12 + (3600 - 12) * (255 - 20));  // 843192
  EXPECT_EQ(lm::move_ticks(r, 100, 255, 20), 1);
}

}  // namespace
