#include "sim/twin/soak.h"

#include <gtest/gtest.h>

#include "sim/error.h"

namespace lmsim::twin {
namespace {

TEST(Soak, StatusFieldsAreRead) {
  const std::string s = "OK state=FOLLOW ee=ok cal=eeprom streaming drops=0 stack=1064 work=1356/1464us miss=3 rxov=0";
  EXPECT_EQ(status_field(s, "drops"), 0);
  EXPECT_EQ(status_field(s, "stack"), 1064);
  EXPECT_EQ(status_field(s, "miss"), 3);
  EXPECT_EQ(status_field(s, "state"), -1);  // not a number
  EXPECT_EQ(status_field(s, "nope"), -1);
  EXPECT_EQ(status_field("", "miss"), -1);
}

// Four simulated minutes of laps on the oval: every check holds, and the laps
// are what the track and the speed make them.
TEST(Soak, FourMinutesOnTheOvalPass) {
  SoakOptions o;
  o.twin.elf = LM_FIRMWARE_ELF;
  o.minutes = 4;
  const SoakReport r = run_soak(o);
  EXPECT_TRUE(r.problems.empty()) << r.problems.front();
  EXPECT_EQ(r.run.track, "oval");
  EXPECT_EQ(r.run.end_reason, "timeout");
  EXPECT_GE(r.run.laps.size(), 10u);
  EXPECT_LT(r.lap_max_s, 1.2 * r.lap_median_s);
  EXPECT_EQ(r.miss, 0);
  EXPECT_EQ(r.drops, 0);
  EXPECT_GE(r.stack_free, kMinFreeStackBytes);
  EXPECT_LT(r.run.tracking.max, 5.0);
}

// A run that cannot last fails the soak with the reason: the paper's
// configuration loses the line at once and spins until it is stuck.
TEST(Soak, ARunThatEndsEarlyIsAProblem) {
  SoakOptions o;
  o.twin.elf = LM_FIRMWARE_ELF;
  o.twin.config = "paper";
  o.minutes = 2;
  const SoakReport r = run_soak(o);
  ASSERT_FALSE(r.problems.empty());
  EXPECT_NE(r.problems.front().find("the run ended before its time"), std::string::npos) << r.problems.front();
}

TEST(Soak, AnOpenTrackIsRefused) {
  SoakOptions o;
  o.twin.elf = LM_FIRMWARE_ELF;
  o.twin.track = "paper";
  o.minutes = 1;
  try {
    run_soak(o);
    FAIL() << "laps on an open track";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("laps need a closed track"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lmsim::twin
