#include "core/relay_tune.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/ziegler_nichols.h"

namespace {

constexpr double kPi = 3.14159265358979;

// The error of a robot weaving about the line: a sine of amplitude a (permille)
// and period T (ticks), sampled once per tick, peaks on samples when T % 4 == 0.
int16_t weave(int tick, int period_ticks, int amplitude_permille) {
  return static_cast<int16_t>(std::lround(amplitude_permille * std::sin(2 * kPi * tick / period_ticks)));
}

struct Tune {
  lm::Config cfg = lm::tuned_config();
  lm::RelayTune t;
  int ticks = 0;
  // Steps until the tune stops running (or max); returns the ticks.
  int run(int period_ticks, int amplitude_permille, int max = 5000) {
    t.start(cfg);
    for (ticks = 0; ticks < max && t.running();) t.step(weave(ticks++, period_ticks, amplitude_permille), true);
    return ticks;
  }
};

// K_u = 4 d / (pi a), T_u from the upward crossings, the classic ZN gains,
// after one settling period and kPeriods measured ones.
TEST(RelayTune, UltimateGainAndPeriodFromAKnownWeave) {
  struct Case { uint8_t d_pwm; uint16_t tick_ms; int period_ticks, amplitude; uint16_t tu_ms; };
  const Case cases[] = {
      {60, 20, 20, 250, 400},   // the paper's T_u = 0.4 s
      {60, 20, 12, 500, 240},
      {100, 20, 40, 200, 800},
      {30, 50, 8, 400, 400},
      {60, 10, 36, 300, 360},
  };
  for (const auto& c : cases) {
    Tune tune;
    tune.cfg.onoff_pwm = c.d_pwm;
    tune.cfg.tick_ms = c.tick_ms;
    tune.run(c.period_ticks, c.amplitude);
    ASSERT_TRUE(tune.t.done()) << c.period_ticks << " ticks, " << c.amplitude;
    EXPECT_FALSE(tune.t.failed());
    EXPECT_EQ(tune.t.tu_ms(), c.tu_ms);
    EXPECT_EQ(tune.t.amplitude_permille(), c.amplitude);
    const double ku = 4.0 * c.d_pwm / (kPi * c.amplitude / 1000.0);  // PWM per unit error
    EXPECT_NEAR(tune.t.ku_milli(), ku * 1000, 1) << c.d_pwm << " / " << c.amplitude;
    // Ziegler-Nichols (classic): Kp 0.6 Ku, Ki 1.2 Ku / Tu, Kd 0.075 Ku Tu.
    const lm::PidGains g = tune.t.gains();
    const double tu_s = c.tu_ms / 1000.0;
    EXPECT_NEAR(g.kp_milli, 0.6 * ku * 1000, 2);
    EXPECT_NEAR(g.ki_milli, 1.2 * ku / tu_s * 1000, 5);
    EXPECT_NEAR(g.kd_milli, 0.075 * ku * tu_s * 1000, 2);
    const lm::PidGains zn = lm::ziegler_nichols_classic(tune.t.ku_milli(), tune.t.tu_ms());
    EXPECT_EQ(g.kp_milli, zn.kp_milli);
    EXPECT_EQ(g.ki_milli, zn.ki_milli);
    EXPECT_EQ(g.kd_milli, zn.kd_milli);
    // The first upward crossing comes after one whole period, the second ends
    // the settling one, then kPeriods: it stops on the 6th, just after 6 periods.
    const int six = (lm::RelayTune::kPeriods + 2) * c.period_ticks;
    EXPECT_GT(tune.ticks, six);
    EXPECT_LE(tune.ticks, six + c.period_ticks / 4);
  }
}

// The relay: +d while the line is left (e > 0), -d once e < -50, back to +d
// once e > +50 (hysteresis kHysteresisPermille).
TEST(RelayTune, RelayWithHysteresis) {
  lm::Config cfg = lm::tuned_config();
  lm::RelayTune t;
  t.start(cfg);
  struct Step { int16_t e; int16_t u; };
  const Step steps[] = {{0, 60}, {100, 60}, {-50, 60}, {-51, -60}, {0, -60}, {50, -60}, {51, 60}, {-10, 60}};
  for (const auto& st : steps) EXPECT_EQ(t.step(st.e, true), st.u) << st.e;
  EXPECT_TRUE(t.running());
}

// A line lost while tuning fails at once (LostLine) and the relay lets go.
TEST(RelayTune, LostLineFails) {
  Tune tune;
  tune.t.start(tune.cfg);
  for (int k = 0; k < 30; ++k) tune.t.step(weave(k, 20, 250), true);
  EXPECT_EQ(tune.t.step(1000, false), 0);
  EXPECT_TRUE(tune.t.failed());
  EXPECT_TRUE(tune.t.lost_line());
  EXPECT_FALSE(tune.t.running());
  EXPECT_FALSE(tune.t.done());
  EXPECT_EQ(tune.t.step(100, true), 0);  // stopped
}

// No weave (the error stays inside the hysteresis, or one that is too slow):
// NoOscillation after kTimeoutMs.
TEST(RelayTune, NoOscillationTimesOut) {
  struct Case { uint16_t tick_ms; int period_ticks, amplitude; int ticks; };
  const Case cases[] = {
      {20, 20, 40, 750},     // within +-50: the relay never switches
      {50, 20, 40, 300},
      {20, 200, 250, 750},   // 4 s a period: not 6 crossings in 15 s
      {20, 20, 0, 750},
  };
  for (const auto& c : cases) {
    Tune tune;
    tune.cfg.tick_ms = c.tick_ms;
    EXPECT_EQ(tune.run(c.period_ticks, c.amplitude), c.ticks) << c.tick_ms << " " << c.period_ticks;
    EXPECT_TRUE(tune.t.failed());
    EXPECT_FALSE(tune.t.lost_line());
    EXPECT_FALSE(tune.t.done());
  }
}

TEST(RelayTune, IdleUntilStarted) {
  lm::RelayTune t;
  EXPECT_FALSE(t.running());
  EXPECT_FALSE(t.done());
  EXPECT_FALSE(t.failed());
  EXPECT_EQ(t.step(300, true), 0);
}

// start() again begins a fresh measurement.
TEST(RelayTune, RestartMeasuresAgain) {
  Tune tune;
  tune.run(20, 250);
  ASSERT_TRUE(tune.t.done());
  tune.cfg.tick_ms = 20;
  tune.run(40, 125);
  ASSERT_TRUE(tune.t.done());
  EXPECT_EQ(tune.t.tu_ms(), 800);
  EXPECT_EQ(tune.t.amplitude_permille(), 125);
}

}  // namespace
