#include "sim/world/geometry.h"

#include <gtest/gtest.h>

namespace {

using namespace lmsim::world;

TEST(WorldGeometry, WrapAngleTable) {
  struct Case { double in, out; };
  const Case cases[] = {
      {0, 0}, {kPi, kPi}, {-kPi, kPi}, {3 * kPi, kPi}, {2 * kPi, 0},
      {kPi / 2, kPi / 2}, {-kPi / 2, -kPi / 2}, {5 * kPi / 2, kPi / 2}, {-7 * kPi / 4, kPi / 4},
  };
  for (const Case& c : cases) EXPECT_NEAR(wrap_angle(c.in), c.out, 1e-12) << c.in;
}

TEST(WorldGeometry, RotateAndPoseOffsets) {
  const Vec2 r = rotate({1, 0}, kPi / 2);
  EXPECT_NEAR(r.x_cm, 0, 1e-12);
  EXPECT_NEAR(r.y_cm, 1, 1e-12);
  const Pose p{10, 0, kPi / 2};  // facing +y
  const Vec2 a = p.at(8, 2);     // 8 ahead, 2 to the left (= -x)
  EXPECT_NEAR(a.x_cm, 8, 1e-12);
  EXPECT_NEAR(a.y_cm, 8, 1e-12);
  EXPECT_NEAR(distance({0, 0}, {3, 4}), 5, 1e-12);
  EXPECT_GT(cross(unit(0), left_of(0)), 0);  // left is counter-clockwise
}

Quad square(double cx, double cy, double half) {
  return {Vec2{cx - half, cy - half}, Vec2{cx + half, cy - half}, Vec2{cx + half, cy + half}, Vec2{cx - half, cy + half}};
}

TEST(WorldGeometry, QuadOverlapTable) {
  struct Case { Quad b; bool overlaps; };
  const Case cases[] = {
      {square(0, 0, 1), true},                                    // same
      {square(1.5, 0, 1), true},                                  // half over
      {square(3, 0, 1), false},                                   // apart
      {square(2, 0, 1), true},                                    // touching edges
      // Diamonds off the corner: their bounding boxes overlap the square in both cases.
      {{Vec2{1.6, 0.6}, Vec2{2.6, 1.6}, Vec2{1.6, 2.6}, Vec2{0.6, 1.6}}, false},  // edge x + y = 2.2 misses (1, 1)
      {{Vec2{1.4, 0.4}, Vec2{2.4, 1.4}, Vec2{1.4, 2.4}, Vec2{0.4, 1.4}}, true},   // edge x + y = 1.8 cuts it
  };
  for (const Case& c : cases) EXPECT_EQ(overlap(square(0, 0, 1), c.b), c.overlaps) << c.b[0].x_cm;
}

TEST(WorldGeometry, NearestInWedgeTable) {
  const Quad box = square(50, 0, 5);  // face at x = 45
  struct Case { Pose apex; double half_deg; std::optional<double> expect; };
  const Case cases[] = {
      {{0, 0, 0}, 7.5, 45.0},                      // straight ahead: the face
      {{0, 0, kPi}, 7.5, std::nullopt},            // facing away
      {{0, 20, 0}, 7.5, std::nullopt},             // beside: box at 11-19 degrees off axis
      {{0, 10, 0}, 7.5, std::hypot(45.0, 5.0)},    // the face's top corner
      {{0, 12, 0}, 7.5, 7 / std::sin(deg_to_rad(7.5))},  // only the cone's edge reaches the top side
      {{50, 0, 0}, 7.5, 0.0},                      // inside
  };
  for (const Case& c : cases) {
    const auto d = nearest_in_wedge_cm(box, c.apex.position(), c.apex.heading_rad, deg_to_rad(c.half_deg));
    ASSERT_EQ(d.has_value(), c.expect.has_value()) << c.apex.y_cm;
    if (d) {
      EXPECT_NEAR(*d, *c.expect, 1e-9) << c.apex.y_cm;
    }
  }
}

}  // namespace
