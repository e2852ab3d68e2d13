// sim/src/world/track_segment.cpp: one straight or arc on its own, queried on
// local arc lengths (Track's stitching of pieces is in track_test.cpp).
#include "sim/world/track_segment.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace lmsim::world;

TrackSegment straight(double length, Pose start = {}) { return TrackSegment::place(SegmentSpec::straight(length), start, 0); }
TrackSegment arc(double radius, double angle_deg, Pose start = {}) {
  return TrackSegment::place(SegmentSpec::arc(radius, angle_deg), start, 0);
}

double deg(double d) { return deg_to_rad(d); }

TEST(WorldTrackSegment, PlaceKeepsSpecStartAndLength) {
  const TrackSegment s = TrackSegment::place(SegmentSpec::straight(50), Pose{10, 20, kPi / 2}, 30);
  EXPECT_EQ(s.s0_cm, 30);
  EXPECT_EQ(s.length_cm, 50);
  EXPECT_EQ(s.start.x_cm, 10);
  EXPECT_FALSE(s.is_arc());
  EXPECT_EQ(s.turn, 0);
  // A right turn has a positive length too.
  EXPECT_NEAR(arc(25, -90).length_cm, 12.5 * kPi, 1e-12);
}

// The centre of a turn lies one radius to the side it turns to.
TEST(WorldTrackSegment, ArcCentreAndTurnSide) {
  struct Case { double radius, angle_deg; Pose start; double turn; Vec2 centre; };
  const Case cases[] = {
      {25, 90, {0, 0, 0}, 1, {0, 25}},
      {20, -90, {0, 0, 0}, -1, {0, -20}},
      {10, 180, {100, 50, kPi}, 1, {100, 40}},  // facing -x: left is -y
      {10, -45, {0, 0, kPi / 2}, -1, {10, 0}},  // facing +y: right is +x
  };
  for (const Case& c : cases) {
    const TrackSegment s = arc(c.radius, c.angle_deg, c.start);
    EXPECT_TRUE(s.is_arc());
    EXPECT_EQ(s.turn, c.turn) << c.angle_deg;
    EXPECT_NEAR(s.centre.x_cm, c.centre.x_cm, 1e-12) << c.angle_deg;
    EXPECT_NEAR(s.centre.y_cm, c.centre.y_cm, 1e-12) << c.angle_deg;
  }
}

TEST(WorldTrackSegment, PointAtTable) {
  const double r45 = std::sqrt(0.5);
  struct Case { TrackSegment seg; double s, x, y, heading_deg; const char* what; };
  const Case cases[] = {
      {straight(50, {10, 20, kPi / 2}), 20, 10, 40, 90, "northbound straight"},
      {straight(50, {10, 20, kPi / 2}), -5, 10, 20, 90, "clamped to the start"},
      {straight(50, {10, 20, kPi / 2}), 80, 10, 70, 90, "clamped to the end"},
      {straight(10, {0, 0, std::atan2(3.0, 4.0)}), 5, 4, 3, rad_to_deg(std::atan2(3.0, 4.0)), "3-4-5 diagonal"},
      {arc(25, 90), 0, 0, 0, 0, "left arc start"},
      {arc(25, 90), 6.25 * kPi, 25 * r45, 25 - 25 * r45, 45, "left arc half-way"},
      {arc(25, 90), 12.5 * kPi, 25, 25, 90, "left arc end"},
      {arc(25, 90), 1e6, 25, 25, 90, "left arc clamped"},
      {arc(20, -90), 5 * kPi, 20 * r45, -20 + 20 * r45, -45, "right arc half-way"},
      {arc(20, -90), 10 * kPi, 20, -20, -90, "right arc end"},
      {arc(10, 180, {100, 50, kPi}), 5 * kPi, 90, 40, 270, "U-turn from facing -x, half-way: facing south"},
      {arc(10, 180, {100, 50, kPi}), 10 * kPi, 100, 30, 0, "U-turn end: facing +x"},
  };
  for (const Case& c : cases) {
    const Pose p = c.seg.point_at(c.s);
    EXPECT_NEAR(p.x_cm, c.x, 1e-9) << c.what;
    EXPECT_NEAR(p.y_cm, c.y, 1e-9) << c.what;
    EXPECT_NEAR(wrap_angle(p.heading_rad - deg(c.heading_deg)), 0, 1e-12) << c.what;
  }
}

// The box includes the circle's extreme points that the sweep passes, not
// just the two ends.
TEST(WorldTrackSegment, BoundingBoxTable) {
  const double r45 = std::sqrt(0.5);
  struct Case { TrackSegment seg; Bounds box; const char* what; };
  const Case cases[] = {
      {straight(50, {10, 20, kPi / 2}), {10, 20, 10, 70}, "straight"},
      {arc(10, 90), {0, 0, 10, 10}, "quarter: ends only"},
      {arc(10, 90, {0, 0, deg(-45)}), {0, -10 + 10 * r45, 20 * r45, 0}, "left quarter dips through its bottom"},
      {arc(10, -90, {0, 0, deg(45)}), {0, 0, 20 * r45, 10 - 10 * r45}, "right quarter rises through its top"},
      {arc(10, 270), {-10, 0, 10, 20}, "three quarters: right, top and left"},
  };
  for (const Case& c : cases) {
    EXPECT_NEAR(c.seg.box.min_x, c.box.min_x, 1e-9) << c.what;
    EXPECT_NEAR(c.seg.box.min_y, c.box.min_y, 1e-9) << c.what;
    EXPECT_NEAR(c.seg.box.max_x, c.box.max_x, 1e-9) << c.what;
    EXPECT_NEAR(c.seg.box.max_y, c.box.max_y, 1e-9) << c.what;
  }
}

