#include "core/motor_command.h"

#include <gtest/gtest.h>

namespace {

// v_L, v_R = clip(base -+ u, 0, 255) steering toward; +- as printed.
TEST(MotorCommand, MixAndClipTable) {
  struct Case { uint8_t base; int16_t u; bool toward; int16_t l, r; };
  const Case cases[] = {
      {150, 0, true, 150, 150},
      {150, 50, true, 100, 200},    // line left (u > 0): left wheel slower, turns left
      {150, 50, false, 200, 100},   // printed sign: turns right, away
      {150, 200, true, 0, 255},     // clipped both ends
      {150, -200, true, 255, 0},
      {0, 0, true, 0, 0},
      {255, 255, false, 255, 0},
      {100, -300, false, 0, 255},
  };
  for (const auto& c : cases) {
    const lm::MotorCommand m = lm::mix(c.base, c.u, c.toward);
    EXPECT_EQ(m.left_pwm, c.l) << int(c.base) << " " << c.u << " " << c.toward;
    EXPECT_EQ(m.right_pwm, c.r) << int(c.base) << " " << c.u << " " << c.toward;
    EXPECT_FALSE(m.brake);
  }
}

TEST(MotorCommand, AlwaysWithinZeroTo255) {
  for (int base = 0; base <= 255; base += 15)
    for (int u = -255; u <= 255; u += 7)
      for (bool toward : {false, true}) {
        const lm::MotorCommand m = lm::mix(static_cast<uint8_t>(base), static_cast<int16_t>(u), toward);
        ASSERT_GE(m.left_pwm, 0);
        ASSERT_LE(m.left_pwm, 255);
        ASSERT_GE(m.right_pwm, 0);
        ASSERT_LE(m.right_pwm, 255);
      }
}

}  // namespace

namespace {

// base' = base * (1 - pct/100 * |u|/255), in 16-bit integer steps.
TEST(MotorCommand, SlowdownTable) {
  struct Case { uint8_t base; int16_t u; uint8_t pct; int16_t l, r; };
  const Case cases[] = {
      {150, 0, 60, 150, 150},     // straight: full speed
      {150, 255, 60, 0, 255},     // base 60 at full turn: 60 - 255 clipped, 60 + 255 clipped
      {150, 100, 60, 16, 216},    // slow = 23 %, base 116
      {150, -100, 60, 216, 16},
      {150, 100, 0, 50, 250},     // 0: the paper
      {200, 51, 100, 109, 211},   // slow = 20 %, base 160
      {150, 400, 60, 0, 255},     // |u| above 255 counts as 255
  };
  for (const auto& c : cases) {
    const lm::MotorCommand m = lm::mix(c.base, c.u, true, c.pct);
    EXPECT_EQ(m.left_pwm, c.l) << int(c.base) << " " << c.u << " " << int(c.pct);
    EXPECT_EQ(m.right_pwm, c.r) << int(c.base) << " " << c.u << " " << int(c.pct);
  }
}

TEST(MotorCommand, Constants) {
  EXPECT_EQ(lm::kCoast, (lm::MotorCommand{0, 0, false}));
  EXPECT_EQ(lm::kBrake, (lm::MotorCommand{0, 0, true}));
  EXPECT_FALSE(lm::kCoast == lm::kBrake);
}

}  // namespace
