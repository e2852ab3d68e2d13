#include "sim/world/motor_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace lmsim::world;

constexpr double kDt = 0.001;

MotorParams quiet() {  // no noise, no slip: the deterministic core of the model
  MotorParams p;
  p.noise_rel = 0;
  p.traction_limit_m_s2 = 0;
  return p;
}

void run(MotorModel& m, double seconds, int duty, bool brake, std::mt19937& rng) {
  for (int i = 0; i < static_cast<int>(std::lround(seconds / kDt)); ++i) m.step(kDt, duty, brake, rng);
}

// The paper's speed table: base PWM -> m/s, after 2 s at that duty.
struct SpeedRow { int pwm; double m_s; };
constexpr SpeedRow kPaperSpeeds[] = {{100, 0.25}, {125, 0.32}, {150, 0.40}, {175, 0.47}, {200, 0.55}};

TEST(WorldMotor, SteadyStateMatchesThePapersTable) {
  std::mt19937 rng(1);
  for (const SpeedRow& row : kPaperSpeeds) {
    MotorModel m(quiet());
    run(m, 2.0, row.pwm, false, rng);
    EXPECT_NEAR(m.ground_speed_m_s(), row.m_s, 0.01) << row.pwm;
    EXPECT_NEAR(m.steady_speed_m_s(row.pwm), row.m_s, 0.01) << row.pwm;
  }
}

TEST(WorldMotor, SteadyStateWithDefaultNoiseAndSlip) {
  std::mt19937 rng(2);
  for (const SpeedRow& row : kPaperSpeeds) {
    MotorModel m;  // defaults: 1 % speed noise, 5 m/s^2 grip
    run(m, 2.0, row.pwm, false, rng);
    double sum = 0;
    const int n = 1000;
    for (int i = 0; i < n; ++i) {
      m.step(kDt, row.pwm, false, rng);
      sum += m.ground_speed_m_s();
    }
    EXPECT_NEAR(sum / n, row.m_s, 0.01) << row.pwm;
  }
}

TEST(WorldMotor, DeadBandTable) {
  const MotorModel m(quiet());
  struct Case { int duty; bool moves; };
  const Case cases[] = {{0, false}, {5, false}, {17, false}, {18, true}, {30, true}, {-17, false}, {-18, true}};
  for (const Case& c : cases) EXPECT_EQ(m.steady_speed_m_s(c.duty) != 0, c.moves) << c.duty;
  EXPECT_NEAR(m.steady_speed_m_s(255), 0.003 * (255 - 17.33), 0.005);  // full duty: ~0.71 m/s
  EXPECT_EQ(m.steady_speed_m_s(400), m.steady_speed_m_s(255));          // clamped
}

TEST(WorldMotor, ReverseIsSymmetric) {
  std::mt19937 rng(3);
  for (int duty : {40, 100, 150, 255}) {
    MotorModel fwd(quiet()), rev(quiet());
    run(fwd, 0.3, duty, false, rng);
    run(rev, 0.3, -duty, false, rng);
    EXPECT_DOUBLE_EQ(rev.ground_speed_m_s(), -fwd.ground_speed_m_s()) << duty;
  }
}

TEST(WorldMotor, LagReaches63PercentAfterTau) {
  std::mt19937 rng(4);
  MotorModel m(quiet());
  const double target = m.steady_speed_m_s(150);
  run(m, m.params().tau_drive_s, 150, false, rng);
  EXPECT_NEAR(m.ground_speed_m_s() / target, 1 - std::exp(-1.0), 0.005);
}

TEST(WorldMotor, BrakeStopsFasterThanCoast) {
  std::mt19937 rng(5);
  auto time_to_stop = [&](int duty, bool brake) {
    MotorModel m(quiet());
    run(m, 1.0, 150, false, rng);
    double t = 0;
    while (m.ground_speed_m_s() > 0.01 && t < 5) {
      m.step(kDt, duty, brake, rng);
      t += kDt;
    }
    return t;
  };
  const double brake = time_to_stop(150, true), coast = time_to_stop(0, false);
  // ln(0.40 / 0.01) * tau: 0.11 s braking, 0.92 s coasting
  EXPECT_NEAR(brake, std::log(0.398 / 0.01) * 0.03, 0.005);
  EXPECT_NEAR(coast, std::log(0.398 / 0.01) * 0.25, 0.01);
  EXPECT_LT(brake, coast / 4);
}

TEST(WorldMotor, SlipsWhenAskedForMoreThanGrip) {
  std::mt19937 rng(6);
  MotorParams p = quiet();
  p.traction_limit_m_s2 = 2.0;
  MotorModel m(p);
  m.step(kDt, 200, false, rng);  // the lag asks for 0.55 / 0.08 = 6.9 m/s^2
  EXPECT_TRUE(m.slipping());
  run(m, 0.05, 200, false, rng);
  EXPECT_LT(m.ground_speed_m_s(), m.wheel_speed_m_s());
  EXPECT_NEAR(m.ground_speed_m_s(), 2.0 * 0.051, 1e-9);  // rising at the grip limit
  run(m, 1.0, 200, false, rng);
  EXPECT_FALSE(m.slipping());
  EXPECT_NEAR(m.ground_speed_m_s(), m.wheel_speed_m_s(), 1e-12);
  // Hard braking slides: the tyre stops at the grip limit, not at the wheel's rate.
  m.step(kDt, 200, true, rng);
  EXPECT_TRUE(m.slipping());
  EXPECT_GT(m.ground_speed_m_s(), m.wheel_speed_m_s());
}

TEST(WorldMotor, GainScalesSpeed) {
  MotorParams p = quiet();
  p.gain = 1.03;
  EXPECT_NEAR(MotorModel(p).steady_speed_m_s(150), 1.03 * MotorModel(quiet()).steady_speed_m_s(150), 1e-12);
}

TEST(WorldMotor, NoiseHasTheConfiguredSpread) {
  std::mt19937 rng(7);
  MotorParams p = quiet();
  p.noise_rel = 0.02;
  MotorModel m(p);
  run(m, 1.0, 150, false, rng);
  double sum = 0, sum2 = 0;
  const int n = 200000;  // 200 s: ~1000 correlation times
  for (int i = 0; i < n; ++i) {
    m.step(kDt, 150, false, rng);
    const double rel = m.ground_speed_m_s() / m.wheel_speed_m_s() - 1;
    sum += rel;
    sum2 += rel * rel;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(sd, 0.02, 0.002);
  EXPECT_NEAR(mean, 0, 0.002);
}

TEST(WorldMotor, SameSeedSameSpeeds) {
  std::mt19937 a(42), b(42), c(43);
  MotorModel ma, mb, mc;
  for (int i = 0; i < 500; ++i) {
    ma.step(kDt, 150, false, a);
    mb.step(kDt, 150, false, b);
    mc.step(kDt, 150, false, c);
  }
  EXPECT_EQ(ma.ground_speed_m_s(), mb.ground_speed_m_s());
  EXPECT_NE(ma.ground_speed_m_s(), mc.ground_speed_m_s());
}

}  // namespace
