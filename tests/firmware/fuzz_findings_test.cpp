// What the fuzz harnesses (tests/fuzz) found in the firmware, one test per
// finding, each with the input that showed it (tests/fuzz/known/). A finding
// still open is DISABLED_ (run with --gtest_also_run_disabled_tests) until its fix.
#include <gtest/gtest.h>

#include <string>

#include "app_fixture.h"

namespace {

using FuzzFindings = lm_test::AppFixture;

// tests/fuzz/known/firmware_console_cal_auto_fault_unanswered: `cal auto` with
// the right sensor reading 0 (a pulled wire: the rail). The sensor watch stops
// the calibration and the firmware says "# fault: right IR at the rail,
// stopped" but never answers the line with OK or ERR (docs/serial.md: every
// line gets one answer), so a host waiting for "OK cal auto"/"ERR cal auto"
// waited for ever. Fixed: the fault line is followed by "ERR cal auto: stopped
// by that fault" (Commands::say_stopped, Stop::Fault); `tune` the same way.
TEST_F(FuzzFindings, CalAutoEndedByASensorFaultIsAnsweredErr) {
  boot();
  EXPECT_EQ(cmd("cal auto"), "");
  const std::string out = ticks(200, 150, 0);
  EXPECT_NE(out.find("# fault: right IR at the rail"), std::string::npos) << out;
  EXPECT_NE(out.find("ERR cal auto: stopped by that fault"), std::string::npos) << out;
}

// tests/fuzz/corpus/firmware_console_fuzz/regress-tune-ki-out-of-range: a
// `tune` whose weave came out fast and small (here the line swaps sensors
// every 2 ticks: T_u 80 ms) gave Ki = 1.2 K_u / T_u past the parameter's
// 0..1000, and stored it: the next boot would have refused the whole saved
// record for that one value. Fixed: the three gains are kept only if all are
// within their ranges; else "ERR tune ... gains unchanged".
TEST_F(FuzzFindings, TuneWithGainsOutOfRangeLeavesThemUnchanged) {
  boot();
  const std::string ki_before = cmd("get ki");
  EXPECT_EQ(cmd("tune"), "");
  std::string out;
  for (int k = 0; k < 200 && out.find("tune") == std::string::npos; ++k)
    out += ticks(2, 800, 150) + ticks(2, 150, 800);
  EXPECT_NE(out.find("ERR tune Ku="), std::string::npos) << out;
  EXPECT_NE(out.find("gains outside kp/ki/kd's ranges; gains unchanged"), std::string::npos) << out;
  EXPECT_EQ(cmd("get ki"), ki_before);
}

}  // namespace
