#include "dashboard/twin_link.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "sim/board.h"
#include "sim/world/robot.h"

namespace lmsim::dashboard {
namespace {

twin::TwinOptions options() {
  twin::TwinOptions o;
  o.elf = LM_FIRMWARE_ELF;
  o.track = "straight";
  return o;
}

std::vector<LinkLine> pump_ms(TwinLink& t, int ms) {
  std::vector<LinkLine> out;
  for (int i = 0; i < ms / 5; ++i) t.pump(5000, &out);
  return out;
}

bool has_line(const std::vector<LinkLine>& lines, const std::string& prefix) {
  for (const LinkLine& l : lines)
    if (l.text.rfind(prefix, 0) == 0) return true;
  return false;
}

TEST(TwinLink, BootsCalibratedAndWaitsForGo) {
  TwinLink t(options(), 20);
  const std::vector<LinkLine> first = pump_ms(t, 50);
  EXPECT_TRUE(has_line(first, "# LineMaster")) << "the boot lines come through";
  EXPECT_TRUE(has_line(first, "OK cal auto")) << "the README's calibration ran";
  const world::Pose p0 = t.robot().pose();
  pump_ms(t, 50);  // 1 s simulated: it has not moved by itself
  EXPECT_NEAR(t.robot().pose().x_cm, p0.x_cm, 0.5);
  t.send("go");
  const std::vector<LinkLine> after = pump_ms(t, 100);
  EXPECT_TRUE(has_line(after, "OK go"));
  EXPECT_GT(std::hypot(t.robot().pose().x_cm - p0.x_cm, t.robot().pose().y_cm - p0.y_cm), 20.0);
  t.place_at_start();
  EXPECT_NEAR(t.robot().pose().x_cm, p0.x_cm, 0.5);
}

TEST(TwinLink, RunsAtWallClockPaceTimesSpeed) {
  TwinLink t(options(), 2);
  const double sim0 = t.time_s();
  const auto wall0 = std::chrono::steady_clock::now();
  pump_ms(t, 400);  // 400 ms of slices at speed 2: 0.8 s simulated
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  EXPECT_NEAR(t.time_s() - sim0, 0.8, 0.01);
  EXPECT_GT(wall, 0.3) << "paced to the wall clock, not as fast as it can";
}

}  // namespace
}  // namespace lmsim::dashboard
