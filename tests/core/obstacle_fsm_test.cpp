#include "core/obstacle_fsm.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <random>
#include <vector>

namespace {

using lm::State;

// near: the debounce's count; clear: the latest ping measured and not near.
lm::FsmInputs line(bool seen = true, uint8_t near = 0, int16_t e = 0, bool clear = false) {
  return {seen, e, near, clear};
}

// An FSM that owns its configuration and robot (the FSM itself only keeps references).
struct Fsm : lm::ObstacleFsm {
  lm::Config cfg;
  lm::Robot body;
  Fsm(const lm::Config& c, const lm::Robot& r) : cfg(c), body(r) {}
  Fsm(const Fsm&) = delete;
};

// The nominal robot (nominal_robot()) turns the paper's manoeuvre into the
// paper's durations at 50 ms: brake 1 s = 20 ticks, reverse 124 mm at PWM 100
// = 10 ticks (0.5 s), turn 90 deg at PWM 54 = 20 ticks (1 s), forward 100 mm
// = 8 ticks (0.4 s): 58 ticks.
std::unique_ptr<Fsm> make_fsm(State s, const lm::Config& cfg = lm::paper_config(),
                              const lm::Robot& robot = lm::nominal_robot()) {
  auto f = std::make_unique<Fsm>(cfg, robot);
  f->configure(f->cfg, f->body);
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

// Runs until the FSM gives up or max ticks pass; returns ticks spent, *out the last output.
int ticks_until_giving_up(lm::ObstacleFsm& f, const lm::FsmInputs& in, lm::FsmOutput* out, int max = 10000) {
  for (int k = 1; k <= max; ++k)
    if ((*out = f.step(in)).gave_up != lm::GiveUp::None) return k;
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

// RETURN spins right (deg), PASS drives on (mm): 90 deg at PWM 54 = 20 ticks,
// 200 mm at PWM 100 = 16 ticks on the nominal robot.
TEST(ObstacleFsm, AvoidWithBypassPhases) {
  lm::Config c = lm::paper_config();
  c.avoid_return_deg = 90;
  c.avoid_pass_mm = 200;
  auto fp = make_fsm(State::Avoid, c);
  auto& f = *fp;
  for (int k = 0; k < 58; ++k) f.step(line(false));
  EXPECT_EQ(f.avoid_phase(), lm::AvoidPhase::Aside);
  lm::FsmOutput out = f.step(line(false));
  EXPECT_EQ(f.avoid_phase(), lm::AvoidPhase::Return);
  EXPECT_EQ(out.command, (lm::MotorCommand{c.avoid_turn_pwm, static_cast<int16_t>(-c.avoid_turn_pwm), false}));
  for (int k = 0; k < 19; ++k) f.step(line(false));
  out = f.step(line(false));
  EXPECT_EQ(f.avoid_phase(), lm::AvoidPhase::Pass);
  EXPECT_EQ(out.command, (lm::MotorCommand{100, 100, false}));
  EXPECT_EQ(ticks_until_leaving(f, line(false)), 16);
  EXPECT_EQ(f.state(), State::Recover);
}

// ALIGN (align_deg 45, as docs/configurations.md advises at PWM 255): after the brake the robot turns toward the
// line the estimate reports (e > 0: left) until it is between the sensors
// (e == 0) or has crossed to the other side, then REVERSE. At most 45 deg at
// turn_pwm 54 on the nominal robot: 25 ticks at 20 ms.
TEST(ObstacleFsm, AlignTurnsTowardTheLineAfterTheBrake) {
  struct Case { int16_t e_after_brake; int16_t e_later; int ticks; lm::MotorCommand cmd; };
  const Case cases[] = {
      {300, 0, 4, {-54, 54, false}},        // line left: spin left until it is between the sensors
      {-1000, -200, 25, {54, -54, false}},  // lost right: spin right; still right after 45 deg
      {500, -300, 4, {-54, 54, false}},     // crossed to the other side: done
  };
  lm::Config cfg = lm::tuned_config();
  cfg.avoid_align_deg = 45;
  cfg.avoid_turn_pwm = 54;  // the ticks below are at this duty
  for (const auto& c : cases) {
    auto fp = make_fsm(State::Avoid, cfg);
    auto& f = *fp;
    for (int k = 0; k < 15; ++k) ASSERT_EQ(f.step(line(true, 0, c.e_after_brake)).command, lm::kBrake) << k;
    int k = 0;
    for (; k < 100; ++k) {
      const lm::FsmOutput out = f.step(line(true, 0, k < 4 ? c.e_after_brake : c.e_later));
      if (f.avoid_phase() != lm::AvoidPhase::Align) break;
      ASSERT_EQ(out.command, c.cmd) << c.e_after_brake << " tick " << k;
    }
    EXPECT_EQ(k, c.ticks) << c.e_after_brake;  // ALIGN's ticks
    EXPECT_EQ(f.avoid_phase(), lm::AvoidPhase::Reverse) << c.e_after_brake;
  }
}

// The line between the sensors at the end of the brake: no ALIGN at all; and
// align_deg 0 (the paper's, and tuned's default) never aligns.
TEST(ObstacleFsm, NoAlignWhenCentredOrForThePaper) {
  lm::Config cfg = lm::tuned_config();
  cfg.avoid_align_deg = 45;
  auto tuned = make_fsm(State::Avoid, cfg);
  for (int k = 0; k < 16; ++k) tuned->step(line(true, 0, 0));
  EXPECT_EQ(tuned->avoid_phase(), lm::AvoidPhase::Reverse);
  auto paper = make_fsm(State::Avoid, lm::paper_config());
  for (int k = 0; k < 21; ++k) paper->step(line(true, 0, 400));
  EXPECT_EQ(paper->avoid_phase(), lm::AvoidPhase::Reverse);
  auto shipped = make_fsm(State::Avoid, lm::tuned_config());
  for (int k = 0; k < 16; ++k) shipped->step(line(true, 0, 400));
  EXPECT_EQ(shipped->avoid_phase(), lm::AvoidPhase::Reverse);
}

// Phase lengths from the robot model, for the tuned manoeuvre at 20 ms on the
// nominal robot: stop 300 ms, reverse 80 mm, turn 90 deg, aside 280 mm,
// return 90 deg, pass 550 mm.
TEST(ObstacleFsm, TunedManoeuvrePhaseTicks) {
  auto fp = make_fsm(State::Avoid, lm::tuned_config());
  auto& f = *fp;
  struct Phase { lm::AvoidPhase phase; int ticks; lm::MotorCommand cmd; };
  const Phase phases[] = {
      {lm::AvoidPhase::Stop, 15, lm::kBrake},
      {lm::AvoidPhase::Reverse, 16, {-100, -100, false}},
      {lm::AvoidPhase::Turn, 35, {-70, 70, false}},  // turn_pwm 70: one turn in 2781 ms (nominal spin_slow_ms)
      {lm::AvoidPhase::Aside, 57, {100, 100, false}},
      {lm::AvoidPhase::Return, 35, {70, -70, false}},
      {lm::AvoidPhase::Pass, 112, {100, 100, false}},
  };
  for (const auto& p : phases) {
    for (int k = 0; k < p.ticks; ++k) {
      const lm::FsmOutput out = f.step(line(false));
      ASSERT_EQ(out.state, State::Avoid);
      ASSERT_EQ(f.avoid_phase(), p.phase) << lm::avoid_phase_name(p.phase) << " tick " << k;
      ASSERT_EQ(out.command, p.cmd) << lm::avoid_phase_name(p.phase) << " tick " << k;
    }
  }
  EXPECT_EQ(f.step(line(false)).state, State::Recover);
}

// A robot that turns twice as fast takes half the ticks for the angles; its
// wheels go twice as fast too, so the distances take half as long as well.
TEST(ObstacleFsm, FasterRobotShortensTheManoeuvre) {
  lm::Robot fast = lm::nominal_robot();
  fast.spin_slow_ms = static_cast<uint16_t>(fast.spin_slow_ms / 2);
  fast.spin_fast_ms = static_cast<uint16_t>(fast.spin_fast_ms / 2);
  auto fp = make_fsm(State::Avoid, lm::paper_config(), fast);
  auto& f = *fp;
  // The brake is in ms (20 ticks, unchanged); 124 mm, 90 deg, 100 mm; then RECOVER.
  EXPECT_EQ(ticks_until_leaving(f, line(false)), 20 + 5 + 10 + 4 + 1);
}

// Straight phases (and the spiral) are trimmed by the robot's trim; spins are not.
TEST(ObstacleFsm, StraightPhasesAreTrimmed) {
  lm::Robot r = lm::nominal_robot();
  r.trim_permille = 100;  // the right wheel must run 10 % faster than the left
  auto fp = make_fsm(State::Avoid, lm::paper_config(), r);
  auto& f = *fp;
  for (int k = 0; k < 20; ++k) f.step(line(false));
  EXPECT_EQ(f.step(line(false)).command, (lm::MotorCommand{-95, -105, false}));  // reverse
  for (int k = 0; k < 9; ++k) f.step(line(false));
  EXPECT_EQ(f.step(line(false)).command, (lm::MotorCommand{-54, 54, false}));  // turn: not trimmed
  for (int k = 0; k < 19; ++k) f.step(line(false));
  EXPECT_EQ(f.step(line(false)).command, (lm::MotorCommand{95, 105, false}));  // aside
  EXPECT_EQ(&f.robot(), &fp->body);
}

TEST(ObstacleFsm, ZeroLengthPhasesAreSkipped) {
  lm::Config c = lm::paper_config();
  c.avoid_reverse_mm = 0;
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
  EXPECT_EQ(ticks_until_giving_up(f, line(false), &out), 41);
  EXPECT_EQ(out.gave_up, lm::GiveUp::LineLost);
  EXPECT_EQ(out.state, State::Search);
  EXPECT_EQ(out.command, lm::kCoast);
  // Without a timeout (paper) it spins forever.
  auto gp = make_fsm(State::Search);
  auto& g = *gp;
  for (int i = 0; i < 5000; ++i) ASSERT_EQ(g.step(line(false)).gave_up, lm::GiveUp::None);
}

// Row 12: AVOID entered once more than avoid_tries, with no clear ping while
// following in between: the motors stop and the FSM gives up (obstacle).
TEST(ObstacleFsm, Row12_GiveUpOnTheEntryOfTheThirdTry) {
  lm::Config c = lm::paper_config();
  c.avoid_tries = 2;
  auto fp = make_fsm(State::Avoid, c);
  auto& f = *fp;
  lm::FsmOutput out{};
  // Two whole manoeuvres (the first entered by start), then the third entry.
  EXPECT_EQ(ticks_until_giving_up(f, line(true, 1), &out), 58 + 58 + 1);
  EXPECT_EQ(out.gave_up, lm::GiveUp::Obstacle);
  EXPECT_EQ(out.state, State::Avoid);
  EXPECT_TRUE(out.entered);
  EXPECT_FALSE(out.follow);
  EXPECT_EQ(out.command, lm::kCoast);
  EXPECT_EQ(f.avoid_tries(), 3);
  // It stays given up.
  EXPECT_EQ(f.step(line(true, 1)).gave_up, lm::GiveUp::Obstacle);
  // Without a limit (paper) it tries for ever.
  auto gp = make_fsm(State::Avoid);
  for (int i = 0; i < 2000; ++i) ASSERT_EQ(gp->step(line(true, 1)).gave_up, lm::GiveUp::None);
}

// Tries count AVOID entries: AVOID -> RECOVER -> FOLLOW -> DETECT -> AVOID keeps
// counting; a clear ping once FOLLOW has lasted kClearMs starts the count
// again. A clear ping sooner does not: back on the line before the box (the
// manoeuvre fell short), the robot meets it again within a second or two.
TEST(ObstacleFsm, TriesStartAgainOnAClearPingAfterClearMsOfFollowing) {
  lm::Config c = lm::paper_config();
  c.avoid_tries = 1;
  const int clear_ticks = lm::ObstacleFsm::kClearMs / c.tick_ms;
  struct Case { int follow_ticks; bool clear_ping; bool again; };
  const Case cases[] = {{0, false, false}, {1, true, false}, {clear_ticks - 2, true, false},
                        {clear_ticks - 1, true, true}, {clear_ticks + 50, false, false}, {clear_ticks + 50, true, true}};
  for (const Case& k : cases) {
    auto fp = make_fsm(State::Avoid, c);
    auto& f = *fp;
    ASSERT_EQ(ticks_until_leaving(f, line(false, 0)), 59);  // manoeuvre done, clear: RECOVER
    ASSERT_EQ(f.step(line(true, 0, 100)).state, State::Follow);
    for (int i = 0; i < k.follow_ticks; ++i) ASSERT_EQ(f.step(line(true)).state, State::Follow);
    ASSERT_EQ(f.avoid_tries(), 1);
    f.step(line(true, 0, 0, k.clear_ping));
    EXPECT_EQ(f.avoid_tries(), k.again ? 0 : 1) << k.follow_ticks << " " << k.clear_ping;
    ASSERT_EQ(f.step(line(true, 3)).state, State::Detect);
    const lm::FsmOutput out = f.step(line(true, 5));
    ASSERT_EQ(out.state, State::Avoid);
    EXPECT_EQ(out.gave_up, k.again ? lm::GiveUp::None : lm::GiveUp::Obstacle) << k.follow_ticks << " " << k.clear_ping;
  }
}

// A clear ping in DETECT does not count (DETECT -> FOLLOW starts FOLLOW's time
// again); start() always starts the count again.
TEST(ObstacleFsm, TriesKeptInDetectResetOnStart) {
  lm::Config c = lm::paper_config();
  c.avoid_tries = 1;
  auto fp = make_fsm(State::Avoid, c);
  auto& f = *fp;
  f.start(State::Detect);
  EXPECT_EQ(f.avoid_tries(), 0);
  f.start(State::Avoid);
  EXPECT_EQ(f.avoid_tries(), 1);
  ticks_until_leaving(f, line(false, 0));
  f.step(line(true));
  for (int i = 0; i < 200; ++i) f.step(line(true));
  ASSERT_EQ(f.step(line(true, 3)).state, State::Detect);
  f.step(line(true, 3, 0, true));  // DETECT, a clear ping (window mode: near still counted)
  EXPECT_EQ(f.avoid_tries(), 1);
  ASSERT_EQ(f.step(line(true, 0)).state, State::Follow);  // near 0: back to FOLLOW, its time from 0
  f.step(line(true, 0, 0, true));
  EXPECT_EQ(f.avoid_tries(), 1);
  f.start(State::Follow);
  EXPECT_EQ(f.avoid_tries(), 0);
}

TEST(ObstacleFsm, ObstacleHasPriorityOverLineLoss) {
  auto fp = make_fsm(State::Follow);
  auto& f = *fp;
  for (int i = 0; i < 10; ++i) f.step(line(false));
  EXPECT_EQ(f.step(line(false, 3)).state, State::Detect);
}

// At 10 ms: brake 100, reverse 50 (124 mm at 246 mm/s, rounded), turn 100
// (90 deg at 90 deg/s), forward 41 (100 mm), then RECOVER.
TEST(ObstacleFsm, DurationsScaleWithTickPeriod) {
  lm::Config c = lm::paper_config();
  c.tick_ms = 10;
  auto fp = make_fsm(State::Avoid, c);
  auto& f = *fp;
  EXPECT_EQ(ticks_until_leaving(f, line(false)), 100 + 50 + 100 + 41 + 1);
}

// The tuned detection (one near ping: DETECT; two: AVOID) through the same rows.
TEST(ObstacleFsm, TunedCountsDetectOnOneConfirmOnTwo) {
  lm::Config c = lm::paper_config();
  c.detect_samples = 1;
  c.confirm_samples = 1;
  auto fp = make_fsm(State::Follow, c);
  auto& f = *fp;
  EXPECT_EQ(f.step(line(true, 0)).state, State::Follow);
  EXPECT_EQ(f.step(line(true, 1)).state, State::Detect);
  EXPECT_EQ(f.step(line(true, 1)).state, State::Detect);
  EXPECT_EQ(f.step(line(true, 2)).state, State::Avoid);
}

// Row 4 keeps the lost count: DETECT -> FOLLOW does not restart it. (A tick
// that changes state on the obstacle rows does not count a lost sample.)
TEST(ObstacleFsm, DetectBackToFollowKeepsTheLostCount) {
  auto fp = make_fsm(State::Follow);
  auto& f = *fp;
  for (int i = 0; i < 5; ++i) f.step(line(false));
  ASSERT_EQ(f.step(line(false, 3)).state, State::Detect);
  ASSERT_EQ(f.step(line(false, 0)).state, State::Follow);
  EXPECT_EQ(f.lost_count(), 5);
  for (int i = 0; i < 5; ++i) ASSERT_EQ(f.step(line(false)).state, State::Follow);
  EXPECT_EQ(f.step(line(false)).state, State::Search);  // the 11th counted lost sample
}

TEST(ObstacleFsm, StateNames) {
  EXPECT_STREQ(lm::state_text(State::Follow), "FOLLOW");
  EXPECT_STREQ(lm::state_text(State::Search), "SEARCH");
}

TEST(ObstacleFsm, AvoidPhaseNames) {
  struct Case { lm::AvoidPhase p; const char* name; };
  const Case cases[] = {{lm::AvoidPhase::Stop, "stop"},     {lm::AvoidPhase::Align, "align"},
                        {lm::AvoidPhase::Reverse, "reverse"},
                        {lm::AvoidPhase::Turn, "turn"},     {lm::AvoidPhase::Aside, "aside"},
                        {lm::AvoidPhase::Return, "return"}, {lm::AvoidPhase::Pass, "pass"},
                        {lm::AvoidPhase::Done, "done"}};
  for (const auto& c : cases) EXPECT_STREQ(lm::avoid_phase_name(c.p), c.name);
}

// spin(): both wheels opposite, left = counter-clockwise.
TEST(ObstacleFsm, SpinTable) {
  struct Case { bool left; uint8_t pwm; lm::MotorCommand cmd; };
  const Case cases[] = {{true, 100, {-100, 100, false}},
                        {false, 100, {100, -100, false}},
                        {true, 255, {-255, 255, false}},
                        {false, 0, {0, 0, false}}};
  for (const auto& c : cases) EXPECT_EQ(lm::spin(c.left, c.pwm), c.cmd) << c.left << " " << int(c.pwm);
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
    c.avoid_reverse_mm = static_cast<uint16_t>(u16(rng) % 500);
    c.avoid_turn_deg = static_cast<uint16_t>(u16(rng) % 360);
    c.avoid_aside_mm = static_cast<uint16_t>(u16(rng) % 500);
    c.avoid_return_deg = static_cast<uint16_t>(u16(rng) % 360);
    c.avoid_pass_mm = static_cast<uint16_t>(u16(rng) % 500);
    c.avoid_tries = static_cast<uint8_t>(u8(rng) % 4);
    lm::Robot r = lm::nominal_robot();
    // Within the firmware's ranges (track 50..500 mm, turns 0.5..10 s), the two
    // duties at least 30 apart.
    r.wheel_track_mm = static_cast<uint16_t>(50 + u16(rng) % 451);
    r.trim_permille = static_cast<int16_t>(u16(rng) % 1001 - 500);
    r.spin_slow_ms = static_cast<uint16_t>(500 + u16(rng) % 9501);
    r.spin_fast_ms = static_cast<uint16_t>(500 + u16(rng) % 9501);
    r.cal_pwm = static_cast<uint8_t>(20 + u8(rng) % 100);
    r.cal_fast_pwm = static_cast<uint8_t>(r.cal_pwm + 30 + u8(rng) % 100);
    auto fp = make_fsm(static_cast<State>(st(rng)), c, r);
    auto& f = *fp;
    for (int k = 0; k < 400; ++k) {
      const lm::FsmOutput out =
          f.step(line(coin(rng), static_cast<uint8_t>(coin(rng) * u8(rng) % 8), static_cast<int16_t>(e(rng)),
                      coin(rng) != 0));
      ASSERT_GE(out.command.left_pwm, -255);
      ASSERT_LE(out.command.left_pwm, 255);
      ASSERT_GE(out.command.right_pwm, -255);
      ASSERT_LE(out.command.right_pwm, 255);
    }
  }
}

}  // namespace

// Row 13 (watch on): the obstacle still near when the turn away from it is
// done is not a box ahead but a sonar stuck on a near reading: give up (sonar)
// at once, beside the line, instead of a second manoeuvre from off the line.
// The paper's timings: brake 20 + reverse 10 + turn 20 ticks, then the check.
TEST(ObstacleFsm, Row13_StillNearAfterTheTurnGivesUpSonar) {
  lm::Config c = lm::paper_config();
  c.watch = 1;
  auto fp = make_fsm(State::Avoid, c);
  lm::FsmOutput out{};
  EXPECT_EQ(ticks_until_giving_up(*fp, line(true, 5), &out), 51);
  EXPECT_EQ(out.gave_up, lm::GiveUp::Sonar);
  EXPECT_EQ(out.command, lm::kCoast);
  EXPECT_EQ(fp->avoid_phase(), lm::AvoidPhase::Turn);
  // Clear by the end of the turn: the manoeuvre goes on to RECOVER.
  auto gp = make_fsm(State::Avoid, c);
  for (int k = 0; k < 40; ++k) ASSERT_EQ(gp->step(line(false, 5)).gave_up, lm::GiveUp::None);
  EXPECT_EQ(ticks_until_leaving(*gp, line(false, 0)), 59 - 40);
  EXPECT_EQ(gp->state(), State::Recover);
  // Watch off (paper): no such check, the manoeuvre runs on.
  auto hp = make_fsm(State::Avoid);
  for (int k = 0; k < 2000; ++k) ASSERT_EQ(hp->step(line(true, 5)).gave_up, lm::GiveUp::None);
}
