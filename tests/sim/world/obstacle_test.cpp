// sim/src/world/obstacle.cpp: a free-standing box from its centre pose (how a
// Track places them by arc length is in track_test.cpp).
#include "sim/world/obstacle.h"

#include <gtest/gtest.h>

namespace {

using namespace lmsim::world;

double signed_area(const Quad& q) {
  double a = 0;
  for (size_t i = 0; i < q.size(); ++i) a += cross(q[i], q[(i + 1) % q.size()]);
  return a / 2;
}

TEST(WorldObstacle, KeepsItsPoseAndSizeAndIsFreeStanding) {
  const Obstacle o = make_obstacle(Pose{12, -3, 0.5}, 8, 4);
  EXPECT_EQ(o.width_cm, 8);
  EXPECT_EQ(o.depth_cm, 4);
  EXPECT_EQ(o.centre.x_cm, 12);
  EXPECT_EQ(o.centre.y_cm, -3);
  EXPECT_EQ(o.heading_rad, 0.5);
  EXPECT_EQ(o.at_cm, 0);
  EXPECT_EQ(o.offset_cm, 0);
}

// Facing +y, depth runs along y and width along x; the first corner is rear
// right (+x side), then counter-clockwise.
TEST(WorldObstacle, CornersOfABoxFacingNorth) {
  const Obstacle o = make_obstacle(Pose{10, 20, kPi / 2}, 8, 4);
  const Vec2 want[4] = {{14, 18}, {14, 22}, {6, 22}, {6, 18}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(o.corners[i].x_cm, want[i].x_cm, 1e-12) << i;
    EXPECT_NEAR(o.corners[i].y_cm, want[i].y_cm, 1e-12) << i;
  }
}

// Whatever the heading, the corners go counter-clockwise around width x depth.
TEST(WorldObstacle, CornersAreCounterClockwiseAtAnyHeading) {
  for (double h : {0.0, kPi / 3, kPi, -2.0, 5.0}) {
    const Obstacle o = make_obstacle(Pose{-7, 3, h}, 6, 10);
    EXPECT_NEAR(signed_area(o.corners), 60, 1e-9) << h;
  }
}

TEST(WorldObstacle, ContainsTable) {
  const Pose c{0, 0, deg_to_rad(30)};
  const Obstacle o = make_obstacle(c, 6, 10);  // 6 across, 10 along 30 degrees
  struct Case { Vec2 p; bool inside; const char* what; };
  const Case cases[] = {
      {{0, 0}, true, "centre"},
      {c.at(4.9, 0), true, "just inside the front"},
      {c.at(5.1, 0), false, "just past the front"},
      {c.at(-4.9, 2.9), true, "rear left, inside"},
      {c.at(0, 3.1), false, "past the left side"},
      {c.at(0, -3.1), false, "past the right side"},
      {c.at(5, 3), true, "on a corner"},
      {{5, 0}, true, "(5, 0): 4.33 along, 2.5 right"},
      {{0, 4}, false, "(0, 4): 2 along, 3.46 left"},
  };
  for (const Case& k : cases) EXPECT_EQ(o.contains(k.p), k.inside) << k.what;
}

TEST(WorldObstacle, HeaderExample) {
  const Obstacle box = make_obstacle(Pose{250, 0, 0}, 10, 10);
  EXPECT_TRUE(box.contains({246, 2}));
  EXPECT_FALSE(box.contains({244, 2}));
}

}  // namespace
