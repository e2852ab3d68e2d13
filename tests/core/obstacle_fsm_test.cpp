#include "core/obstacle_fsm.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <random>
#include <vector>

namespace {

using lm::State;

lm::FsmInputs line(bool seen = true, uint8_t streak = 0, int16_t e = 0) { return {seen, e, streak}; }

// An FSM that owns its configuration (the FSM itself only keeps a reference).
struct Fsm : lm::ObstacleFsm {
  lm::Config cfg;
  explicit Fsm(const lm::Config& c) : cfg(c) {}
  Fsm(const Fsm&) = delete;
};

std::unique_ptr<Fsm> make_fsm(State s, const lm::Config& cfg = lm::paper_config()) {
  auto f = std::make_unique<Fsm>(cfg);
  f->configure(f->cfg);
  f->start(s);
  return f;
}

// Runs until the state changes or max ticks pass; returns ticks spent.
int ticks_until_leaving(lm::ObstacleFsm& f, const lm::FsmInputs& in, int max = 10000) {
  const State s = f.state();
  for (int k = 1; k <= max; ++k)
    if (f.step(in).state != s) return k;
  return -1;
}

TEST(ObstacleFsm, MsToTicksRounds) {
  EXPECT_EQ(lm::ms_to_ticks(1000, 50), 20);
  EXPECT_EQ(lm::ms_to_ticks(400, 50), 8);
  EXPECT_EQ(lm::ms_to_ticks(24, 50), 0);
  EXPECT_EQ(lm::ms_to_ticks(25, 50), 1);
  EXPECT_EQ(lm::ms_to_ticks(500, 0), 500);
}

// Row 1: FOLLOW, 3 consecutive near samples -> DETECT.
TEST(ObstacleFsm, Row1_FollowToDetectOnThirdNearSample) {
  auto fp = make_fsm(State::Follow);
  auto& f = *fp;
  EXPECT_EQ(f.step(line(true, 1)).state, State::Follow);
  EXPECT_EQ(f.step(line(true, 2)).state, State::Follow);
  const lm::FsmOutput out = f.step(line(true, 3));
  EXPECT_EQ(out.state, State::Detect);
  EXPECT_TRUE(out.entered);
  EXPECT_TRUE(out.follow);  // keeps following while confirming
}

// Row 2: FOLLOW, line lost for more than 10 samples -> SEARCH (on the 11th).
TEST(ObstacleFsm, Row2_FollowToSearchAfterMoreThanTenLost) {
  auto fp = make_fsm(State::Follow);
  auto& f = *fp;
  for (int i = 1; i <= 10; ++i) ASSERT_EQ(f.step(line(false)).state, State::Follow) << i;
  EXPECT_EQ(f.step(line(false)).state, State::Search);
}

TEST(ObstacleFsm, Row2_LostCounterResetsWhenSeen) {
  auto fp = make_fsm(State::Follow);
  auto& f = *fp;
  for (int i = 0; i < 10; ++i) f.step(line(false));
  f.step(line(true));
  for (int i = 0; i < 10; ++i) ASSERT_EQ(f.step(line(false)).state, State::Follow);
}

// Row 3: DETECT, 2 more consecutive near samples (5 in all) -> AVOID.
TEST(ObstacleFsm, Row3_DetectToAvoidOnConfirmation) {
  auto fp = make_fsm(State::Detect);
  auto& f = *fp;
  EXPECT_EQ(f.step(line(true, 4)).state, State::Detect);
  const lm::FsmOutput out = f.step(line(true, 5));
  EXPECT_EQ(out.state, State::Avoid);
  EXPECT_FALSE(out.follow);
  EXPECT_EQ(out.command, lm::kBrake);
}

// Row 4: DETECT, the obstacle disappears -> FOLLOW.
TEST(ObstacleFsm, Row4_DetectBackToFollowWhenClear) {
  auto fp = make_fsm(State::Detect);
  auto& f = *fp;
  const lm::FsmOutput out = f.step(line(true, 0));
  EXPECT_EQ(out.state, State::Follow);
  EXPECT_TRUE(out.entered);
}

// Row 5: DETECT, line lost too long -> SEARCH.
TEST(ObstacleFsm, Row5_DetectToSearchWhenLineLost) {
  auto fp = make_fsm(State::Detect);
  auto& f = *fp;
  EXPECT_EQ(ticks_until_leaving(f, line(false, 3)), 11);
  EXPECT_EQ(f.state(), State::Search);
}

// The paper's manoeuvre: stop 1 s, reverse 0.5 s, turn left 1 s, forward 10 cm (0.4 s).
TEST(ObstacleFsm, AvoidPhaseSequenceAndDurations) {
  auto fp = make_fsm(State::Avoid);
  auto& f = *fp;
  struct Phase { lm::MotorCommand cmd; int ticks; };
  const lm::Config c = lm::paper_config();
  const Phase phases[] = {
      {lm::kBrake, 20},
      {{-100, -100, false}, 10},
      {{static_cast<int16_t>(-c.avoid_turn_pwm), c.avoid_turn_pwm, false}, 20},
      {{100, 100, false}, 8},
  };
  for (const auto& p : phases) {
    for (int k = 0; k < p.ticks; ++k) {
      const lm::FsmOutput out = f.step(line(true, 0));
      ASSERT_EQ(out.state, State::Avoid);
      ASSERT_EQ(out.command, p.cmd) << "tick " << k << " of phase " << lm::avoid_phase_name(f.avoid_phase());
    }
  }
  // Row 7: done and clear -> RECOVER.
  EXPECT_EQ(f.step(line(false, 0)).state, State::Recover);
}

// Row 6: obstacle still there after the manoeuvre -> AVOID again from STOP.
TEST(ObstacleFsm, Row6_AvoidLoopsWhileObstaclePersists) {
  auto fp = make_fsm(State::Avoid);
  auto& f = *fp;
  for (int k = 0; k < 58; ++k) f.step(line(true, 1));
  const lm::FsmOutput out = f.step(line(true, 1));
  EXPECT_EQ(out.state, State::Avoid);
  EXPECT_TRUE(out.entered);
  EXPECT_EQ(f.avoid_phase(), lm::AvoidPhase::Stop);
  EXPECT_EQ(out.command, lm::kBrake);
}

TEST(ObstacleFsm, Row7_AvoidToRecoverAfter58Ticks) {
  auto fp = make_fsm(State::Avoid);
  auto& f = *fp;
  EXPECT_EQ(ticks_until_leaving(f, line(false, 0)), 59);
  EXPECT_EQ(f.state(), State::Recover);
}

TEST(ObstacleFsm, AvoidWithBypassPhases) {
  lm::Config c = lm::paper_config();
  c.avoid_ms[4] = 500;
  c.avoid_ms[5] = 1000;
  auto fp = make_fsm(State::Avoid, c);
  auto& f = *fp;
  for (int k = 0; k < 58; ++k) f.step(line(false));
  EXPECT_EQ(f.avoid_phase(), lm::AvoidPhase::Forward);
  lm::FsmOutput out = f.step(line(false));
  EXPECT_EQ(f.avoid_phase(), lm::AvoidPhase::Return);
  EXPECT_EQ(out.command, (lm::MotorCommand{c.avoid_turn_pwm, static_cast<int16_t>(-c.avoid_turn_pwm), false}));
  for (int k = 0; k < 9; ++k) f.step(line(false));
  out = f.step(line(false));
  EXPECT_EQ(f.avoid_phase(), lm::AvoidPhase::Pass);
  EXPECT_EQ(out.command, (lm::MotorCommand{100, 100, false}));
  EXPECT_EQ(ticks_until_leaving(f, line(false)), 20);
  EXPECT_EQ(f.state(), State::Recover);
}

TEST(ObstacleFsm, ZeroLengthPhasesAreSkipped) {
  lm::Config c = lm::paper_config();
  c.avoid_ms[1] = 0;
  auto fp = make_fsm(State::Avoid, c);
  auto& f = *fp;
  for (int k = 0; k < 20; ++k) f.step(line(false));
  f.step(line(false));
  EXPECT_EQ(f.avoid_phase(), lm::AvoidPhase::Turn);
}

// Row 8: RECOVER, line seen -> FOLLOW.
TEST(ObstacleFsm, Row8_RecoverToFollowWhenLineSeen) {
  auto fp = make_fsm(State::Recover);
  auto& f = *fp;
  f.step(line(false));
  const lm::FsmOutput out = f.step(line(true, 0, 250));
  EXPECT_EQ(out.state, State::Follow);
  EXPECT_TRUE(out.follow);
  EXPECT_TRUE(out.entered);
}

// Row 9: RECOVER for 5 s without the line -> SEARCH.
TEST(ObstacleFsm, Row9_RecoverTimesOutAfterFiveSeconds) {
  auto fp = make_fsm(State::Recover);
  auto& f = *fp;
  EXPECT_EQ(ticks_until_leaving(f, line(false)), 101);  // 100 ticks = 5 s of spiral, then SEARCH
  EXPECT_EQ(f.state(), State::Search);
}

TEST(ObstacleFsm, RecoverSpiralWidens) {
  auto fp = make_fsm(State::Recover);
  auto& f = *fp;  // paper: curls right, outer (left) wheel at 100
  const lm::FsmOutput first = f.step(line(false));
  EXPECT_EQ(first.command.left_pwm, 100);
  EXPECT_LT(first.command.right_pwm, 0);  // 5 cm radius < half track: inner wheel reverses
  int16_t prev = first.command.right_pwm;
  for (int k = 1; k < 100; ++k) {
    const lm::FsmOutput out = f.step(line(false));
    ASSERT_GE(out.command.right_pwm, prev);
    prev = out.command.right_pwm;
  }
  EXPECT_EQ(prev, 100 * (300 - 70) / (300 + 70));  // final radius 30 cm
}

// Row 10: SEARCH spins in place at PWM 100 until the line is seen.
TEST(ObstacleFsm, Row10_SearchSpinsAtHundredUntilLineSeen) {
  auto fp = make_fsm(State::Search);
  auto& f = *fp;
  for (int k = 0; k < 500; ++k) {
    const lm::FsmOutput out = f.step(line(false));
    ASSERT_EQ(out.state, State::Search);
    ASSERT_EQ(std::abs(out.command.left_pwm), 100);
    ASSERT_EQ(out.command.left_pwm, -out.command.right_pwm);
  }
  EXPECT_EQ(f.step(line(true, 0, -500)).state, State::Follow);
}

TEST(ObstacleFsm, SearchTurnsTowardLastSeenSide) {
  auto fp = make_fsm(State::Follow);
  auto& f = *fp;
  f.step(line(true, 0, -500));  // line last seen right
  for (int i = 0; i < 11; ++i) f.step(line(false));
  ASSERT_EQ(f.state(), State::Search);
  const lm::FsmOutput out = f.step(line(false));
  EXPECT_EQ(out.command, (lm::MotorCommand{100, -100, false}));  // spin right
}

// Row 11: SEARCH gives up after the timeout when one is set.
TEST(ObstacleFsm, Row11_SearchTimeoutGivesUp) {
  lm::Config c = lm::paper_config();
  c.search_timeout_ms = 2000;
  auto fp = make_fsm(State::Search, c);
  auto& f = *fp;
  lm::FsmOutput out{};
  int k = 0;
  for (; k < 1000 && !out.gave_up; ++k) out = f.step(line(false));
  EXPECT_EQ(k, 41);
  EXPECT_EQ(out.command, lm::kCoast);
  // Without a timeout (paper) it spins forever.
  auto gp = make_fsm(State::Search);
  auto& g = *gp;
  for (int i = 0; i < 5000; ++i) ASSERT_FALSE(g.step(line(false)).gave_up);
}

TEST(ObstacleFsm, ObstacleHasPriorityOverLineLoss) {
  auto fp = make_fsm(State::Follow);
  auto& f = *fp;
  for (int i = 0; i < 10; ++i) f.step(line(false));
  EXPECT_EQ(f.step(line(false, 3)).state, State::Detect);
}

TEST(ObstacleFsm, DurationsScaleWithTickPeriod) {
  lm::Config c = lm::paper_config();
  c.tick_ms = 10;
  auto fp = make_fsm(State::Avoid, c);
  auto& f = *fp;
  EXPECT_EQ(ticks_until_leaving(f, line(false)), 291);  // (1000+500+1000+400)/10 + 1
}

TEST(ObstacleFsm, StateNames) {
  EXPECT_STREQ(lm::state_text(State::Follow), "FOLLOW");
  EXPECT_STREQ(lm::state_text(State::Search), "SEARCH");
}

// Property: whatever the inputs and configuration, every command is within -255..255.
TEST(ObstacleFsm, NeverEmitsPwmOutsideRange) {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> u8(0, 255), u16(0, 65535), coin(0, 1), e(-500, 500), st(0, 4);
  for (int trial = 0; trial < 200; ++trial) {
    lm::Config c = lm::paper_config();
    c.tick_ms = static_cast<uint16_t>(1 + u8(rng));
    c.avoid_pwm = static_cast<uint8_t>(u8(rng));
    c.avoid_turn_pwm = static_cast<uint8_t>(u8(rng));
    c.recover_pwm = static_cast<uint8_t>(u8(rng));
    c.search_pwm = static_cast<uint8_t>(u8(rng));
    c.recover_ms = static_cast<uint16_t>(u16(rng));
    c.recover_start_radius_mm = static_cast<uint16_t>(u16(rng));
    c.recover_radius_mm = static_cast<uint16_t>(u16(rng));
    c.wheel_track_mm = static_cast<uint16_t>(u16(rng));
    auto fp = make_fsm(static_cast<State>(st(rng)), c);
  auto& f = *fp;
    for (int k = 0; k < 400; ++k) {
      const lm::FsmOutput out =
          f.step(line(coin(rng), static_cast<uint8_t>(coin(rng) * u8(rng) % 8), static_cast<int16_t>(e(rng))));
      ASSERT_GE(out.command.left_pwm, -255);
      ASSERT_LE(out.command.left_pwm, 255);
      ASSERT_GE(out.command.right_pwm, -255);
      ASSERT_LE(out.command.right_pwm, 255);
    }
  }
}

}  // namespace
