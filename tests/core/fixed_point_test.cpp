#include "core/fixed_point.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

struct DivCase { int32_t num, den, expected; };

TEST(FixedPoint, DivRoundHalfAwayFromZero) {
  const DivCase cases[] = {
      {0, 1000, 0},      {499, 1000, 0},    {500, 1000, 1},   {1499, 1000, 1},
      {1500, 1000, 2},   {-499, 1000, 0},   {-500, 1000, -1}, {-1500, 1000, -2},
      {7, 2, 4},         {-7, 2, -4},       {2000000000, 1000, 2000000},
  };
  for (const auto& c : cases) EXPECT_EQ(lm::div_round(c.num, c.den), c.expected) << c.num << "/" << c.den;
}

TEST(FixedPoint, Clamp) {
  EXPECT_EQ(lm::clamp32(-5, 0, 255), 0);
  EXPECT_EQ(lm::clamp32(300, 0, 255), 255);
  EXPECT_EQ(lm::clamp32(17, 0, 255), 17);
}

TEST(FixedPoint, IsqrtIsFloorOfSqrt) {
  const uint32_t values[] = {0u, 1u, 2u, 3u, 4u, 15u, 16u, 17u, 1177962700u, 4294967295u, 1073741824u};
  for (uint32_t v : values) {
    const uint32_t r = lm::isqrt32(v);
    EXPECT_LE(static_cast<uint64_t>(r) * r, v) << v;
    EXPECT_GT(static_cast<uint64_t>(r + 1) * (r + 1), v) << v;
  }
  for (uint32_t v = 0; v < 200000; v += 7) {
    EXPECT_EQ(lm::isqrt32(v), static_cast<uint32_t>(std::floor(std::sqrt(static_cast<double>(v))))) << v;
  }
}

}  // namespace
