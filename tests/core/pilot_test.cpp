#include "core/pilot.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

using lm::State;

const lm::Calibration& cal() {
  static const lm::Calibration c{{100, 900, 500}, {100, 900, 500}};
  return c;
}

struct Rig {
  lm::Config cfg;
  lm::Pilot pilot;
  explicit Rig(const lm::Config& c) : cfg(c) {
    pilot.configure(cfg, cal());
    pilot.start();
  }
  lm::PilotOutputs tick(uint16_t l, uint16_t r, const std::vector<lm::EchoSample>& echoes = {}) {
    const uint8_t n = pilot.config().samples_per_tick;
    std::vector<uint16_t> ls(n, l), rs(n, r);
    return pilot.tick({ls.data(), rs.data(), n, echoes.data(), static_cast<uint8_t>(echoes.size())});
  }
};

lm::EchoSample echo_mm(uint16_t mm) {  // at 20 degC, 1 mm ~ 5.83 us round trip
  return {lm::EchoStatus::Ok, static_cast<uint16_t>(mm * 200000UL / 34321)};
}

TEST(Pilot, TunedSteersTowardTheLine) {
  Rig rig(lm::tuned_config());
  const lm::PilotOutputs out = rig.tick(900, 100);  // line under the left sensor
  EXPECT_EQ(out.state, State::Follow);
  EXPECT_GT(out.line.error_permille, 0);
  EXPECT_LT(out.command.left_pwm, out.command.right_pwm);  // turns left, toward it
}

TEST(Pilot, PaperSignSteersAway) {
  Rig rig(lm::paper_config());
  lm::PilotOutputs out{};
  for (int i = 0; i < 5; ++i) out = rig.tick(900, 100);  // fill the sliding median
  EXPECT_EQ(out.line.error_permille, 500);
  EXPECT_GT(out.command.left_pwm, out.command.right_pwm);  // turns right, away: the printed trap
}

TEST(Pilot, PaperGainsBarelySteer) {
  Rig rig(lm::paper_config());
  lm::PilotOutputs out{};
  for (int i = 0; i < 5; ++i) out = rig.tick(900, 100);
  // After 0.25 s of full error the paper's gains differ the wheels by only a few PWM.
  EXPECT_LT(out.command.left_pwm - out.command.right_pwm, 20);
}

TEST(Pilot, LineFoundAgainDoesNotKickTheDerivative) {
  lm::Config c = lm::tuned_config();
  c.samples_per_tick = 1;
  c.ki_milli = 0;
  Rig rig(c);
  rig.tick(900, 100);  // under the left sensor, past its middle: sliding outward
  lm::PilotOutputs out = rig.tick(100, 100);
  ASSERT_FALSE(out.line.seen);  // lost beyond the left sensor
  EXPECT_EQ(out.line.error_permille, 1000);
  out = rig.tick(700, 100);  // back under the left sensor from outside
  ASSERT_TRUE(out.line.seen);
  ASSERT_EQ(out.line.error_permille, 500);
  // Only P: Kp 100 x 0.5. The step 1000 -> 500 would have taken Kd 5 x -0.5 / 0.05 = -50 off.
  EXPECT_EQ(out.u_pwm, 50);
}

TEST(Pilot, MedianOfTheBurstRejectsASpike) {
  const lm::Config c = lm::tuned_config();
  lm::Pilot p;
  p.configure(c, cal());
  p.start();
  const uint16_t l[5] = {100, 1023, 100, 101, 99};
  const uint16_t r[5] = {100, 100, 100, 100, 100};
  const lm::PilotOutputs out = p.tick({l, r, 5, nullptr, 0});
  EXPECT_EQ(out.left_filtered, 100);
}

