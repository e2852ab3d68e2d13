#include "core/auto_cal.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/robot_model.h"
#include "spin_sim.h"

namespace {

using Step = lm::AutoCal::Step;
using lm_test::SpinSim;

// `cal auto` on a simulated robot that spins over a straight line: the
// procedure under test, the robot and line it measures, and what it writes.
struct CalRun {
  lm::Config cfg = lm::tuned_config();
  lm::Robot robot = lm::nominal_robot();
  lm::Calibrator samples;
  lm::Calibration levels = lm::default_calibration();
  lm::AutoCal cal;
  SpinSim sim;
  int ticks = 0;
  lm::AutoCal::Drive last{};

  CalRun(double slow_ms, double fast_ms) : sim(slow_ms, fast_ms, lm::nominal_robot().cal_pwm, lm::nominal_robot().cal_fast_pwm) {}

  void start() { cal.start(cfg, &robot, &samples, &levels); }
  // One tick of the turns: the sim's readings in, its robot driven by the answer.
  lm::AutoCal::Drive tick() {
    uint16_t l[5], r[5];
    sim.samples(l, r);
    last = cal.tick(sim.level(true), sim.level(false), l, r, 5, true);
    sim.drive(last.command, cfg.tick_ms);
    ++ticks;
    return last;
  }
  // One tick of the straight: the line seen or not, the wheel duties the
  // controller gave (u steers right: the left wheel faster).
  lm::AutoCal::Drive straight(int16_t u, bool seen = true) {
    const int16_t base = cfg.avoid_pwm;
    return straight(lm::MotorCommand{static_cast<int16_t>(base + u), static_cast<int16_t>(base - u), false}, seen);
  }
  // The line on the side the steering turns to (right when the left wheel is faster)...
  lm::AutoCal::Drive straight(const lm::MotorCommand& wheels, bool seen = true) {
    const int16_t e = wheels.left_pwm > wheels.right_pwm ? -300 : wheels.left_pwm < wheels.right_pwm ? 300 : 0;
    return straight(wheels, seen, e);
  }
  // ...or where e_permille says.
  lm::AutoCal::Drive straight(const lm::MotorCommand& wheels, bool seen, int16_t e_permille) {
    last = cal.tick(400, 150, nullptr, nullptr, 0, seen);
    if (last.follow) cal.steered(wheels, e_permille);
    return last;
  }
  // start(), then both turns: the step they end in (Straight when all went well).
  Step turns() {
    start();
    run_while(Step::Fast);
    run_while(Step::Slow);
    return cal.step();
  }
  // Ticks until the step is no longer s (or max); -1 if it stays.
  int run_while(Step s, int max = 5000) {
    for (int k = 1; k <= max; ++k) {
      tick();
      if (cal.step() != s) return k;
    }
    return -1;
  }
};

// The fast turn spins right at cal_fast_pwm, then the slow one left at
// cal_pwm (it ends the spinning: nearest the line).
TEST(AutoCal, TurnsRightFastThenLeftSlow) {
  CalRun run(3000, 1500);
  run.start();
  EXPECT_EQ(run.cal.step(), Step::Fast);
  EXPECT_TRUE(run.cal.running());
  lm::AutoCal::Drive d = run.tick();
  EXPECT_FALSE(d.follow);
  EXPECT_EQ(d.command, (lm::MotorCommand{140, -140, false}));
  ASSERT_GT(run.run_while(Step::Fast), 0);
  ASSERT_EQ(run.cal.step(), Step::Slow);
  d = run.tick();
  EXPECT_EQ(d.command, (lm::MotorCommand{-70, 70, false}));
}

// The turn times it measures, for robots slower and faster than the nominal
// one: within two ticks per turn (each crossing is known to a tick).
TEST(AutoCal, MeasuresTheTurnTimes) {
  struct Case { double slow_ms, fast_ms; uint16_t tick_ms; };
  const Case cases[] = {{3000, 1500, 20}, {2781, 1195, 20}, {4000, 2500, 20}, {2000, 900, 20}, {3000, 1500, 10}};
  for (const auto& c : cases) {
    CalRun run(c.slow_ms, c.fast_ms);
    run.cfg.tick_ms = c.tick_ms;
    run.start();
    const int fast = run.run_while(Step::Fast);
    ASSERT_GT(fast, 0) << c.fast_ms;
    EXPECT_NEAR(run.robot.spin_fast_ms, c.fast_ms, 2.0 * c.tick_ms) << c.fast_ms << " at " << c.tick_ms << " ms";
    // It spun at least one turn (both sensors twice over the line) and ended
    // with the robot about aligned with the line, a quarter turn at most.
    EXPECT_GE(fast * c.tick_ms, c.fast_ms);
    EXPECT_LE(std::fabs(run.sim.heading_to_line_deg()), 90.0) << c.fast_ms;
    ASSERT_EQ(run.cal.step(), Step::Slow);
    const int slow = run.run_while(Step::Slow);
    ASSERT_GT(slow, 0) << c.slow_ms;
    EXPECT_GE(slow * c.tick_ms, c.slow_ms / 2) << "armed already: half a turn, each sensor over the line twice";
    EXPECT_NEAR(run.robot.spin_slow_ms, c.slow_ms, 2.0 * c.tick_ms) << c.slow_ms << " at " << c.tick_ms << " ms";
    EXPECT_LE(std::fabs(run.sim.heading_to_line_deg()), 90.0) << c.slow_ms;
    EXPECT_EQ(run.cal.step(), Step::Straight) << lm::cal_status_name(run.cal.check().status);
  }
}

// With the motors' lag (the twin's robots: 0.04-0.15 s) the slow turn starts
// while the robot still turns the other way from the fast one. Timed from that
// first crossing the slow turn measured up to 15 % long, and a phase counted
// from the command ended the spin with the robot turned away from the line.
// Each turn is timed from its second crossings and phased from its first.
TEST(AutoCal, MotorLagNeitherLengthensTheTimingNorMisalignsTheEnd) {
  struct Case { double slow_ms, fast_ms, lag_ms; };
  const Case cases[] = {{3000, 1500, 60}, {2430, 1000, 135}, {2430, 1000, 150}, {4000, 2000, 150}, {2000, 900, 100}};
  for (const auto& c : cases) {
    CalRun run(c.slow_ms, c.fast_ms);
    run.sim.lag_ms = c.lag_ms;
    run.start();
    ASSERT_GT(run.run_while(Step::Fast), 0) << c.lag_ms;
    EXPECT_NEAR(run.robot.spin_fast_ms, c.fast_ms, 2.0 * run.cfg.tick_ms) << c.fast_ms << " lag " << c.lag_ms;
    ASSERT_GT(run.run_while(Step::Slow), 0) << c.lag_ms;
    EXPECT_NEAR(run.robot.spin_slow_ms, c.slow_ms, 2.0 * run.cfg.tick_ms) << c.slow_ms << " lag " << c.lag_ms;
    ASSERT_EQ(run.cal.step(), Step::Straight);
    // It stopped near a crossing in front; the lag carries it on a little.
    for (int k = 0; k < 20; ++k) run.sim.drive(lm::kCoast, run.cfg.tick_ms);
    EXPECT_LE(std::fabs(run.sim.heading_to_line_deg()), 60.0) << c.slow_ms << " lag " << c.lag_ms;
  }
}

// The line's side, not the steering's sign, marks the cycles: between the
// sensors the steering is the integral's, and its sign can flip at any
// heading. Per 14 ticks: 6 with the line right (150/50), 2 between steering
// left (90/110), 2 between steering right (110/90), 4 with the line left
// (50/150): left 1500, right 1300, trim 2000 (1300 - 1500) / 2800 = -142.
TEST(AutoCal, TrimCountsCyclesOfTheLineSideNotOfTheSteering) {
  for (const int phase : {0, 3, 7, 9, 12}) {
    CalRun run(3000, 1500);
    ASSERT_EQ(run.turns(), Step::Straight);
    for (int k = 0; k < 1000 && run.cal.running(); ++k) {
      const int t = (k + phase) % 14;
      if (t < 6) run.straight(lm::MotorCommand{150, 50, false}, true, -300);
      else if (t < 8) run.straight(lm::MotorCommand{90, 110, false}, true, 0);
      else if (t < 10) run.straight(lm::MotorCommand{110, 90, false}, true, 0);
      else run.straight(lm::MotorCommand{50, 150, false}, true, 300);
    }
    ASSERT_EQ(run.cal.step(), Step::Done);
    EXPECT_EQ(run.robot.trim_permille, -142) << phase;
  }
}

// The measured timing predicts the robot's turns (robot_model.h): 90 degrees
// at a duty between the two, in ticks, as the true robot would take.
TEST(AutoCal, MeasuredTimingPredictsTurns) {
  CalRun run(3200, 1400);
  ASSERT_EQ(run.turns(), Step::Straight);
  for (const uint8_t pwm : {70, 100, 140}) {
    const double true_ticks = 90 / (run.sim.rate_deg_ms(pwm) * run.cfg.tick_ms);
    EXPECT_NEAR(lm::turn_ticks(run.robot, 90, pwm, run.cfg.tick_ms), true_ticks, 0.03 * true_ticks + 1) << int(pwm);
  }
}

// The levels: each sensor's white and black means from the slow turn's ticks
// near its extremes, verified and written when the slow turn ends.
TEST(AutoCal, WritesVerifiedLevels) {
  CalRun run(3000, 1500);
  run.start();
  run.run_while(Step::Fast);
  EXPECT_EQ(run.samples.white(0).count(), 0) << "the fast turn does not sample";
  EXPECT_EQ(run.levels.left.white, lm::default_calibration().left.white);  // not yet
  run.run_while(Step::Slow);
  ASSERT_EQ(run.cal.step(), Step::Straight);
  EXPECT_EQ(run.cal.check().status, lm::CalStatus::Ok);
  for (const lm::SensorCal& s : {run.levels.left, run.levels.right}) {
    EXPECT_NEAR(s.white, SpinSim::kWhite, 1);
    EXPECT_LE(s.black, SpinSim::kBlack + 2);  // samples within span/16 of the top
    EXPECT_GE(s.black, SpinSim::kBlack - (SpinSim::kBlack - SpinSim::kWhite) / 16);
  }
  for (uint8_t i = 0; i < 2; ++i) {
    EXPECT_GE(run.samples.white(i).count(), lm::AutoCal::limits().samples);
    EXPECT_GE(run.samples.black(i).count(), lm::AutoCal::limits().samples);
  }
  EXPECT_EQ(&run.cal.calibrator(), &run.samples);
  // Entering STRAIGHT: follow the line at avoid_pwm.
  EXPECT_TRUE(run.last.follow);
  EXPECT_EQ(run.last.pwm, run.cfg.avoid_pwm);
}

// STRAIGHT: kStraightMs of following, and the robot is measured. Steady
// duties (no switch of the steering) count from kSettleMs: the trim is
// 2 (right - left) / (left + right), of the duties, in permille.
TEST(AutoCal, StraightGivesTheTrimFromTheWheelDuties) {
  struct Case { int16_t u; int16_t trim; };
  // avoid_pwm 100: left 100 + u, right 100 - u.
  const Case cases[] = {{0, 0}, {-5, 100}, {5, -100}, {-10, 200}, {20, -400}};
  for (const auto& c : cases) {
    CalRun run(3000, 1500);
    ASSERT_EQ(run.turns(), Step::Straight);
    const uint16_t slow_ms = run.robot.spin_slow_ms;
    int k = 0;
    lm::AutoCal::Drive d{};
    for (; k < 1000 && run.cal.running(); ++k) {
      // The first ticks (the robot brought round) are not counted.
      d = run.straight(k < 20 ? static_cast<int16_t>(60) : c.u);
      if (run.cal.running()) {
        ASSERT_TRUE(d.follow);
        ASSERT_EQ(d.pwm, run.cfg.avoid_pwm);
      }
    }
    EXPECT_EQ(k, lm::AutoCal::kStraightMs / run.cfg.tick_ms);  // 200 ticks
    EXPECT_EQ(run.cal.step(), Step::Done);
    EXPECT_FALSE(run.cal.running());
    EXPECT_FALSE(d.follow);
    EXPECT_EQ(d.command, lm::kCoast);
    EXPECT_EQ(run.robot.trim_permille, c.trim) << c.u;
    EXPECT_EQ(run.robot.measured, 1);
    EXPECT_EQ(run.robot.spin_slow_ms, slow_ms);  // the timing stays
  }
}

// On a straight the controller weaves: so many ticks steering right, so many
// left. Only whole cycles give the duties that hold the heading; the straight
// ends part-way through one. Right 8 ticks at 150/50, left 6 at 50/150:
// per cycle left 1500, right 1300, trim 2000 (1300 - 1500) / 2800 = -142.
// Counted from the first switch to the end instead (the last cycle cut part
// way), it would be -156 to -175 for these phases.
TEST(AutoCal, TrimCountsWholeSteeringCycles) {
  for (const int phase : {0, 3, 9}) {
    CalRun run(3000, 1500);
    ASSERT_EQ(run.turns(), Step::Straight);
    for (int k = 0; k < 1000 && run.cal.running(); ++k) {
      const bool right = (k + phase) % 14 < 8;
      run.straight(right ? lm::MotorCommand{150, 50, false} : lm::MotorCommand{50, 150, false});
    }
    ASSERT_EQ(run.cal.step(), Step::Done);
    EXPECT_EQ(run.robot.trim_permille, -142) << phase;
  }
}

// A single switch (not one whole cycle) counts from that switch to the end.
TEST(AutoCal, TrimWithOneSwitchCountsFromIt) {
  CalRun run(3000, 1500);
  ASSERT_EQ(run.turns(), Step::Straight);
  for (int k = 0; k < 1000 && run.cal.running(); ++k)
    run.straight(k < 100 ? lm::MotorCommand{80, 120, false} : lm::MotorCommand{104, 96, false});
  ASSERT_EQ(run.cal.step(), Step::Done);
  EXPECT_EQ(run.robot.trim_permille, -80);  // 2000 (96 - 104) / 200
}

// Samples are taken only once a sensor is armed (after the crossing that set
// its span), in the slow turn, from ticks whose samples all lie within span/16
// of an extreme: the grey readings on the line's edge stay out. With blurred
// edges (the sensor's spot, ~5 mm across) the turn still verifies; the
// black level is within span/16 of the line's.
TEST(AutoCal, BlurredEdgeStillVerifies) {
  for (const double blur_mm : {1.0, 2.5, 4.0}) {
    CalRun run(3000, 1500);
    run.sim.blur_mm = blur_mm;
    run.turns();
    EXPECT_EQ(run.cal.step(), Step::Straight) << blur_mm << ": " << lm::cal_status_name(run.cal.check().status);
    for (uint8_t i = 0; i < 2; ++i) {
      EXPECT_LT(run.samples.black(i).sigma_x10(), 10 * lm::AutoCal::limits().max_sigma_lsb) << blur_mm;
      EXPECT_GE(run.samples.black(i).mean(), SpinSim::kBlack - (SpinSim::kBlack - SpinSim::kWhite) / 16) << blur_mm;
    }
  }
}

// A straight that loses the line for more than kStraightLostMs fails
// (LostLine); a shorter gap (the robot brought round after the spin) does
// not. The turn timing measured before it is kept, the trim is not touched.
TEST(AutoCal, LostLineOnTheStraight) {
  CalRun run(3000, 1500);
  run.robot.trim_permille = 33;
  ASSERT_EQ(run.turns(), Step::Straight);
  const int gap = lm::AutoCal::kStraightLostMs / run.cfg.tick_ms;  // 20 ticks
  for (int k = 0; k < gap; ++k) ASSERT_TRUE(run.straight(5, false).follow) << k;
  for (int k = 0; k < 10; ++k) run.straight(5);
  for (int k = 0; k < gap; ++k) ASSERT_TRUE(run.straight(5, false).follow) << k;
  const lm::AutoCal::Drive d = run.straight(5, false);
  EXPECT_EQ(run.cal.step(), Step::LostLine);
  EXPECT_FALSE(run.cal.running());
  EXPECT_FALSE(d.follow);
  EXPECT_EQ(d.command, lm::kCoast);
  EXPECT_EQ(run.robot.trim_permille, 33);
  EXPECT_EQ(run.robot.measured, 0);
  EXPECT_NEAR(run.robot.spin_slow_ms, 3000, 40);
  EXPECT_NEAR(run.robot.spin_fast_ms, 1500, 40);
  // It stays stopped: further ticks coast.
  EXPECT_EQ(run.straight(5).command, lm::kCoast);
}

// No line under the robot: the turn fails after kTurnTimeoutMs (NoLine), the
// robot's timing untouched.
TEST(AutoCal, NoLineTimesOut) {
  struct Case { uint16_t tick_ms; int ticks; };
  const Case cases[] = {{20, 600}, {50, 240}, {10, 1200}};
  for (const auto& c : cases) {
    CalRun run(3000, 1500);
    run.cfg.tick_ms = c.tick_ms;
    run.sim.offset_mm = 500;  // half a metre beside the line: white all round
    run.start();
    EXPECT_EQ(run.run_while(Step::Fast), c.ticks) << c.tick_ms;
    EXPECT_EQ(run.cal.step(), Step::NoLine);
    EXPECT_FALSE(run.cal.running());
    EXPECT_EQ(run.last.command, lm::kCoast);
    EXPECT_EQ(run.robot.spin_slow_ms, lm::nominal_robot().spin_slow_ms);
    EXPECT_EQ(run.robot.measured, 0);
    EXPECT_EQ(run.levels.left.white, lm::default_calibration().left.white);
  }
}

// A line that only one sensor ever crosses is no measurement either.
TEST(AutoCal, OneSensorCrossingIsNotEnough) {
  CalRun run(3000, 1500);
  run.start();
  const uint16_t still[5] = {150, 151, 149, 150, 150};
  int k = 0;
  for (; k < 2000 && run.cal.running(); ++k) {
    uint16_t l[5], r[5];
    run.sim.samples(l, r);
    const lm::AutoCal::Drive d = run.cal.tick(run.sim.level(true), 150, l, still, 5, true);
    run.sim.drive(d.command, run.cfg.tick_ms);
  }
  EXPECT_EQ(run.cal.step(), Step::NoLine);
  EXPECT_EQ(k, 600);
}

// Levels that fail verification refuse the result (Refused), with the reason.
TEST(AutoCal, NoisyLevelsAreRefused) {
  CalRun run(3000, 1500);
  run.start();
  int k = 0;
  for (; k < 2000 && run.cal.running(); ++k) {
    uint16_t l[5], r[5];
    run.sim.samples(l, r);
    for (int i = 0; i < 5; ++i) l[i] = static_cast<uint16_t>(l[i] + (i % 2 ? 30 : -30));  // sigma ~30 LSB
    const lm::AutoCal::Drive d = run.cal.tick(run.sim.level(true), run.sim.level(false), l, r, 5, true);
    run.sim.drive(d.command, run.cfg.tick_ms);
  }
  EXPECT_EQ(run.cal.step(), Step::Refused);
  EXPECT_EQ(run.cal.check().status, lm::CalStatus::Noisy);
  EXPECT_EQ(run.cal.check().sensor, 0);
  EXPECT_EQ(run.levels.left.white, lm::default_calibration().left.white);  // not written
}

TEST(AutoCal, StopAndIdle) {
  lm::AutoCal idle;
  EXPECT_EQ(idle.step(), Step::Idle);
  EXPECT_FALSE(idle.running());
  CalRun run(3000, 1500);
  run.start();
  run.tick();
  run.cal.stop();
  EXPECT_FALSE(run.cal.running());
  EXPECT_EQ(run.tick().command, lm::kCoast);
  // start() again clears the samples.
  run.start();
  EXPECT_EQ(run.samples.white(0).count(), 0);
  EXPECT_EQ(run.cal.step(), Step::Fast);
}

// Fewer samples than `cal white`/`cal black` and twice the noise a still
// sensor may have (a moving spot sees some of the line's edge); the same contrast.
TEST(AutoCal, LimitsAreLooserOnCountAndNoise) {
  const lm::CalLimits l = lm::AutoCal::limits();
  EXPECT_EQ(l.samples, 16);
  EXPECT_EQ(l.max_sigma_lsb, 2 * lm::CalLimits{}.max_sigma_lsb);
  EXPECT_EQ(l.min_contrast_lsb, lm::CalLimits{}.min_contrast_lsb);
}

}  // namespace