struct NearestCase {
  Vec2 p;
  double lo, hi;
  double s, lateral, distance;
  const char* what;
};

void expect_nearest(const TrackSegment& seg, const NearestCase& c) {
  const TrackSegment::Nearest n = seg.nearest(c.p, c.lo, c.hi);
  EXPECT_NEAR(n.local_s_cm, c.s, 1e-9) << c.what;
  EXPECT_NEAR(n.lateral_cm, c.lateral, 1e-9) << c.what;
  EXPECT_NEAR(n.distance_cm, c.distance, 1e-9) << c.what;
}

TEST(WorldTrackSegment, NearestOnAStraightTable) {
  const TrackSegment seg = straight(100);
  const NearestCase cases[] = {
      {{30, 4}, 0, 100, 30, 4, 4, "left"},
      {{30, -2.5}, 0, 100, 30, -2.5, 2.5, "right"},
      {{-3, 4}, 0, 100, 0, 4, 5, "before the start"},
      {{110, 0}, 0, 100, 100, 0, 10, "past the end"},
      {{10, 0}, 20, 60, 20, 0, 10, "before the range"},
      {{70, -1}, 20, 60, 60, -1, std::hypot(10.0, 1.0), "past the range"},
  };
  for (const NearestCase& c : cases) expect_nearest(seg, c);
}

TEST(WorldTrackSegment, NearestOnALeftArcTable) {
  const TrackSegment seg = arc(25, 90);  // centre (0, 25), (0, 0) to (25, 25)
  const double len = seg.length_cm, third = len / 3;
  const Vec2 c = seg.centre;
  // On the circle 15 degrees behind the range's start: the chord to it runs
  // inside the bend, 2 r sin^2(7.5 deg) to the left of the tangent.
  const Vec2 behind = c + unit(deg(-75)) * 25;
  const double chord = 50 * std::sin(deg(7.5));
  const NearestCase cases[] = {
      {c + unit(deg(-45)) * 20, 0, len, len / 2, 5, 5, "inside the bend: left"},
      {c + unit(deg(-45)) * 31, 0, len, len / 2, -6, 6, "outside the bend: right"},
      {{25, 0}, 0, len, len / 2, 25 - 25 * std::sqrt(2.0), 25 * std::sqrt(2.0) - 25, "the square's corner: outside"},
      {{-5, -1}, 0, len, 0, -1, std::hypot(5.0, 1.0), "behind the start"},
      {{26, 30}, 0, len, len, -1, std::hypot(1.0, 5.0), "past the end"},
      {behind, third, 2 * third, third, 50 * std::pow(std::sin(deg(7.5)), 2), chord, "before a sub-range"},
  };
  for (const NearestCase& k : cases) expect_nearest(seg, k);
}

// Turning right, inside the bend is right of the line: the sign flips.
TEST(WorldTrackSegment, NearestOnARightArcTable) {
  const TrackSegment seg = arc(20, -90);  // centre (0, -20)
  const Vec2 c = seg.centre;
  const NearestCase cases[] = {
      {c + unit(deg(45)) * 15, 0, seg.length_cm, 5 * kPi, -5, 5, "inside the bend: right"},
      {c + unit(deg(45)) * 23, 0, seg.length_cm, 5 * kPi, 3, 3, "outside the bend: left"},
  };
  for (const NearestCase& k : cases) expect_nearest(seg, k);
}

// A full circle: a point just short of closing the loop is near its end, not
// its start (the angle wraps once, not into the negative).
TEST(WorldTrackSegment, NearestOnAFullCircleNearTheEnd) {
  const TrackSegment seg = arc(10, 360);  // start angle -90 degrees about (0, 10)
  expect_nearest(seg, {seg.centre + unit(deg(-91)) * 12, 0, seg.length_cm, 10 * deg(359), -2, 2, "1 degree short"});
}

// Every point of the arc is one radius from the centre: any end will do, on
// the left of the tangent.
TEST(WorldTrackSegment, NearestFromTheCentreIsOneRadiusAway) {
  const TrackSegment seg = arc(25, 90);
  const TrackSegment::Nearest n = seg.nearest(seg.centre, 0, seg.length_cm);
  EXPECT_NEAR(n.distance_cm, 25, 1e-9);
  EXPECT_NEAR(n.lateral_cm, 25, 1e-9);
  EXPECT_TRUE(n.local_s_cm == 0 || n.local_s_cm == seg.length_cm) << n.local_s_cm;
}

}  // namespace
