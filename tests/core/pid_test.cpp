#include "core/pid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

lm::Pid paper_pid() {
  lm::Pid p;
  p.configure({4800, 22000, 180}, 50, 50000, 255, false);
  p.reset(0);
  return p;
}

// Reference: the paper's control law in double precision.
struct PaperPid {
  double kp = 4.8, ki = 22.0, kd = 0.18, ts = 0.05, integral = 0, prev = 0;
  double step(double e) {
    integral += e * ts;
    integral = std::max(-50.0, std::min(50.0, integral));
    const double d = (e - prev) / ts;
    prev = e;
    return kp * e + ki * integral + kd * d;
  }
};

TEST(Pid, MatchesPaperLawWithinRounding) {
  lm::Pid pid = paper_pid();
  PaperPid ref;
  const int16_t errors[] = {0, 500, 500, 500, 0, -500, -500, 0, 0, 500, 250, -250, 0};
  for (int16_t e : errors) {
    const double u = ref.step(e / 1000.0);
    EXPECT_NEAR(pid.step(e), std::max(-255.0, std::min(255.0, u)), 0.51) << "e=" << e;
  }
}

// Table: single steps from rest (integral 0, previous error 0).
TEST(Pid, FirstStepTable) {
  struct Case { lm::PidGains g; int16_t e; int16_t u; };
  const Case cases[] = {
      {{4800, 0, 0}, 500, 2},          // 2.4 -> 2
      {{4800, 22000, 180}, 500, 5},    // 2.4 + 0.55 + 1.8 = 4.75 -> 5
      {{200000, 0, 0}, 500, 100},
      {{200000, 0, 0}, -500, -100},
      {{1000000, 0, 0}, 1000, 255},    // clipped
      {{0, 0, 100000}, 1000, 255},     // derivative kick clipped
  };
  for (const auto& c : cases) {
    lm::Pid p;
    p.configure(c.g, 50, 50000, 255, false);
    p.reset(0);
    EXPECT_EQ(p.step(c.e), c.u) << c.g.kp_milli << "/" << c.g.ki_milli << "/" << c.g.kd_milli;
  }
}

// The paper's clamp |integral| <= 50: with Ki = 1 the I term can reach 50 PWM and no more.
TEST(Pid, IntegralClampedAtFifty) {
  lm::Pid p;
  p.configure({0, 1000, 0}, 50, 50000, 255, false);
  p.reset(0);
  int16_t u = 0;
  for (int i = 0; i < 10000; ++i) u = p.step(1000);  // 500 s of e = 1
  EXPECT_EQ(u, 50);
  EXPECT_FLOAT_EQ(p.i_term_pwm(), 50.0f);
  for (int i = 0; i < 10000; ++i) u = p.step(-1000);
  EXPECT_EQ(u, -50);
}

TEST(Pid, ConditionalIntegrationStopsWindup) {
  lm::Pid free_pid, guarded;
  free_pid.configure({200000, 50000, 0}, 50, 50000, 255, false);
  guarded.configure({200000, 50000, 0}, 50, 50000, 255, true);
  free_pid.reset(0);
  guarded.reset(0);
  for (int i = 0; i < 200; ++i) {  // 10 s saturated
    free_pid.step(1000);
    guarded.step(1000);
  }
  EXPECT_GT(free_pid.i_term_pwm(), guarded.i_term_pwm());
  EXPECT_LE(guarded.i_term_pwm(), 60.0f);  // grew only until the output hit the limit
  // The guarded controller leaves saturation at once when the error reverses.
  EXPECT_LT(guarded.step(-200), 255);
  EXPECT_EQ(free_pid.step(-200), 255);
}

TEST(Pid, GainChangeWithoutBump) {
  lm::Pid p;
  p.configure({100000, 40000, 0}, 50, 50000, 255, false);
  p.reset(0);
  for (int i = 0; i < 20; ++i) p.step(100);
  const int16_t before = p.step(100);
  p.configure({100000, 80000, 0}, 50, 50000, 255, false);  // doubling Ki must not double the I term
  const int16_t after = p.step(100);
  EXPECT_LE(std::abs(after - before), 1);
}

TEST(Pid, ResetTakesErrorWithoutDerivativeKick) {
  lm::Pid p;
  p.configure({0, 0, 10000}, 50, 50000, 255, false);
  p.reset(500);
  EXPECT_EQ(p.step(500), 0);
  EXPECT_EQ(p.step(0), -100);  // 10 * -0.5 / 0.05
}

TEST(Pid, RebaseKeepsTheIntegralAndDropsTheDerivativeKick) {
  lm::Pid p;
  p.configure({0, 10000, 10000}, 50, 50000, 255, false);
  p.reset(0);
  for (int i = 0; i < 4; ++i) p.step(-1000);  // I = 4 * 10 * -1 * 0.05 = -2
  const float i_before = p.i_term_pwm();
  p.rebase(-500);
  // No D (same error as the rebased one); I grows by 10 * -0.5 * 0.05.
  EXPECT_EQ(p.step(-500), -2);  // -2.25 rounds to -2
  EXPECT_FLOAT_EQ(p.i_term_pwm(), i_before - 0.25f);
}

