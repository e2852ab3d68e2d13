// sim/src/suggest.cpp: "did you mean ...?" for commands, options and keys.
#include "sim/suggest.h"

#include <gtest/gtest.h>

namespace {

TEST(Suggest, EditDistance) {
  struct Case { const char* a; const char* b; size_t d; };
  for (const Case& c : {Case{"", "", 0}, Case{"run", "run", 0}, Case{"rn", "run", 1}, Case{"trak", "track", 1},
                        Case{"widht", "width", 1}, Case{"tune", "run", 2}, Case{"", "abc", 3}})
    EXPECT_EQ(lmsim::edit_distance(c.a, c.b), c.d) << c.a << " " << c.b;
}

TEST(Suggest, ClosestIsATypoOrNothing) {
  const std::vector<std::string> commands = {"replay", "bench", "board", "run", "experiment", "tune"};
  EXPECT_EQ(lmsim::closest("rn", commands), "run");
  EXPECT_EQ(lmsim::closest("replya", commands), "replay");
  EXPECT_EQ(lmsim::closest("experimnt", commands), "experiment");
  EXPECT_EQ(lmsim::closest("frobnicate", commands), "");
  EXPECT_EQ(lmsim::closest("line_widht_cm", {"name", "line_width_cm", "start"}), "line_width_cm");
  // Too far for a typo, but a whole part of one name: the unit left off.
  EXPECT_EQ(lmsim::closest("offset", {"at_cm", "offset_cm", "width_cm", "depth_cm"}), "offset_cm");
  EXPECT_EQ(lmsim::closest("width", {"name", "line_width_cm", "start", "segments"}), "line_width_cm");
  EXPECT_EQ(lmsim::closest("cm", {"at_cm", "offset_cm"}), "");  // a part of two: no guess
}

}  // namespace