TEST(Pilot, ObstacleSequenceThroughEchoes) {
  Rig rig(lm::tuned_config());
  rig.tick(340, 100);
  EXPECT_EQ(rig.tick(340, 100, {echo_mm(150)}).state, State::Follow);
  EXPECT_EQ(rig.tick(340, 100, {echo_mm(150)}).state, State::Follow);
  EXPECT_EQ(rig.tick(340, 100, {echo_mm(150)}).state, State::Detect);
  EXPECT_EQ(rig.tick(340, 100, {echo_mm(150)}).state, State::Detect);
  const lm::PilotOutputs out = rig.tick(340, 100, {echo_mm(150)});
  EXPECT_EQ(out.state, State::Avoid);
  EXPECT_EQ(out.command, lm::kBrake);
  EXPECT_TRUE(out.range_fresh);
  EXPECT_EQ(out.range.distance_mm, 150);
}

TEST(Pilot, TwoEchoesInOneTickCountTwice) {
  Rig rig(lm::tuned_config());
  rig.tick(340, 100);
  rig.tick(340, 100, {echo_mm(150), echo_mm(150)});
  EXPECT_EQ(rig.pilot.obstacle_streak(), 2);
  EXPECT_EQ(rig.tick(340, 100, {echo_mm(150)}).state, State::Detect);
}

TEST(Pilot, NoEchoNeverStopsFollowing) {
  Rig rig(lm::tuned_config());
  rig.tick(340, 100);
  for (int i = 0; i < 100; ++i) {
    const lm::PilotOutputs out =
        rig.tick(340, 100, {{i % 2 ? lm::EchoStatus::NoEcho : lm::EchoStatus::StuckHigh, 0}});
    ASSERT_EQ(out.state, State::Follow);
    ASSERT_GT(out.command.left_pwm + out.command.right_pwm, 0);
  }
}

TEST(Pilot, StoppedPilotCoastsButStillReads) {
  const lm::Config c = lm::tuned_config();
  lm::Pilot p;
  p.configure(c, cal());
  const uint16_t l[5] = {900, 900, 900, 900, 900};
  const lm::PilotOutputs out = p.tick({l, l, 5, nullptr, 0});
  EXPECT_FALSE(out.running);
  EXPECT_EQ(out.command, lm::kCoast);
  EXPECT_EQ(out.left_filtered, 900);
}

TEST(Pilot, SearchTimeoutStopsThePilot) {
  lm::Config c = lm::tuned_config();
  c.search_timeout_ms = 1000;
  Rig rig(c);
  lm::PilotOutputs out{};
  int k = 0;
  for (; k < 1000 && !out.gave_up; ++k) out = rig.tick(100, 100);
  EXPECT_TRUE(out.gave_up);
  EXPECT_FALSE(rig.pilot.running());
  EXPECT_EQ(out.command, lm::kCoast);
  EXPECT_EQ(k, 40 + 11 + 20);  // 40 samples between, SEARCH on the 11th lost one, then 20 ticks (1 s) of spin
}

TEST(Pilot, StraddlingCentredLineDoesNotSearchInTunedMode) {
  Rig rig(lm::tuned_config());
  for (int k = 0; k < 10; ++k) {  // the edge touched now and then, as on a straight
    rig.tick(340, 100);
    for (int i = 0; i < 30; ++i) ASSERT_EQ(rig.tick(100, 100).state, State::Follow);
  }
}

TEST(Pilot, StraddlingCentredLineSearchesInPaperMode) {
  Rig rig(lm::paper_config());
  rig.tick(900, 100);
  State s = State::Follow;
  for (int i = 0; i < 11; ++i) s = rig.tick(100, 100).state;
  EXPECT_EQ(s, State::Search);  // the paper's "both white" rule fires on a straight
}

TEST(Pilot, OnOffController) {
  lm::Config c = lm::tuned_config();
  c.controller = lm::ControllerKind::OnOff;
  Rig rig(c);
  const lm::PilotOutputs out = rig.tick(100, 600);  // line right
  EXPECT_EQ(out.u_pwm, -c.onoff_pwm);
  EXPECT_EQ(out.command, lm::mix(c.base_pwm, out.u_pwm, true, c.turn_slowdown_pct));
  EXPECT_GT(out.command.left_pwm, out.command.right_pwm);
}

}  // namespace
