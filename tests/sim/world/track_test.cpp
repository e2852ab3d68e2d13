#include "sim/world/track.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace lmsim::world;

Track make(std::vector<SegmentSpec> segments, Pose start = {}, std::vector<ObstaclePlacement> obstacles = {}) {
  TrackSpec spec;
  spec.start = start;
  spec.segments = std::move(segments);
  spec.obstacles = std::move(obstacles);
  return Track::from_spec(spec, "test");
}

// 100 cm east, a left quarter circle of radius 50, 100 cm north, a right
// quarter circle of radius 30 back to east.
Track mixed() {
  return make({SegmentSpec::straight(100), SegmentSpec::arc(50, 90), SegmentSpec::straight(100), SegmentSpec::arc(30, -90)});
}

TEST(WorldTrack, ClosedWhenItEndsWhereItStarts) {
  EXPECT_TRUE(Track::builtin("oval").closed());
  EXPECT_NEAR(Track::builtin("oval").length_cm(), 400 + 2 * kPi * 40, 1e-6);
  for (const char* open : {"paper", "curves15", "straight", "obstacle"}) EXPECT_FALSE(Track::builtin(open).closed()) << open;
}

TEST(WorldTrack, Length) {
  EXPECT_NEAR(mixed().length_cm(), 200 + 25 * kPi + 15 * kPi, 1e-9);
  EXPECT_NEAR(make({SegmentSpec::arc(20, -360)}).length_cm(), 40 * kPi, 1e-9);
}

TEST(WorldTrack, PointAtTable) {
  const Track t = mixed();
  const double a1 = 100 + 25 * kPi;  // end of the left arc
  const double a2 = a1 + 100;        // start of the right arc
  struct Case { double s, x, y, heading_deg; };
  const Case cases[] = {
      {-5, 0, 0, 0},                        // clamped
      {0, 0, 0, 0},
      {60, 60, 0, 0},
      {100, 100, 0, 0},
      {100 + 12.5 * kPi, 100 + 50 * std::sin(kPi / 4), 50 - 50 * std::cos(kPi / 4), 45},  // half-way round the left arc
      {a1, 150, 50, 90},
      {a1 + 40, 150, 90, 90},
      {a2, 150, 150, 90},
      {a2 + 7.5 * kPi, 180 - 30 * std::cos(kPi / 4), 150 + 30 * std::sin(kPi / 4), 45},  // half-way round the right arc
      {a2 + 15 * kPi, 180, 180, 0},
      {1e6, 180, 180, 0},                   // clamped
  };
  for (const Case& c : cases) {
    const Pose p = t.point_at(c.s);
    EXPECT_NEAR(p.x_cm, c.x, 1e-9) << c.s;
    EXPECT_NEAR(p.y_cm, c.y, 1e-9) << c.s;
    EXPECT_NEAR(wrap_angle(p.heading_rad - deg_to_rad(c.heading_deg)), 0, 1e-12) << c.s;
  }
}

TEST(WorldTrack, StartPoseIsHonoured) {
  const Track t = make({SegmentSpec::straight(100)}, Pose{10, 20, kPi / 2});
  const Pose p = t.point_at(30);
  EXPECT_NEAR(p.x_cm, 10, 1e-9);
  EXPECT_NEAR(p.y_cm, 50, 1e-9);
}

