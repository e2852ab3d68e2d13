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

}  // namespace
