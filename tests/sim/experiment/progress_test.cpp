#include "sim/experiment/progress.h"

#include <gtest/gtest.h>

namespace {

using namespace lmsim::experiment;

TEST(ExperimentProgress, DurationsTable) {
  struct Case {
    double s;
    const char* text;
  };
  const Case cases[] = {{0, "0s"}, {0.4, "0s"}, {42, "42s"}, {59.6, "1m00s"}, {185, "3m05s"},
                        {3599, "59m59s"}, {3720, "1h02m"}, {-3, "0s"}};
  for (const Case& c : cases) EXPECT_EQ(format_duration(c.s), c.text) << c.s;
}

TEST(ExperimentProgress, BarCountsAndTimeLeft) {
  // 120 of 500 in 65 s: 65 / 120 * 380 = 205.8 s left.
  EXPECT_EQ(progress_text(120, 500, 65), "[####................]  120/500 trials  1m05s elapsed, ~3m26s left");
  EXPECT_EQ(progress_text(0, 10, 0), "[....................]  0/10 trials  0s elapsed");
  EXPECT_EQ(progress_text(10, 10, 30), "[####################]  10/10 trials  30s elapsed");
}

}  // namespace
