// Every command's replies (commands.cpp, docs/serial.md "Commands"): one line
// each, OK or ERR, CRLF-terminated; a refused line changes nothing.
#include "commands.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app_fixture.h"
#include "params.h"
#include "record.h"

namespace {

class CommandsTest : public lm_test::AppFixture {};

TEST_F(CommandsTest, EveryReplyStartsWithOkOrErrAndEndsWithCrLf) {
  boot();
  const char* commands[] = {"help", "status", "get kp", "set kp 3", "get", "set kp", "nonsense", "cal",
                            "stream", "stream maybe", "defaults x", "test", "test hang now", "go", "stop",
                            "get nope", "set nope 1", "set kp x", "params extra", "load", "cal purple",
                            "help set", "help nope", "tune extra", "test motors now"};
  for (const char* c : commands) {
    const std::string out = cmd(c);
    ASSERT_FALSE(out.empty()) << c;
    EXPECT_TRUE(out.rfind("OK", 0) == 0 || out.rfind("ERR", 0) == 0) << c << " -> " << out;
    EXPECT_EQ(out.substr(out.size() - 2), "\r\n") << c;
    cmd("stop");
  }
}

TEST_F(CommandsTest, HelpListsTheCommandsAndGivesUsages) {
  boot();
  EXPECT_EQ(cmd("help"), "OK help status params get set cal save load defaults go stop stream tune reset test\r\n");
  EXPECT_EQ(cmd("help set"), "OK usage: set NAME VALUE\r\n");
  EXPECT_EQ(cmd("help cal"), "OK usage: cal [auto|white|black|reset]\r\n");
  EXPECT_EQ(cmd("help fly"), "ERR no command 'fly' (try help)\r\n");
  const std::string params = cmd("help params");
  EXPECT_EQ(params.rfind("OK params " + std::to_string(lm::param_count()) + "\r\n# tick_ms=", 0), 0u) << params;
}

TEST_F(CommandsTest, GetAndSet) {
  boot();
  EXPECT_EQ(cmd("get kp"), "OK kp=" + kp_text() + "\r\n");
  EXPECT_EQ(cmd("set kp 4.8"), "OK kp=4.800\r\n");
  EXPECT_EQ(app.settings().config.kp_milli, 4800);
  EXPECT_EQ(cmd("set controller onoff"), "OK controller=onoff\r\n");
  EXPECT_EQ(cmd("set tick_ms 25"), "OK tick_ms=25\r\n");
  EXPECT_EQ(fake.tick_ms, 25);
  EXPECT_EQ(cmd("  get   kp  "), "OK kp=4.800\r\n");  // extra spaces are fine
  EXPECT_EQ(cmd("set trim -35"), "OK trim=-35\r\n");
  EXPECT_EQ(app.settings().robot.trim_permille, -35);
}

// Bad input changes nothing and says what was wrong.
TEST_F(CommandsTest, MalformedInputChangesNothing) {
  boot();
  const lm::Settings before = app.settings();
  EXPECT_EQ(cmd("set kp abc"), "ERR bad value 'abc' for kp: expected 0..1000\r\n");
  EXPECT_EQ(cmd("set kp 5000"), "ERR out of range: kp 0..1000\r\n");
  EXPECT_EQ(cmd("set kp 99999999999"), "ERR out of range: kp 0..1000\r\n");
  EXPECT_EQ(cmd("set kp 120.5555"), "ERR too many decimals in '120.5555' for kp (at most 3)\r\n");
  EXPECT_EQ(cmd("set temp_c 21.25"), "ERR too many decimals in '21.25' for temp_c (at most 1)\r\n");
  EXPECT_EQ(cmd("set base_pwm 1.5"), "ERR too many decimals in '1.5' for base_pwm (at most 0)\r\n");
  EXPECT_EQ(cmd("set controller pd"), "ERR bad value 'pd' for controller: expected pid|onoff\r\n");
  EXPECT_EQ(cmd("set zz 1"), "ERR unknown param 'zz' (try params)\r\n");
  EXPECT_EQ(cmd("set kp 1 2"), "ERR usage: set NAME VALUE\r\n");
  EXPECT_EQ(cmd("fly"), "ERR unknown command 'fly' (try help)\r\n");
  for (uint8_t i = 0; i < lm::param_count(); ++i)
    ASSERT_EQ(lm::param_get_raw(app.settings(), i), lm::param_get_raw(before, i)) << lm::param_flash_name(i);
}

TEST_F(CommandsTest, UsageLines) {
  boot();
  EXPECT_EQ(cmd("get"), "ERR usage: get NAME\r\n");
  EXPECT_EQ(cmd("stream"), "ERR usage: stream on|plot|off\r\n");
  EXPECT_EQ(cmd("test"), "ERR usage: test motors|sensors|hang\r\n");
  EXPECT_EQ(cmd("test fly"), "ERR usage: test motors|sensors|hang\r\n");
  EXPECT_EQ(cmd("defaults x"), "ERR usage: defaults [tuned|paper]\r\n");
  EXPECT_EQ(cmd("cal purple"), "ERR usage: cal [auto|white|black|reset]\r\n");
  EXPECT_EQ(cmd("status now"), "ERR usage: status\r\n");
}

TEST_F(CommandsTest, DefaultsChangeTheAlgorithmAndKeepCalibrationAndRobot) {
  boot();
  cmd("set white_l 123");
  cmd("set track_mm 125");
  EXPECT_EQ(cmd("defaults paper"), "OK defaults paper (calibration and robot kept; save to keep)\r\n");
  EXPECT_EQ(app.settings().config.kp_milli, 4800);
  EXPECT_EQ(app.settings().cal.left.white, 123);
  EXPECT_EQ(app.settings().robot.wheel_track_mm, 125);
  EXPECT_EQ(cmd("defaults"), "OK defaults tuned (calibration and robot kept; save to keep)\r\n");
  EXPECT_EQ(app.settings().config.kp_milli, lm::tuned_config().kp_milli);
  EXPECT_EQ(app.settings().robot.wheel_track_mm, 125);
}

TEST_F(CommandsTest, ParamsListsEverythingWithRanges) {
  boot();
  const std::string out = cmd("params");
  std::vector<std::string> lines;
  for (size_t p = 0, q; (q = out.find("\r\n", p)) != std::string::npos; p = q + 2) lines.push_back(out.substr(p, q - p));
  ASSERT_EQ(lines.size(), 1u + lm::param_count());
  EXPECT_EQ(lines[0], "OK params " + std::to_string(lm::param_count()));
  EXPECT_EQ(lines[8], "# kp=" + kp_text() + " [0..1000]");
  EXPECT_EQ(lines.back(), "# black_r=800 [0..1023]");
}

TEST_F(CommandsTest, StatusFields) {
  boot();
  const std::string s = cmd("status");
  EXPECT_EQ(s.rfind("OK state=IDLE ee=empty cal=default drops=0 board=fake", 0), 0u) << s;
  cmd("go");
  EXPECT_EQ(cmd("status").rfind("OK state=FOLLOW", 0), 0u);
}

TEST_F(CommandsTest, CalShowsTheLevelsAndWhereTheyCameFrom) {
  boot();
  EXPECT_EQ(cmd("cal"), "OK cal l=150/800/475 r=150/800/475 src=default\r\n");
  cmd("set black_r 900");
  EXPECT_EQ(cmd("cal"), "OK cal l=150/800/475 r=150/900/525 src=manual\r\n");
  EXPECT_EQ(cmd("cal reset"), "OK cal reset to built-in levels\r\n");
  EXPECT_EQ(cmd("cal"), "OK cal l=150/800/475 r=150/800/475 src=default\r\n");
}

TEST_F(CommandsTest, RefusedWhileBusy) {
  boot();
  cmd("go");
  EXPECT_EQ(cmd("cal white"), "ERR busy: running, 'stop' first\r\n");
  EXPECT_EQ(cmd("cal auto"), "ERR busy: running, 'stop' first\r\n");
  EXPECT_EQ(cmd("tune"), "ERR busy: running, 'stop' first\r\n");
  EXPECT_EQ(cmd("test motors"), "ERR busy: running, 'stop' first\r\n");
  cmd("stop");
  EXPECT_EQ(cmd("cal white"), "");  // the reply comes when the samples are in
  EXPECT_EQ(cmd("set kp 1"), "ERR busy: calibrating\r\n");
  EXPECT_EQ(cmd("go"), "ERR busy: calibrating\r\n");
  cmd("stop");
  EXPECT_EQ(cmd("tune"), "");
  EXPECT_EQ(cmd("set kp 1"), "ERR busy: tuning\r\n");
  EXPECT_EQ(cmd("stop"), "OK stop\r\n");
  EXPECT_FALSE(app.pilot().running());
}

TEST_F(CommandsTest, CalBlackNeedsWhiteFirst) {
  boot();
  EXPECT_EQ(cmd("cal black"), "ERR cal: run 'cal white' first\r\n");
}

TEST_F(CommandsTest, LoadRejectsCorruptionAndKeepsTheSettings) {
  boot();
  cmd("save");
  cmd("set base_pwm 99");
  fake.eeprom[9] ^= 1;
  EXPECT_EQ(cmd("load"), "ERR eeprom bad-crc; settings unchanged\r\n");
  EXPECT_EQ(app.settings().config.base_pwm, 99);
}

TEST_F(CommandsTest, StreamOnOffAndPlot) {
  boot();
  EXPECT_EQ(cmd("stream on").rfind("OK stream on\r\n# tick_ms=20\r\n", 0), 0u);
  EXPECT_EQ(cmd("stream plot"), "OK stream plot\r\n");
  EXPECT_EQ(cmd("stream off"), "OK stream off\r\n");
}

TEST_F(CommandsTest, ResetAndHang) {
  boot();
  EXPECT_EQ(cmd("reset"), "OK reset\r\n");
  EXPECT_TRUE(app.reset_requested());
  EXPECT_EQ(cmd("test hang"), "OK hang: the watchdog stops the motors in 250 ms and resets\r\n");
  EXPECT_TRUE(app.hang_requested());
}

}  // namespace
