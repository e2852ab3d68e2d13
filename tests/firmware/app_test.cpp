// The application (app.cpp): ticks, telemetry, what the tick queues for the
// main loop to print, the procedures, the bring-up test and the button.
#include "app.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app_fixture.h"
#include "record.h"

namespace {

class AppTest : public lm_test::AppFixture {
 protected:
  // Runs the App against the turntable until `until` is printed or the ticks
  // run out; returns everything it printed.
  std::string spin(lm_test::Turntable& t, int max_ticks, const std::string& until) {
    std::string out;
    for (int i = 0; i < max_ticks && out.find(until) == std::string::npos; ++i) {
      uint16_t l, r;
      t.read(&l, &r);
      fake.tx.clear();
      const lm::MotorCommand c = tick_once(l, r);
      t.move(c, app.tick_ms());
      for (int k = 0; k < 5; ++k) app.poll();
      out += fake.tx;
    }
    return out;
  }
};

TEST_F(AppTest, GoFollowsStopCoasts) {
  boot();
  EXPECT_EQ(tick_once(100, 100), lm::kCoast);  // idle until go
  EXPECT_EQ(cmd("go"), "OK go\r\n");
  const lm::MotorCommand c = tick_once(400, 150);  // line under the left sensor's edge
  EXPECT_GT(c.right_pwm, c.left_pwm);
  EXPECT_EQ(cmd("stop"), "OK stop\r\n");
  EXPECT_EQ(fake.motors, lm::kCoast) << "at once, not at the next tick";
  EXPECT_EQ(tick_once(400, 150), lm::kCoast);
}

TEST_F(AppTest, SetWhileRunningRetunesBumplessly) {
  boot();
  cmd("set turn_slow 0");  // no slow-down in turns, so base is what the wheels average
  cmd("go");
  ticks(3, 400, 150);
  cmd("set base_pwm 90");
  const lm::MotorCommand c = tick_once(150, 150);
  EXPECT_NEAR((c.left_pwm + c.right_pwm) / 2, 90, 2);
}

TEST_F(AppTest, StreamDumpsParamsThenHeaderThenRows) {
  boot();
  const std::string out = cmd("stream on");
  EXPECT_EQ(out.rfind("OK stream on\r\n# tick_ms=20\r\n", 0), 0u);
  EXPECT_NE(out.find("\r\nt_ms,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,state,seen,err,u,pwm_l,pwm_r,dir\r\n"),
            std::string::npos);
  EXPECT_EQ(ticks(1), "20,150,150,150,150,-,none,IDLE,0,0,0,0,0,CC\r\n");
  cmd("stream off");
  EXPECT_EQ(ticks(1), "");
}

TEST_F(AppTest, PlotRowsAreLabelledNumbersOnly) {
  boot();
  cmd("stream plot");
  cmd("go");
  const std::string row = ticks(1, 400, 150);
  EXPECT_EQ(row.rfind("err:", 0), 0u) << row;
  EXPECT_NE(row.find(" u:"), std::string::npos);
  EXPECT_NE(row.find(" pwm_l:"), std::string::npos);
  EXPECT_NE(row.find(" pwm_r:"), std::string::npos);
  EXPECT_NE(row.find(" dist_cm:400 state:0\r\n"), std::string::npos) << row;
  for (char c : row) EXPECT_TRUE(c == ' ' || c == ':' || c == '-' || c == '_' || (c >= '0' && c <= '9') ||
                                 (c >= 'a' && c <= 'z') || c == '\r' || c == '\n') << row;
}

TEST_F(AppTest, TelemetryDroppedNotWaitedForWhenTxFull) {
  boot();
  cmd("stream on");
  fake.room = 20;
  EXPECT_EQ(ticks(3), "");
  EXPECT_EQ(app.telemetry_drops(), 3);
}

// The motors get the tick's command before the tick prints anything.
TEST_F(AppTest, MotorsAreWrittenBeforeTheTelemetryRow) {
  boot();
  cmd("go");
  cmd("stream on");
  fake.tx.clear();
  const int writes = fake.motor_writes;
  const lm::MotorCommand c = tick_once(400, 150);
  EXPECT_EQ(fake.motor_writes, writes + 1);
  EXPECT_EQ(fake.motors, c);
  EXPECT_EQ(fake.tx_at_motors, 0u);
  EXPECT_FALSE(fake.tx.empty()) << "the row came after";
}

// What the tick has to say waits for the main loop: the tick itself prints
// nothing but its row.
TEST_F(AppTest, TheTickQueuesItsNotesForTheMainLoop) {
  boot();
  cmd("set search_ms 200");
  cmd("go");
  fake.tx.clear();
  for (int i = 0; i < 200; ++i) tick_once(150, 150);  // no poll: nothing may be printed
  EXPECT_EQ(fake.tx, "");
  EXPECT_FALSE(app.pilot().running());
  app.poll();
  EXPECT_EQ(fake.tx, "# lost: line not found within search_ms, stopped\r\n");
}

// A sensor at the rail while following: the watch stops the robot and says why.
TEST_F(AppTest, ASensorAtTheRailStopsTheRobotWithAFaultNote) {
  boot();
  cmd("go");
  ticks(2, 400, 150);
  const std::string out = ticks(20, 1023, 150);
  EXPECT_EQ(out, "# fault: left IR at the rail, stopped\r\n");
  EXPECT_FALSE(app.pilot().running());
  EXPECT_EQ(fake.motors, lm::kCoast);
}

// The line found by SEARCH and lost again at once, over and over (a stalled
// wheel pivots the robot off it): the fifth loss within 5 s stops the robot
// with a fault note, not SEARCH after SEARCH for ever.
TEST_F(AppTest, TheLineLostFiveTimesInFiveSecondsStopsTheRobot) {
  boot();
  cmd("go");
  std::string out = ticks(40);  // never on the line: SEARCH
  for (int loss = 0; loss < 8 && app.pilot().running(); ++loss) {
    out += ticks(1, 900, 150);  // found (left sensor past its middle)...
    out += ticks(30);           // ...and gone outward: lost, SEARCH again
  }
  EXPECT_FALSE(app.pilot().running());
  EXPECT_NE(out.find("# fault: line lost 5 times in 5 s, stopped\r\n"), std::string::npos) << out.substr(0, 400);
  EXPECT_EQ(fake.motors, lm::kCoast);
}

// A sonar that reads the same near distance while AVOID turns away from it
// is stuck (a box does not follow the robot round): stopped with a fault.
TEST_F(AppTest, ANearReadingThatTurnsWithTheRobotIsAStuckSonar) {
  boot();
  cmd("go");
  const lm::EchoSample near{lm::EchoStatus::Ok, 600};  // ~10 cm
  std::string out;
  for (int i = 0; i < 2000 && app.pilot().running(); ++i) {
    fake.tx.clear();
    tick_once(150, 150, {near});
    for (int k = 0; k < 5; ++k) app.poll();
    out += fake.tx;
  }
  EXPECT_FALSE(app.pilot().running());
  EXPECT_EQ(out, "# fault: sonar stuck near (still ahead after turning away), stopped\r\n");
}

TEST_F(AppTest, CalAutoMeasuresTheTurntable) {
  boot();
  lm_test::Turntable t;
  EXPECT_EQ(cmd("cal auto"), "");
  EXPECT_EQ(app.pilot().shown(), lm::RunState::Cal);
  const std::string out = spin(t, 2000, "\r\n");
  ASSERT_EQ(out.rfind("OK cal auto l=", 0), 0u) << out;
  EXPECT_NE(out.find(" turn="), std::string::npos);
  EXPECT_NE(out.find(" (save to keep)"), std::string::npos);
  const lm::Calibration& c = app.settings().cal;
  EXPECT_NEAR(c.left.white, 150, 2);  // the turntable's levels, +-1 LSB of noise
  EXPECT_NEAR(c.left.black, 800, 2);
  EXPECT_NEAR(c.right.white, 150, 2);
  EXPECT_NEAR(c.right.black, 800, 2);
  const lm::Robot& r = app.settings().robot;
  EXPECT_NEAR(r.spin_slow_ms, t.turn_ms(r.cal_pwm), 0.05 * t.turn_ms(r.cal_pwm));
  EXPECT_NEAR(r.spin_fast_ms, t.turn_ms(r.cal_fast_pwm), 0.05 * t.turn_ms(r.cal_fast_pwm));
  EXPECT_EQ(r.measured, 1);
  EXPECT_FALSE(app.pilot().running());
  EXPECT_EQ(cmd("cal").find(" src=measured\r\n"), cmd("cal").size() - 15);
}

TEST_F(AppTest, CalAutoWithNoLineSaysSo) {
  boot();
  lm_test::Turntable t;
  t.black = t.white;  // a floor with no line on it
  cmd("cal auto");
  const std::string out = spin(t, 2000, "\r\n");
  EXPECT_EQ(out, "ERR cal auto: no line crossed while turning (put it on a straight line); unchanged\r\n");
}

TEST_F(AppTest, TestMotorsRunsEachWheelEachWay) {
  boot();
  EXPECT_EQ(cmd("test motors"), "OK test motors: each wheel forward, then reverse, 0.6 s each\r\n");
  std::vector<lm::MotorCommand> seen;
  std::string out;
  for (int i = 0; i < 200; ++i) {
    fake.tx.clear();
    seen.push_back(tick_once(150, 150));
    for (int k = 0; k < 5; ++k) app.poll();
    out += fake.tx;
  }
  EXPECT_EQ(out, "# test: left forward\r\n# test: left reverse\r\n# test: right forward\r\n# test: right reverse\r\n"
                 "# test: done\r\n");
  EXPECT_EQ(seen[0], (lm::MotorCommand{120, 0, false}));
  EXPECT_EQ(seen[30], (lm::MotorCommand{-120, 0, false}));
  EXPECT_EQ(seen[60], (lm::MotorCommand{0, 120, false}));
  EXPECT_EQ(seen[90], (lm::MotorCommand{0, -120, false}));
  EXPECT_EQ(seen[130], lm::kCoast);
}

TEST_F(AppTest, TestSensorsReportsTheReadings) {
  boot();
  cmd("test sensors");
  const std::string out = ticks(20, 321, 654);
  EXPECT_EQ(out.rfind("# test: ir l=", 0), 0u) << out;
  EXPECT_NE(out.find("sonar=none"), std::string::npos) << out;
}

TEST_F(AppTest, ShortPressCalibratesLongPressGoesAnyPressStops) {
  boot();
  EXPECT_EQ(press(3), "# button: cal auto\r\n");
  EXPECT_EQ(app.pilot().shown(), lm::RunState::Cal);
  EXPECT_EQ(ticks(3, 150, 150, true), "# button: stop\r\n") << "a press stops it, as it stops a run";
  EXPECT_FALSE(app.pilot().running());
  ticks(1);
  EXPECT_EQ(press(50), "# button: go\r\n") << "held 1 s: go on release";
  EXPECT_TRUE(app.pilot().running());
  EXPECT_EQ(ticks(2, 150, 150, true), "# button: stop\r\n");
  EXPECT_EQ(fake.motors, lm::kCoast) << "the motors coast now, not at the next tick";
}

TEST_F(AppTest, ButtonCalibrationIsSavedWhenVerified) {
  boot();
  lm_test::Turntable t;
  press(3);
  const std::string out = spin(t, 2000, "OK saved");
  EXPECT_NE(out.find("OK cal auto l="), std::string::npos) << out;
  EXPECT_NE(out.find("(saving)\r\nOK saved "), std::string::npos) << out;
  lm::Settings saved = lm::default_settings();
  ASSERT_EQ(lm::record_decode(fake.eeprom.data(), lm::record_size(), &saved), lm::LoadResult::Ok);
  EXPECT_EQ(saved.robot.measured, 1);
}

TEST_F(AppTest, ButtonIgnoredWhileSaving) {
  boot();
  fake.eeprom_async = true;
  cmd("save");
  ASSERT_TRUE(app.saving());
  EXPECT_EQ(press(60), "# button: busy, ignored\r\n");
  EXPECT_FALSE(app.pilot().running());
}

}  // namespace
