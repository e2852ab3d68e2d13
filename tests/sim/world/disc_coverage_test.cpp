#include "sim/world/disc_coverage.h"

#include <gtest/gtest.h>

namespace {

using namespace lmsim::world;

TEST(WorldDiscCoverage, HalfPlaneTable) {
  struct Case { double a, r, f; };
  const Case cases[] = {
      {-1, 1, 0}, {1, 1, 1}, {0, 1, 0.5}, {-2, 1, 0}, {2, 1, 1},
      {0.5, 1, 0.8044988904}, {-0.5, 1, 0.1955011096},  // circular segment areas
  };
  for (const Case& c : cases) EXPECT_NEAR(disc_fraction_below(c.a, c.r), c.f, 1e-9) << c.a;
}

TEST(WorldDiscCoverage, StripTable) {
  struct Case { double offset, half, r, f; };
  const Case cases[] = {
      {0, 1, 0.25, 1},            // small spot on the centre
      {5, 1, 0.25, 0},            // far away
      {1, 1, 0.25, 0.5},          // centre on the edge
      {-1, 1, 0.25, 0.5},         // either side
      {0.75, 1, 0.25, 1},         // just inside
      {1.25, 1, 0.25, 0},         // just outside
      {0, 0.5, 1, 0.6089977810},  // spot wider than the tape: 1 - 2 * segment beyond 0.5
      {1, 1, 0, 1},               // point sample on the edge counts as tape
      {1.0001, 1, 0, 0},
  };
  for (const Case& c : cases) EXPECT_NEAR(disc_fraction_in_strip(c.offset, c.half, c.r), c.f, 1e-9) << c.offset;
}

TEST(WorldDiscCoverage, MonotonicAcrossTheEdge) {
  double last = 1.0;
  for (double d = 0.5; d <= 1.5; d += 0.01) {
    const double f = disc_fraction_in_strip(d, 1, 0.25);
    EXPECT_LE(f, last + 1e-12) << d;
    last = f;
  }
  EXPECT_EQ(last, 0.0);
}

}  // namespace
