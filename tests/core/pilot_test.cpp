#include "core/pilot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "spin_sim.h"

namespace {

using lm::State;
using lm::Stop;

const lm::Calibration& cal() {
  static const lm::Calibration c{{100, 900}, {100, 900}};
  return c;
}

// A pilot with its own configuration and robot (the pilot keeps references).
// Bursts of five samples carry a few LSB of noise, as a live sensor's do (the
// median of the burst is the value), so the sensor watch sees a working sensor.
struct Rig {
  lm::Config cfg;
  lm::Robot robot = lm::nominal_robot();
  lm::Pilot pilot;
  explicit Rig(const lm::Config& c) : cfg(c) {
    pilot.configure(cfg, cal(), robot);
    pilot.start(lm::Pilot::Mode::Follow);
  }
  lm::PilotOutputs tick(uint16_t l, uint16_t r, const std::vector<lm::EchoSample>& echoes = {}) {
    static const int kNoise[5] = {0, 2, -2, 1, -1};
    const uint8_t n = pilot.config().samples_per_tick;
    std::vector<uint16_t> ls(n, l), rs(n, r);
    for (uint8_t i = 0; n == 5 && i < n; ++i) {
      ls[i] = static_cast<uint16_t>(l + kNoise[i] < 0 ? 0 : (l + kNoise[i] > 1023 ? 1023 : l + kNoise[i]));
      rs[i] = static_cast<uint16_t>(r + kNoise[(i + 2) % 5] < 0 ? 0 : (r + kNoise[(i + 2) % 5] > 1023 ? 1023 : r + kNoise[(i + 2) % 5]));
    }
    lm::PilotOutputs out{};
    pilot.tick({ls.data(), rs.data(), n, echoes.data(), static_cast<uint8_t>(echoes.size())}, out);
    return out;
  }
  // Ticks the same readings until the pilot stops by itself (or max); -1 if it runs on.
  int ticks_until_stopped(uint16_t l, uint16_t r, const std::vector<lm::EchoSample>& echoes, lm::PilotOutputs* out,
                          int max = 5000) {
    for (int k = 1; k <= max; ++k)
      if ((*out = tick(l, r, echoes)).stopped != Stop::None) return k;
    return -1;
  }
};

lm::EchoSample echo_mm(uint16_t mm) {  // at 20 degC, 1 mm ~ 5.83 us round trip
  return {lm::EchoStatus::Ok, static_cast<uint16_t>(mm * 200000UL / 34321)};
}

// The tuned configuration without the parts a mechanism test is not about.
lm::Config plain_tuned() {
  lm::Config c = lm::tuned_config();
  c.watch = 0;
  return c;
}

TEST(Pilot, TunedSteersTowardTheLine) {
  Rig rig(lm::tuned_config());
  const lm::PilotOutputs out = rig.tick(900, 100);  // line under the left sensor
  EXPECT_EQ(out.state, State::Follow);
  EXPECT_GT(out.line.error_permille, 0);
  EXPECT_LT(out.command.left_pwm, out.command.right_pwm);  // turns left, toward it
  EXPECT_EQ(out.stopped, Stop::None);
  EXPECT_EQ(out.fault, lm::Fault::None);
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
  lm::Config c = plain_tuned();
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
  // Only P: Kp 100 x 0.5. The step 1000 -> 500 would have taken Kd 10 x -0.5 / 0.02 = -250 off.
  EXPECT_EQ(out.u_pwm, 50);
}

TEST(Pilot, MedianOfTheBurstRejectsASpike) {
  const lm::Config c = lm::tuned_config();
  const lm::Robot robot = lm::nominal_robot();
  lm::Pilot p;
  p.configure(c, cal(), robot);
  p.start(lm::Pilot::Mode::Follow);
  const uint16_t l[5] = {100, 1023, 100, 101, 99};
  const uint16_t r[5] = {100, 100, 102, 100, 99};
  lm::PilotOutputs out{};
  p.tick({l, r, 5, nullptr, 0}, out);
  EXPECT_EQ(out.left_filtered, 100);
}

// Tuned: one near ping is DETECT, two of the last three AVOID (the brake).
TEST(Pilot, TunedObstacleSequenceThroughEchoes) {
  Rig rig(lm::tuned_config());
  EXPECT_EQ(rig.tick(340, 100).state, State::Follow);
  EXPECT_EQ(rig.tick(340, 100, {echo_mm(900)}).state, State::Follow);
  EXPECT_EQ(rig.tick(340, 100, {echo_mm(150)}).state, State::Detect);
  const lm::PilotOutputs out = rig.tick(340, 100, {echo_mm(150)});
  EXPECT_EQ(out.state, State::Avoid);
  EXPECT_EQ(out.command, lm::kBrake);
  EXPECT_EQ(out.range.status, lm::RangeStatus::Ok);
  EXPECT_EQ(out.range.distance_mm, 150);
  EXPECT_EQ(rig.pilot.last_range().distance_mm, 150);
}

// A box at an angle that answers every other ping is still braked for: near
// pings among the last three (window), not in a row.
TEST(Pilot, TunedWindowCatchesAnIntermittentEcho) {
  Rig rig(lm::tuned_config());
  EXPECT_EQ(rig.tick(340, 100, {echo_mm(150)}).state, State::Detect);
  EXPECT_EQ(rig.tick(340, 100, {{lm::EchoStatus::NoEcho, 0}}).state, State::Detect);
  EXPECT_EQ(rig.tick(340, 100, {echo_mm(150)}).state, State::Avoid);
}

// The paper's debounce: 3 near pings in a row for DETECT, 2 more for AVOID.
TEST(Pilot, PaperObstacleSequenceThroughEchoes) {
  lm::Config c = plain_tuned();
  c.detect_samples = 3;
  c.confirm_samples = 2;
  c.near_window = 0;
  Rig rig(c);
  rig.tick(340, 100);
  const State expected[] = {State::Follow, State::Follow, State::Detect, State::Detect, State::Avoid};
  for (const State s : expected) EXPECT_EQ(rig.tick(340, 100, {echo_mm(150)}).state, s);
}

TEST(Pilot, TwoEchoesInOneTickCountTwice) {
  lm::Config c = plain_tuned();
  c.detect_samples = 3;
  c.near_window = 0;
  Rig rig(c);
  rig.tick(340, 100);
  rig.tick(340, 100, {echo_mm(150), echo_mm(150)});
  EXPECT_EQ(rig.pilot.obstacle_count(), 2);
  EXPECT_EQ(rig.tick(340, 100, {echo_mm(150)}).state, State::Detect);
}

// No echo, or a StuckHigh between answered pings, never stops the following.
TEST(Pilot, NoEchoNeverStopsFollowing) {
  Rig rig(lm::tuned_config());
  rig.tick(340, 100);
  for (int i = 0; i < 100; ++i) {
    const lm::PilotOutputs out =
        rig.tick(340, 100, {{i % 2 ? lm::EchoStatus::NoEcho : lm::EchoStatus::StuckHigh, 0}});
    ASSERT_EQ(out.state, State::Follow);
    ASSERT_EQ(out.stopped, Stop::None) << i;
    ASSERT_GT(out.command.left_pwm + out.command.right_pwm, 0);
  }
}

TEST(Pilot, StoppedPilotCoastsButStillReads) {
  const lm::Config c = lm::tuned_config();
  const lm::Robot robot = lm::nominal_robot();
  lm::Pilot p;
  p.configure(c, cal(), robot);
  EXPECT_FALSE(p.running());
  EXPECT_EQ(p.mode(), lm::Pilot::Mode::Idle);
  const uint16_t l[5] = {900, 900, 900, 900, 900};
  lm::PilotOutputs out{};
  p.tick({l, l, 5, nullptr, 0}, out);
  EXPECT_EQ(out.shown, lm::RunState::Idle);
  EXPECT_EQ(out.command, lm::kCoast);
  EXPECT_EQ(out.left_filtered, 900);
  EXPECT_EQ(out.fault, lm::Fault::None);  // the watch only runs while running
}

// SEARCH times out: 15 ticks between (kStartMs, never seen), SEARCH on the
// 26th lost tick (more than 25), then 50 ticks (1 s) of spin.
TEST(Pilot, SearchTimeoutStopsThePilot) {
  lm::Config c = plain_tuned();
  c.search_timeout_ms = 1000;
  Rig rig(c);
  lm::PilotOutputs out{};
  EXPECT_EQ(rig.ticks_until_stopped(100, 100, {}, &out), 15 + 26 + 50);
  EXPECT_EQ(out.stopped, Stop::LineLost);
  EXPECT_FALSE(rig.pilot.running());
  EXPECT_EQ(out.command, lm::kCoast);
  EXPECT_EQ(out.shown, lm::RunState::Idle);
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

// gain_ref_pwm > 0: Kp and Ki scale with base_pwm / gain_ref_pwm (the same
// steering per distance travelled); Kd does not. 0: the gains as set.
TEST(Pilot, GainsScaleWithSpeed) {
  struct Case { uint8_t base, ref; int16_t u; };
  // e = 0.5 on the first tick: only P, Kp 100 at the reference speed -> 50.
  const Case cases[] = {{150, 150, 50}, {75, 150, 25}, {225, 150, 75}, {100, 200, 25}, {75, 0, 50}, {255, 0, 50}};
  for (const auto& c : cases) {
    lm::Config cfg = plain_tuned();
    cfg.base_pwm = c.base;
    cfg.gain_ref_pwm = c.ref;
    cfg.turn_slowdown_pct = 0;
    Rig rig(cfg);
    const lm::PilotOutputs out = rig.tick(900, 100);
    ASSERT_EQ(out.line.error_permille, 500);
    EXPECT_EQ(out.u_pwm, c.u) << int(c.base) << " / " << int(c.ref);
    EXPECT_EQ(out.command, lm::mix(c.base, c.u, true, 0));
  }
  // The derivative is not scaled: Kd 10 over a 0.4 step in 20 ms is -200 at any speed.
  for (const uint8_t base : {75, 150, 225}) {
    lm::Config cfg = plain_tuned();
    cfg.kp_milli = 0;
    cfg.ki_milli = 0;
    cfg.base_pwm = base;
    Rig rig(cfg);
    ASSERT_EQ(rig.tick(500, 100).line.error_permille, 250);
    const lm::PilotOutputs out = rig.tick(100, 340);
    ASSERT_EQ(out.line.error_permille, -150);
    EXPECT_EQ(out.u_pwm, -200) << int(base);
  }
}

// The integral term scales too: Ki 10 at half speed integrates half as fast.
TEST(Pilot, IntegralScalesWithSpeed) {
  int16_t u[2] = {0, 0};
  const uint8_t bases[2] = {150, 75};
  for (int i = 0; i < 2; ++i) {
    lm::Config cfg = plain_tuned();
    cfg.kp_milli = 0;
    cfg.kd_milli = 0;
    cfg.base_pwm = bases[i];
    Rig rig(cfg);
    for (int k = 0; k < 50; ++k) u[i] = rig.tick(500, 100).u_pwm;  // e = 0.25 for 1 s
  }
  EXPECT_NEAR(u[0], 10 * 0.25 * 1.0, 1);  // Ki 10 x 0.25 x 1 s
  EXPECT_NEAR(u[1], u[0] / 2.0, 1);
}

// A sensor fault stops the pilot: Stop::Fault, the fault named, the motors off.
TEST(Pilot, FaultStopsThePilot) {
  struct Case { uint16_t l, r; lm::Fault fault; int ticks; };
  const Case cases[] = {{1023, 340, lm::Fault::LeftRail, 12}, {340, 0, lm::Fault::RightRail, 12}};
  for (const auto& c : cases) {
    Rig rig(lm::tuned_config());
    lm::PilotOutputs out{};
    EXPECT_EQ(rig.ticks_until_stopped(c.l, c.r, {}, &out, 500), c.ticks);
    EXPECT_EQ(out.stopped, Stop::Fault);
    EXPECT_EQ(out.fault, c.fault);
    EXPECT_EQ(out.command, lm::kCoast);
    EXPECT_FALSE(rig.pilot.running());
    EXPECT_EQ(rig.pilot.shown(), lm::RunState::Idle);
  }
  // watch 0 (the paper): no watch.
  lm::Config paper = lm::tuned_config();
  paper.watch = 0;
  Rig rig(paper);
  lm::PilotOutputs out{};
  EXPECT_EQ(rig.ticks_until_stopped(1023, 340, {}, &out, 500), -1);
}

// The sonar's faulted pings reach the watch: 10 in a row with no response.
TEST(Pilot, SilentSonarIsAFault) {
  Rig rig(lm::tuned_config());
  lm::PilotOutputs out{};
  EXPECT_EQ(rig.ticks_until_stopped(340, 100, {{lm::EchoStatus::NoResponse, 0}}, &out, 100), 10);
  EXPECT_EQ(out.stopped, Stop::Fault);
  EXPECT_EQ(out.fault, lm::Fault::Sonar);
}

// SEARCH spins: a sensor that does not change while its partner sweeps the
// floor's shades (white all along: the line stays lost) is stuck.
TEST(Pilot, StuckSensorWhileSearchingIsAFault) {
  Rig rig(lm::tuned_config());
  const uint16_t flat[5] = {80, 81, 80, 81, 80};  // quiet, but alive (not the flat rule's)
  const uint16_t pale[5] = {290, 290, 290, 290, 290};  // 24 % black: not the line
  lm::PilotOutputs out{};
  int k = 0;
  for (; k < 1000 && out.stopped == Stop::None; ++k) rig.pilot.tick({flat, (k / 5) % 2 ? pale : flat, 5, nullptr, 0}, out);
  EXPECT_EQ(out.stopped, Stop::Fault);
  EXPECT_EQ(out.fault, lm::Fault::LeftStuck);
  EXPECT_EQ(k, 15 + 26 + 47);  // SEARCH entered on tick 41 turns from then: the 48th turning tick
}

// A sonar stuck on a near reading (150 mm whatever the robot does): the
// first AVOID turns away (brake 15, reverse 16, turn 35 ticks) and, the
// obstacle still "ahead", stops with a fault (obstacle_fsm.h, row 13).
TEST(Pilot, NearReadingAfterTurningAwayIsASonarFault) {
  Rig rig(lm::tuned_config());
  lm::PilotOutputs out{};
  // DETECT on tick 1; AVOID from tick 2 (its first brake tick) to 67; seen on 68.
  EXPECT_EQ(rig.ticks_until_stopped(340, 100, {echo_mm(150)}, &out), 1 + 15 + 16 + 35 + 1);
  EXPECT_EQ(out.stopped, Stop::Fault);
  EXPECT_EQ(out.fault, lm::Fault::SonarNear);
  EXPECT_EQ(out.command, lm::kCoast);
  EXPECT_FALSE(rig.pilot.running());
}

// With ALIGN on (align_deg 45) the same fault comes 17 ticks later: the held
// readings keep the line left of centre, so ALIGN turns its whole 45 degrees
// (the estimator, not forgotten until ALIGN is done, still knows the side).
TEST(Pilot, AlignRunsBetweenTheBrakeAndTheReverse) {
  lm::Config c = lm::tuned_config();
  c.avoid_align_deg = 45;
  Rig rig(c);
  lm::PilotOutputs out{};
  EXPECT_EQ(rig.ticks_until_stopped(340, 100, {echo_mm(150)}, &out), 1 + 15 + 17 + 16 + 35 + 1);
  EXPECT_EQ(out.fault, lm::Fault::SonarNear);
}

// An obstacle that stays: AVOID twice (tuned avoid_tries 2), and the third
// entry stops the pilot (Stop::Obstacle). The tuned manoeuvre on the nominal
// robot is 270 ticks (obstacle_fsm_test.cpp, TunedManoeuvrePhaseTicks). With
// the watch off: a constant echo is otherwise a sonar fault (test above).
TEST(Pilot, AvoidGivesUpAfterTries) {
  lm::Config c = lm::tuned_config();
  c.watch = 0;
  Rig rig(c);
  lm::PilotOutputs out{};
  // DETECT on tick 1, AVOID on tick 2, then two manoeuvres.
  EXPECT_EQ(rig.ticks_until_stopped(340, 100, {echo_mm(150)}, &out), 2 + 2 * 270);
  EXPECT_EQ(out.stopped, Stop::Obstacle);
  EXPECT_EQ(out.state, State::Avoid);
  EXPECT_EQ(out.command, lm::kCoast);
  EXPECT_EQ(out.fault, lm::Fault::None);
  EXPECT_FALSE(rig.pilot.running());
  EXPECT_EQ(rig.pilot.fsm().avoid_tries(), 3);
}

// shown(): what telemetry and status show, through a run.
TEST(Pilot, ShownFollowsTheRun) {
  Rig rig(lm::tuned_config());
  EXPECT_EQ(rig.pilot.shown(), lm::RunState::Follow);
  struct Step { std::vector<lm::EchoSample> echoes; lm::RunState shown; };
  const Step steps[] = {{{}, lm::RunState::Follow},
                        {{echo_mm(150)}, lm::RunState::Detect},
                        {{echo_mm(150)}, lm::RunState::Avoid}};
  for (const auto& st : steps) {
    const lm::PilotOutputs out = rig.tick(340, 100, st.echoes);
    EXPECT_EQ(out.shown, st.shown);
    EXPECT_EQ(rig.pilot.shown(), st.shown);
  }
  rig.pilot.stop();
  EXPECT_EQ(rig.pilot.shown(), lm::RunState::Idle);
  EXPECT_EQ(rig.tick(340, 100).command, lm::kCoast);
  rig.pilot.start(lm::Pilot::Mode::Tune);
  EXPECT_EQ(rig.pilot.shown(), lm::RunState::Tune);
  EXPECT_EQ(rig.pilot.mode(), lm::Pilot::Mode::Tune);
}

// `tune` through the pilot: the relay drives (u = +-onoff_pwm, mixed at
// base_pwm), the robot weaves, and the result is the relay's. The readings
// give e = 250 sin(2 pi k / 20) as the weighted estimator reads it (a sensor
// that sees less than 250 permille is white: e = 0, between).
TEST(Pilot, TuneThroughThePilot) {
  Rig rig(lm::tuned_config());
  rig.pilot.start(lm::Pilot::Mode::Tune);
  lm::PilotOutputs out{};
  int k = 0;
  for (; k < 2000 && out.stopped == Stop::None; ++k) {
    const double e = 250 * std::sin(2 * 3.14159265358979 * k / 20);
    const uint16_t black = static_cast<uint16_t>(100 + std::lround(std::fabs(e) * 1.6));  // blackness 2|e|
    out = e >= 0 ? rig.tick(black, 100) : rig.tick(100, black);
    if (out.stopped == Stop::None) {
      ASSERT_EQ(out.shown, lm::RunState::Tune);
      ASSERT_EQ(std::abs(out.u_pwm), rig.cfg.onoff_pwm);
      ASSERT_EQ(out.command, lm::mix(rig.cfg.base_pwm, out.u_pwm, true, rig.cfg.turn_slowdown_pct));
    }
  }
  EXPECT_EQ(out.stopped, Stop::TuneDone);
  EXPECT_EQ(out.fault, lm::Fault::None);
  ASSERT_TRUE(rig.pilot.tune().done());
  EXPECT_EQ(rig.pilot.tune().tu_ms(), 400);
  EXPECT_NEAR(rig.pilot.tune().amplitude_permille(), 250, 2);
  EXPECT_NEAR(rig.pilot.tune().ku_milli(), 4.0 * 60 / (3.14159265 * 0.25) * 1000, 2000);
  EXPECT_FALSE(rig.pilot.running());
  EXPECT_EQ(rig.pilot.shown(), lm::RunState::Idle);
}

TEST(Pilot, TuneFailsWhenTheLineIsLost) {
  Rig rig(lm::tuned_config());
  rig.pilot.start(lm::Pilot::Mode::Tune);
  lm::PilotOutputs out{};
  // Both white: between for kStartMs (15 ticks), lost on the 16th.
  EXPECT_EQ(rig.ticks_until_stopped(100, 100, {}, &out), 16);
  EXPECT_EQ(out.stopped, Stop::TuneFailed);
  EXPECT_TRUE(rig.pilot.tune().lost_line());
}

// `cal auto` through the pilot, on the spinning robot of spin_sim.h; the
// straight follows a line whose edge is under the left sensor.
struct AutoCalRig {
  lm::Config cfg = lm::tuned_config();
  lm::Robot robot = lm::nominal_robot();
  lm::Calibration levels = lm::default_calibration();
  lm::Calibrator samples;
  lm::Pilot pilot;
  lm_test::SpinSim sim{3000, 1500};
  lm::PilotOutputs out{};
  int spin_ticks = 0;

  AutoCalRig() { pilot.configure(cfg, levels, robot); }
  // Runs `cal auto` to its end; returns the ticks.
  int run() {
    pilot.start_auto_cal(&samples, &levels, &robot);
    int k = 0;
    for (; k < 3000 && out.stopped == Stop::None; ++k) {
      uint16_t l[5], r[5];
      sim.samples(l, r);
      if (pilot.auto_cal().step() == lm::AutoCal::Step::Straight) {
        for (int i = 0; i < 5; ++i) {  // the line's edge under the left sensor, the right on the floor
          l[i] = static_cast<uint16_t>(340 + i % 3);
          r[i] = static_cast<uint16_t>(lm_test::SpinSim::kWhite + i % 2);
        }
      } else {
        ++spin_ticks;
      }
      pilot.tick({l, r, 5, nullptr, 0}, out);
      if (out.stopped == Stop::None) {
        EXPECT_EQ(out.shown, lm::RunState::Cal) << k;
      }
      sim.drive(out.command, cfg.tick_ms);
    }
    return k;
  }
};

TEST(Pilot, AutoCalThroughThePilot) {
  AutoCalRig rig;
  rig.run();
  EXPECT_EQ(rig.out.stopped, Stop::CalDone);
  EXPECT_EQ(rig.out.fault, lm::Fault::None);
  EXPECT_EQ(rig.pilot.auto_cal().step(), lm::AutoCal::Step::Done);
  EXPECT_NEAR(rig.robot.spin_slow_ms, 3000, 40);
  EXPECT_NEAR(rig.robot.spin_fast_ms, 1500, 40);
  EXPECT_EQ(rig.robot.measured, 1);
  EXPECT_NEAR(rig.levels.left.white, lm_test::SpinSim::kWhite, 1);
  EXPECT_NEAR(rig.levels.right.black, lm_test::SpinSim::kBlack, 1);
  EXPECT_EQ(&rig.pilot.calibration(), &rig.levels);  // it follows with what it measured
  EXPECT_FALSE(rig.pilot.running());
  EXPECT_EQ(rig.pilot.shown(), lm::RunState::Idle);
}

// The straight's trim comes from the controller's output of each tick
// (AutoCal::steered after follow()), not the 0 out.u_pwm starts a tick with.
// Here the line's edge stays under the left sensor for the whole straight (u
// > 0 every tick, about +20 PWM), so the trim must be positive.
TEST(Pilot, AutoCalTrimComesFromTheControllerOutput) {
  AutoCalRig rig;
  rig.run();
  ASSERT_EQ(rig.out.stopped, Stop::CalDone);
  EXPECT_GT(rig.robot.trim_permille, 0);
}

// start() again after a stop by itself: a fresh run (filters, controller, FSM, watch).
TEST(Pilot, StartAgainAfterAFault) {
  Rig rig(lm::tuned_config());
  lm::PilotOutputs out{};
  ASSERT_EQ(rig.ticks_until_stopped(1023, 340, {}, &out, 100), 12);
  rig.pilot.start(lm::Pilot::Mode::Follow);
  EXPECT_TRUE(rig.pilot.running());
  for (int k = 0; k < 5; ++k) out = rig.tick(340, 100);
  EXPECT_EQ(out.stopped, Stop::None);
  EXPECT_EQ(out.left_filtered, 340);
  EXPECT_EQ(out.state, State::Follow);
}

}  // namespace
