// contract/states.h: the names the firmware prints for its states, and the
// host helpers that read and write them.
#include "contract/states.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using lm::RunState;

TEST(ContractStates, NamesInRunStateOrder) {
  const struct {
    RunState s;
    const char* name;
  } cases[] = {{RunState::Follow, "FOLLOW"},   {RunState::Detect, "DETECT"}, {RunState::Avoid, "AVOID"},
               {RunState::Recover, "RECOVER"}, {RunState::Search, "SEARCH"}, {RunState::Idle, "IDLE"},
               {RunState::Cal, "CAL"},         {RunState::Tune, "TUNE"}};
  static_assert(sizeof cases / sizeof cases[0] == lm::kRunStateCount, "one row per RunState");
  for (const auto& c : cases) {
    EXPECT_STREQ(lm::run_state_text(c.s), c.name);
    RunState back = RunState::Idle;
    ASSERT_TRUE(lm::parse_run_state(c.name, &back)) << c.name;
    EXPECT_EQ(back, c.s);
  }
  EXPECT_STREQ(lm::run_state_text(static_cast<RunState>(lm::kRunStateCount)), "?");
}

TEST(ContractStates, ParseRejectsAnythingElse) {
  for (const char* text : {"", "follow", "FOLLOWX", "FOLL", "IDLE ", "?", "STOP", "cal", "TUNED"}) {
    RunState s = RunState::Avoid;
    EXPECT_FALSE(lm::parse_run_state(text, &s)) << "'" << text << "'";
    EXPECT_EQ(s, RunState::Avoid) << "untouched";
  }
}

TEST(ContractStates, FsmStateAndRunState) {
  for (uint8_t i = 0; i < lm::kStateCount; ++i) {
    const lm::State s = static_cast<lm::State>(i);
    EXPECT_EQ(lm::run_state(s, true), static_cast<RunState>(i));
    EXPECT_EQ(lm::run_state(s, false), RunState::Idle) << "stopped prints IDLE";
    EXPECT_STREQ(lm::state_text(s), lm::run_state_text(static_cast<RunState>(i)));
  }
}

TEST(ContractStates, FollowAndDetectDriveWithTheLineController) {
  const struct {
    RunState s;
    bool following;
  } cases[] = {{RunState::Follow, true},   {RunState::Detect, true}, {RunState::Avoid, false},
               {RunState::Recover, false}, {RunState::Search, false}, {RunState::Idle, false},
               {RunState::Cal, false},     {RunState::Tune, false}};
  for (const auto& c : cases) EXPECT_EQ(lm::is_following(c.s), c.following) << lm::run_state_text(c.s);
}

}  // namespace
