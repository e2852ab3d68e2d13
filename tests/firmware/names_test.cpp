#include "names.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

// The names are what users read on the serial line and what lmsim parses
// back from recorded traces (docs/serial.md), so each one is pinned here.

TEST(Names, StatesAndIdle) {
  struct Case {
    lm::State state;
    const char* running;
  };
  const std::vector<Case> cases = {{lm::State::Follow, "FOLLOW"}, {lm::State::Detect, "DETECT"},
                                   {lm::State::Avoid, "AVOID"},   {lm::State::Recover, "RECOVER"},
                                   {lm::State::Search, "SEARCH"}};
  for (const Case& c : cases) {
    EXPECT_STREQ(lm::state_flash_name(c.state, true), c.running);
    EXPECT_STREQ(lm::state_flash_name(c.state, false), "IDLE");
  }
  EXPECT_STREQ(lm::state_flash_name(static_cast<lm::State>(99), true), "?");
}

TEST(Names, CalibrationStatuses) {
  EXPECT_STREQ(lm::cal_status_flash_name(lm::CalStatus::Ok), "ok");
  EXPECT_STREQ(lm::cal_status_flash_name(lm::CalStatus::TooFewSamples), "too-few-samples");
  EXPECT_STREQ(lm::cal_status_flash_name(lm::CalStatus::Noisy), "noisy");
  EXPECT_STREQ(lm::cal_status_flash_name(lm::CalStatus::LowContrast), "low-contrast");
  EXPECT_STREQ(lm::cal_status_flash_name(lm::CalStatus::Inverted), "inverted");
  EXPECT_STREQ(lm::cal_status_flash_name(static_cast<lm::CalStatus>(99)), "?");
}

TEST(Names, LoadResults) {
  EXPECT_STREQ(lm::load_result_flash_name(lm::LoadResult::Ok), "ok");
  EXPECT_STREQ(lm::load_result_flash_name(lm::LoadResult::Empty), "empty");
  EXPECT_STREQ(lm::load_result_flash_name(lm::LoadResult::BadMagic), "bad-magic");
  EXPECT_STREQ(lm::load_result_flash_name(lm::LoadResult::BadVersion), "bad-version");
  EXPECT_STREQ(lm::load_result_flash_name(lm::LoadResult::BadLength), "bad-length");
  EXPECT_STREQ(lm::load_result_flash_name(lm::LoadResult::BadCrc), "bad-crc");
  EXPECT_STREQ(lm::load_result_flash_name(lm::LoadResult::BadValue), "bad-value");
  EXPECT_STREQ(lm::load_result_flash_name(static_cast<lm::LoadResult>(99)), "?");
}

// The core's own names (for host tools) and the firmware's flash copies agree.
TEST(Names, StateNamesMatchTheCore) {
  for (lm::State s : {lm::State::Follow, lm::State::Detect, lm::State::Avoid, lm::State::Recover, lm::State::Search})
    EXPECT_STREQ(lm::state_flash_name(s, true), lm::state_text(s));
  for (lm::CalStatus s : {lm::CalStatus::Ok, lm::CalStatus::TooFewSamples, lm::CalStatus::Noisy,
                          lm::CalStatus::LowContrast, lm::CalStatus::Inverted})
    EXPECT_STREQ(lm::cal_status_flash_name(s), lm::cal_status_name(s));
}

}  // namespace