// Lateral is + when the point is left of the line's direction, on straights
// and on arcs turning either way, inside and outside the bend.
TEST(WorldTrack, ProjectTable) {
  const Track t = mixed();
  const double a1 = 100 + 25 * kPi, a2 = a1 + 100;
  const Vec2 lc{100, 50}, rc{180, 150};  // arc centres
  struct Case { Vec2 p; double s, lateral; const char* what; };
  const Case cases[] = {
      {{40, 3}, 40, 3, "left of the straight"},
      {{40, -2}, 40, -2, "right of the straight"},
      {lc + unit(-kPi / 4) * 45, 100 + 12.5 * kPi, 5, "inside the left arc"},
      {lc + unit(-kPi / 4) * 56, 100 + 12.5 * kPi, -6, "outside the left arc"},
      {{147, 70}, a1 + 20, 3, "left of the northbound straight"},
      {rc + unit(3 * kPi / 4) * 26, a2 + 7.5 * kPi, -4, "inside the right arc (right of the line)"},
      {rc + unit(3 * kPi / 4) * 33, a2 + 7.5 * kPi, 3, "outside the right arc (left of the line)"},
  };
  for (const Case& c : cases) {
    const Track::Projection pr = t.project(c.p);
    EXPECT_NEAR(pr.s_cm, c.s, 1e-9) << c.what;
    EXPECT_NEAR(pr.lateral_cm, c.lateral, 1e-9) << c.what;
    EXPECT_NEAR(pr.distance_cm, std::fabs(c.lateral), 1e-9) << c.what;
  }
}

TEST(WorldTrack, ProjectBeyondTheEnds) {
  const Track t = make({SegmentSpec::straight(100)});
  const Track::Projection before = t.project({-3, 4});
  EXPECT_EQ(before.s_cm, 0);
  EXPECT_NEAR(before.distance_cm, 5, 1e-12);
  EXPECT_NEAR(before.lateral_cm, 4, 1e-12);
  const Track::Projection after = t.project({110, 0});
  EXPECT_EQ(after.s_cm, 100);
  EXPECT_NEAR(after.distance_cm, 10, 1e-12);
}

// A loop that crosses its own start: the global projection picks whichever
// part is nearest, project_near the part being followed.
TEST(WorldTrack, ProjectNearOnACrossing) {
  const Track t = make({SegmentSpec::straight(100), SegmentSpec::arc(25, 270), SegmentSpec::straight(100)});
  // The last straight runs south along x = 75 and crosses the first at (75, 0).
  const Vec2 p{75.4, 0.5};
  const Track::Projection global = t.project(p);
  EXPECT_GT(global.s_cm, 100);
  EXPECT_NEAR(global.distance_cm, 0.4, 1e-9);
  const Track::Projection on_first = t.project_near(p, 70, 30);
  EXPECT_NEAR(on_first.s_cm, 75.4, 1e-9);
  EXPECT_NEAR(on_first.lateral_cm, 0.5, 1e-9);
  const double s_cross = 100 + 25 * 1.5 * kPi + 25;
  const Track::Projection on_last = t.project_near(p, s_cross, 30);
  EXPECT_NEAR(on_last.s_cm, s_cross - 0.5, 1e-9);
  EXPECT_NEAR(on_last.lateral_cm, 0.4, 1e-9);  // heading south, +x is on the left
  EXPECT_NEAR(t.black_fraction({75, 0}, 0.25), 1.0, 1e-12);  // both tapes at the crossing
}

TEST(WorldTrack, ProjectNearClampsToTheWindow) {
  const Track t = make({SegmentSpec::straight(300)});
  const Track::Projection pr = t.project_near({200, 1}, 50, 20);
  EXPECT_NEAR(pr.s_cm, 70, 1e-12);
  EXPECT_NEAR(pr.distance_cm, std::hypot(130.0, 1.0), 1e-9);
}

TEST(WorldTrack, BlackFractionAcrossTheTape) {
  const Track t = mixed();  // 2 cm tape
  const double s_left_arc = 100 + 12.5 * kPi, s_right_arc = 200 + 25 * kPi + 7.5 * kPi;
  for (double s : {40.0, s_left_arc, 150.0 + 25 * kPi, s_right_arc}) {
    const Pose p = t.point_at(s);
    EXPECT_NEAR(t.black_fraction(p.position(), 0.25), 1.0, 1e-12) << s;
    EXPECT_EQ(t.black_fraction(p.at(0, 5), 0.25), 0.0) << s;
    EXPECT_NEAR(t.black_fraction(p.at(0, 1), 0.25), 0.5, 0.01) << s;   // on the left edge
    EXPECT_NEAR(t.black_fraction(p.at(0, -1), 0.25), 0.5, 0.01) << s;  // on the right edge
    double last = 1.0;
    for (double off = 0.5; off <= 1.5; off += 0.02) {
      const double f = t.black_fraction(p.at(0, off), 0.25);
      EXPECT_LE(f, last + 1e-9) << s << " " << off;
      last = f;
    }
    EXPECT_EQ(last, 0.0);
  }
  EXPECT_EQ(t.black_fraction({-500, 300}, 0.25), 0.0);  // far outside
}

