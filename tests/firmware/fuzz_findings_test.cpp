// What the fuzz harnesses (tests/fuzz) found in the firmware, one test per
// finding, each with the input that showed it (tests/fuzz/known/). Disabled
// while the firmware still has the defect: these are not this test file's to
// fix. Run them with --gtest_also_run_disabled_tests; enable each with its fix.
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
// waits for ever. `tune` ends the same way (Commands::say_stopped, Stop::Fault).
TEST_F(FuzzFindings, DISABLED_CalAutoEndedByASensorFaultIsAnsweredErr) {
  boot();
  EXPECT_EQ(cmd("cal auto"), "");
  const std::string out = ticks(200, 150, 0);
  EXPECT_NE(out.find("# fault: right IR at the rail"), std::string::npos) << out;
  EXPECT_NE(out.find("ERR cal auto"), std::string::npos) << out;
}

}  // namespace