// Properties over random gains and errors: output within limits, I term within its clamp.
TEST(Pid, OutputAndIntegralAlwaysWithinLimits) {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int32_t> kp(0, 1000000), ki(0, 1000000), kd(0, 100000), lim(0, 1000000);
  std::uniform_int_distribution<int> err(-1000, 1000), limit(0, 255), dt(1, 1000);
  for (int trial = 0; trial < 300; ++trial) {
    lm::Pid p;
    const int16_t out_limit = static_cast<int16_t>(limit(rng));
    p.configure({kp(rng), ki(rng), kd(rng)}, static_cast<uint16_t>(dt(rng)), lim(rng), out_limit, trial % 2);
    p.reset(0);
    for (int k = 0; k < 200; ++k) {
      const int16_t u = p.step(static_cast<int16_t>(err(rng)));
      ASSERT_LE(std::abs(u), out_limit);
      ASSERT_LE(std::fabs(p.i_term_pwm()), p.i_term_limit_pwm());
    }
  }
}

TEST(Pid, GainsClampedToSafeRange) {
  lm::Pid p;
  p.configure({2000000000, -5, 900000000}, 0, -1, 1000, false);
  EXPECT_FLOAT_EQ(p.kp_per_permille(), 1.0f);  // Kp clamped to 1000 PWM per unit
  EXPECT_EQ(p.i_term_limit_pwm(), 0.0f);      // Ki clamped to 0, limit to 0
  p.reset(0);
  EXPECT_EQ(p.step(1), 1 + 100);  // Kd clamped to 100: 100 PWM-s * 0.001 / 0.001 s
}

}  // namespace

namespace {

// The output limit is clamped to 0..255 (the PWM scale): a step that would
// exceed it stops at the clamped limit.
TEST(Pid, OutputLimitClampedToPwmScale) {
  struct Case { int16_t limit; int16_t u_max; };
  const Case cases[] = {{-5, 0}, {0, 0}, {1, 1}, {100, 100}, {255, 255}, {256, 255}, {1000, 255}, {32767, 255}};
  for (const auto& c : cases) {
    lm::Pid p;
    p.configure({1000000, 0, 0}, 50, 50000, c.limit, false);
    p.reset(0);
    EXPECT_EQ(p.step(1000), c.u_max) << c.limit;
    EXPECT_EQ(p.step(-1000), -c.u_max) << c.limit;
  }
}

// i_term_q8(): the I term exactly, in 1/256 PWM. Ki 10 at 50 ms is 0.128 q8
// per permille, held to 15 bits as 16777 / 2^17, so e = 0.5 adds 63 q8 per
// step (63.999, rounded down), not 64: the same on both targets.
TEST(Pid, IntegralInQ8) {
  lm::Pid p;
  p.configure({0, 10000, 0}, 50, 50000, 255, false);
  p.reset(0);
  for (int k = 1; k <= 4; ++k) {
    p.step(500);
    EXPECT_EQ(p.i_term_q8(), 63 * k) << k;
  }
  EXPECT_FLOAT_EQ(p.i_term_pwm(), 252.0f / 256);
  p.reset(0);
  EXPECT_EQ(p.i_term_q8(), 0);
}

// configure() while running is bumpless: the I term is kept, re-clamped to the
// new Ki * limit (Ki = 0 drops it).
TEST(Pid, ReconfigureKeepsOrReclampsTheIntegral) {
  constexpr int32_t kKept = -1;
  struct Case { int32_t new_ki_milli; int32_t new_limit_milli; int32_t i_q8; };
  // Ki 10 for 20 steps of e = 1 at 50 ms: I ~ 10 PWM (20 x 127 q8).
  const Case cases[] = {
      {10000, 50000, kKept},  // unchanged
      {20000, 50000, kKept},  // a larger Ki: no jump
      {10000, 500, 1280},     // limit 0.5 unit-s: |I| <= 10 * 0.5 = 5 PWM, exactly
      {1000, 50000, kKept},   // Ki 1: limit 50 PWM, still above 10
      {100, 50000, 1280},     // Ki 0.1: |I| <= 5 PWM
      {0, 50000, 0},          // Ki 0 drops it
  };
  for (const auto& c : cases) {
    lm::Pid p;
    p.configure({0, 10000, 0}, 50, 50000, 255, false);
    p.reset(0);
    for (int k = 0; k < 20; ++k) p.step(1000);
    const int32_t before = p.i_term_q8();
    ASSERT_EQ(before, 20 * 127);
    p.configure({0, c.new_ki_milli, 0}, 50, c.new_limit_milli, 255, false);
    EXPECT_EQ(p.i_term_q8(), c.i_q8 == kKept ? before : c.i_q8) << c.new_ki_milli << " " << c.new_limit_milli;
  }
}

// make_gain: num / den to 15 significant bits; apply_gain rounds toward -infinity.
TEST(Pid, GainTable) {
  struct Case { uint32_t num, den; int16_t x; int32_t product; };
  const Case cases[] = {
      {1, 1, 1000, 1000}, {1, 2, 1001, 500}, {1, 2, -1001, -501}, {3, 4, 400, 300},
      {1, 3, 300, 99},    // 1/3 to 15 bits is a hair below
      {40000, 1, 1, 32767},  // >= 2^15 saturates
      {0, 7, 1000, 0},
  };
  for (const auto& c : cases) {
    const lm::Gain g = lm::make_gain(c.num, c.den);
    EXPECT_LT(g.mantissa, 0x8000);
    EXPECT_EQ(lm::apply_gain(g, c.x), c.product) << c.num << "/" << c.den << " x " << c.x;
  }
}

}  // namespace