TEST(WorldTrack, ObstacleGeometry) {
  const Track t = make({SegmentSpec::straight(100), SegmentSpec::arc(50, 90)}, {}, {{50, 0, 10, 6}, {100 + 12.5 * kPi, 20, 8, 4}});
  ASSERT_EQ(t.obstacles().size(), 2u);
  const Obstacle& a = t.obstacles()[0];  // depth 6 along x, width 10 across
  EXPECT_NEAR(a.centre.x_cm, 50, 1e-12);
  EXPECT_NEAR(a.centre.y_cm, 0, 1e-12);
  const Vec2 corners[4] = {{47, -5}, {53, -5}, {53, 5}, {47, 5}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(a.corners[i].x_cm, corners[i].x_cm, 1e-12) << i;
    EXPECT_NEAR(a.corners[i].y_cm, corners[i].y_cm, 1e-12) << i;
  }
  EXPECT_TRUE(a.contains({52, 4}));
  EXPECT_FALSE(a.contains({54, 0}));
  const Obstacle& b = t.obstacles()[1];  // on the arc at 45 degrees, 20 cm left = towards the centre
  EXPECT_NEAR(b.heading_rad, kPi / 4, 1e-12);
  EXPECT_NEAR(distance(b.centre, {100, 50}), 30, 1e-9);
  EXPECT_NEAR(b.at_cm, 100 + 12.5 * kPi, 1e-12);
  EXPECT_EQ(b.offset_cm, 20);
  EXPECT_TRUE(b.contains(b.centre + unit(kPi / 4) * 1.9));   // along: depth 4
  EXPECT_FALSE(b.contains(b.centre + unit(kPi / 4) * 2.1));
  EXPECT_TRUE(b.contains(b.centre + left_of(kPi / 4) * 3.9));  // across: width 8
}

TEST(WorldTrack, BoundsOfArcs) {
  struct Case { std::vector<SegmentSpec> segs; Bounds b; };
  const Case cases[] = {
      {{SegmentSpec::arc(50, 180)}, {0, 0, 50, 100}},
      {{SegmentSpec::arc(50, -180)}, {0, -100, 50, 0}},
      {{SegmentSpec::arc(10, 360)}, {-10, 0, 10, 20}},
      {{SegmentSpec::straight(30), SegmentSpec::arc(10, 90)}, {0, 0, 40, 10}},
  };
  for (const Case& c : cases) {
    const Bounds b = make(c.segs).bounds();
    EXPECT_NEAR(b.min_x, c.b.min_x, 1e-9);
    EXPECT_NEAR(b.min_y, c.b.min_y, 1e-9);
    EXPECT_NEAR(b.max_x, c.b.max_x, 1e-9);
    EXPECT_NEAR(b.max_y, c.b.max_y, 1e-9);
  }
}

TEST(WorldTrack, PolylineSteps) {
  const Track t = mixed();
  const std::vector<Vec2> line = t.polyline(5);
  EXPECT_NEAR(line.front().x_cm, 0, 1e-12);
  EXPECT_NEAR(distance(line.back(), t.point_at(t.length_cm()).position()), 0, 1e-9);
  for (size_t i = 1; i < line.size(); ++i) EXPECT_LE(distance(line[i - 1], line[i]), 5 + 1e-9) << i;
  EXPECT_GE(line.size(), static_cast<size_t>(t.length_cm() / 5));
}

}  // namespace
