// The presets' flash images (settings.cpp) are the constexpr presets, and
// copying one in keeps what it must keep.
#include "settings.h"

#include <gtest/gtest.h>

#include <cstring>

namespace {

bool same(const void* a, const void* b, size_t n) { return std::memcmp(a, b, n) == 0; }

TEST(Settings, DefaultsAreTheTunedConfigTheBuiltInLevelsAndTheNominalRobot) {
  lm::Settings s;
  std::memset(&s, 0xA5, sizeof s);
  lm::load_defaults(&s);
  const lm::Config tuned = lm::tuned_config();
  const lm::Calibration cal = lm::default_calibration();
  const lm::Robot robot = lm::nominal_robot();
  EXPECT_TRUE(same(&s.config, &tuned, sizeof tuned));
  EXPECT_TRUE(same(&s.cal, &cal, sizeof cal));
  EXPECT_TRUE(same(&s.robot, &robot, sizeof robot));
}

TEST(Settings, APresetReplacesTheConfigOnly) {
  lm::Settings s = lm::default_settings();
  s.cal.left.white = 111;
  s.robot.trim_permille = 42;
  lm::load_preset(&s.config, true);
  const lm::Config paper = lm::paper_config();
  EXPECT_TRUE(same(&s.config, &paper, sizeof paper));
  EXPECT_EQ(s.cal.left.white, 111);
  EXPECT_EQ(s.robot.trim_permille, 42);
  lm::load_preset(&s.config, false);
  const lm::Config tuned = lm::tuned_config();
  EXPECT_TRUE(same(&s.config, &tuned, sizeof tuned));
}

TEST(Settings, DefaultCalibration) {
  lm::Calibration c{};
  lm::load_default_calibration(&c);
  EXPECT_EQ(c.left.white, 150);
  EXPECT_EQ(c.left.black, 800);
  EXPECT_EQ(lm::threshold(c.right), 475);
}

}  // namespace
