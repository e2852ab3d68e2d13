#include "core/median_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace {

TEST(MedianFilter, EmptyIsZero) {
  lm::MedianFilter<5> f;
  EXPECT_EQ(f.count(), 0);
  EXPECT_EQ(f.value(), 0);
}

// Before the window fills: median of what has been seen, lower middle when even.
TEST(MedianFilter, PartialWindowTable) {
  struct Case { std::vector<uint16_t> in; uint16_t expected; };
  const Case cases[] = {
      {{700}, 700},
      {{700, 100}, 100},          // even count: lower of the two
      {{700, 100, 400}, 400},
      {{700, 100, 400, 900}, 400},
      {{700, 100, 400, 900, 500}, 500},
  };
  for (const auto& c : cases) {
    lm::MedianFilter<5> f;
    for (uint16_t v : c.in) f.push(v);
    EXPECT_EQ(f.value(), c.expected) << "after " << c.in.size() << " samples";
    EXPECT_EQ(f.count(), c.in.size());
  }
}

TEST(MedianFilter, RejectsSingleSpikes) {
  lm::MedianFilter<5> f;
  const uint16_t in[] = {500, 502, 1023, 498, 501};  // one spike
  for (uint16_t v : in) f.push(v);
  EXPECT_EQ(f.value(), 501);
  f.push(0);  // window now 502, 1023, 498, 501, 0
  EXPECT_EQ(f.value(), 501);
}

TEST(MedianFilter, SlidesOverTheLastFive) {
  lm::MedianFilter<5> f;
  for (uint16_t v : {10, 20, 30, 40, 50}) f.push(v);
  EXPECT_EQ(f.value(), 30);
  for (uint16_t v : {900, 900, 900}) f.push(v);  // window 40 50 900 900 900
  EXPECT_EQ(f.value(), 900);
  EXPECT_EQ(f.count(), 5);
}

// Property: the median of a full window does not depend on sample order.
TEST(MedianFilter, InvariantUnderPermutation) {
  std::vector<uint16_t> w = {812, 3, 1023, 455, 455};
  std::sort(w.begin(), w.end());
  const uint16_t expected = w[2];
  do {
    lm::MedianFilter<5> f;
    for (uint16_t v : w) f.push(v);
    ASSERT_EQ(f.value(), expected);
  } while (std::next_permutation(w.begin(), w.end()));
}

TEST(MedianFilter, ResetForgets) {
  lm::MedianFilter<5> f;
  for (uint16_t v : {1, 2, 3}) f.push(v);
  f.reset();
  EXPECT_EQ(f.count(), 0);
  f.push(9);
  EXPECT_EQ(f.value(), 9);
}

}  // namespace
