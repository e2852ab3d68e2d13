#include "sim/twin/power.h"

#include <gtest/gtest.h>

namespace {

// The paper's Table VIII duty cycle: 60/25/8/5/2 % gives 407.8 mA (the paper
// prints 412: its own rows add up to 407.8).
TEST(Power, PaperDutyGivesTheWeightedCurrent) {
  lmsim::twin::ModeTimes t;
  t.add(lmsim::twin::Mode::Straight, 60);
  t.add(lmsim::twin::Mode::Curve, 25);
  t.add(lmsim::twin::Mode::Avoid, 8);
  t.add(lmsim::twin::Mode::Search, 5);
  t.add(lmsim::twin::Mode::Idle, 2);
  EXPECT_NEAR(t.average_current_ma(), 407.8, 1e-9);
  EXPECT_NEAR(lmsim::twin::runtime_h(t.average_current_ma()), 2200 / 407.8, 1e-9);
  EXPECT_NEAR(t.duty(lmsim::twin::Mode::Curve), 0.25, 1e-12);
}

TEST(Power, ModeOfState) {
  using lmsim::twin::Mode;
  EXPECT_EQ(lmsim::twin::mode_of(lm::RunState::Follow, false), Mode::Straight);
  EXPECT_EQ(lmsim::twin::mode_of(lm::RunState::Detect, true), Mode::Curve);
  EXPECT_EQ(lmsim::twin::mode_of(lm::RunState::Avoid, false), Mode::Avoid);
  EXPECT_EQ(lmsim::twin::mode_of(lm::RunState::Recover, false), Mode::Search);
  EXPECT_EQ(lmsim::twin::mode_of(lm::RunState::Search, true), Mode::Search);
  EXPECT_EQ(lmsim::twin::mode_of(lm::RunState::Idle, false), Mode::Idle);
  EXPECT_EQ(lmsim::twin::ModeTimes{}.average_current_ma(), 0);
}

}  // namespace
