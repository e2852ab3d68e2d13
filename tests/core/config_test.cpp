#include "core/config.h"

#include <gtest/gtest.h>

namespace {

// The paper's printed parameters, one row each.
TEST(Config, PaperPresetIsWhatThePaperPrints) {
  const lm::Config c = lm::paper_config();
  EXPECT_EQ(c.tick_ms, 50);
  EXPECT_EQ(c.kp_milli, 4800);
  EXPECT_EQ(c.ki_milli, 22000);
  EXPECT_EQ(c.kd_milli, 180);
  EXPECT_EQ(c.integral_limit_milli, 50000);
  EXPECT_EQ(c.base_pwm, 150);
  EXPECT_EQ(c.line_mode, lm::LineMode::Binary);
  EXPECT_EQ(c.steer_toward, 0);
  EXPECT_EQ(c.lost_samples, 10);
  EXPECT_EQ(c.samples_per_tick, 1);
  EXPECT_EQ(c.obstacle_mm, 200);
  EXPECT_EQ(c.detect_samples, 3);
  EXPECT_EQ(c.confirm_samples, 2);
  EXPECT_EQ(c.avoid_ms[0], 1000);
  EXPECT_EQ(c.avoid_ms[1], 500);
  EXPECT_EQ(c.avoid_ms[2], 1000);
  EXPECT_EQ(c.avoid_ms[4], 0);
  EXPECT_EQ(c.avoid_ms[5], 0);
  EXPECT_EQ(c.recover_ms, 5000);
  EXPECT_EQ(c.recover_radius_mm, 300);
  EXPECT_EQ(c.search_pwm, 100);
  EXPECT_EQ(c.search_timeout_ms, 0);
  EXPECT_EQ(c.conditional_integration, 0);
}

TEST(Config, TunedSteersTowardTheLine) {
  const lm::Config c = lm::tuned_config();
  EXPECT_EQ(c.steer_toward, 1);
  EXPECT_EQ(c.line_mode, lm::LineMode::Weighted);
  EXPECT_EQ(c.tick_ms, 50);
  EXPECT_EQ(c.base_pwm, 150);
}

}  // namespace
