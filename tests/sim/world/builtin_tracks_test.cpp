#include "sim/world/builtin_tracks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "sim/world/track.h"

namespace {

using namespace lmsim::world;

void expect_same_geometry(const Track& a, const Track& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.name(), b.name());
  EXPECT_EQ(a.line_width_cm(), b.line_width_cm());
  EXPECT_NEAR(a.start().x_cm, b.start().x_cm, 1e-9);
  EXPECT_NEAR(a.start().y_cm, b.start().y_cm, 1e-9);
  EXPECT_NEAR(a.start().heading_rad, b.start().heading_rad, 1e-12);
  ASSERT_EQ(a.segments().size(), b.segments().size());
  for (size_t i = 0; i < a.segments().size(); ++i) {
    const SegmentSpec &x = a.segments()[i].spec, &y = b.segments()[i].spec;
    EXPECT_EQ(x.kind, y.kind) << i;
    EXPECT_NEAR(x.length_cm, y.length_cm, 1e-9) << i;
    EXPECT_NEAR(x.radius_cm, y.radius_cm, 1e-9) << i;
    EXPECT_NEAR(x.angle_rad, y.angle_rad, 1e-12) << i;
  }
  ASSERT_EQ(a.obstacles().size(), b.obstacles().size());
  for (size_t i = 0; i < a.obstacles().size(); ++i) {
    const Obstacle &x = a.obstacles()[i], &y = b.obstacles()[i];
    EXPECT_NEAR(x.at_cm, y.at_cm, 1e-9);
    EXPECT_NEAR(x.offset_cm, y.offset_cm, 1e-9);
    EXPECT_NEAR(x.width_cm, y.width_cm, 1e-9);
    EXPECT_NEAR(x.depth_cm, y.depth_cm, 1e-9);
  }
  EXPECT_NEAR(a.length_cm(), b.length_cm(), 1e-9);
  const Pose ea = a.point_at(a.length_cm()), eb = b.point_at(b.length_cm());
  EXPECT_NEAR(distance(ea.position(), eb.position()), 0, 1e-6);
}

TEST(WorldBuiltinTracks, JsonRoundTrip) {
  for (const std::string& name : Track::builtin_names()) {
    const Track t = Track::builtin(name);
    expect_same_geometry(t, Track::from_json_text(t.to_json_text(), name), name);
  }
}

// sim/tracks/<name>.json are the copies users see and edit.
TEST(WorldBuiltinTracks, ShippedFilesMatch) {
  for (const std::string& name : Track::builtin_names()) {
    const std::string path = std::string(LM_SOURCE_DIR) + "/sim/tracks/" + name + ".json";
    expect_same_geometry(Track::builtin(name), Track::from_file(path), path);
  }
}

TEST(WorldBuiltinTracks, LoadFindsBuiltInsByName) {
  for (const std::string& name : Track::builtin_names()) EXPECT_EQ(Track::load(name).name(), name);
}

// The segment containing arc length s.
const TrackSegment& segment_at(const Track& t, double s) {
  for (const TrackSegment& seg : t.segments())
    if (s >= seg.s0_cm && s <= seg.s0_cm + seg.length_cm) return seg;
  return t.segments().back();
}

struct Sample { double s; Vec2 p; };

std::vector<Sample> samples(const Track& t, double step_cm) {
  std::vector<Sample> out;
  for (double s = 0; s < t.length_cm(); s += step_cm) out.push_back({s, t.point_at(s).position()});
  out.push_back({t.length_cm(), t.point_at(t.length_cm()).position()});
  return out;
}

double distance_to_quad(const Quad& q, Vec2 p) {
  if (contains(q, p)) return 0;
  double best = 1e18;
  for (size_t i = 0; i < q.size(); ++i) {
    const Vec2 a = q[i], d = q[(i + 1) % q.size()] - a;
    const double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
    best = std::min(best, distance(a + d * t, p));
  }
  return best;
}

TEST(WorldBuiltinTracks, PaperFitsTheFiveByFiveMetreArea) {
  const Track t = Track::builtin("paper");
  const Bounds b = t.bounds();
  // Centreline inside 0..500 cm, with room for the chassis (half-diagonal 12.5 cm) to spare.
  EXPECT_GE(b.min_x, 25);
  EXPECT_GE(b.min_y, 25);
  EXPECT_LE(b.max_x, 475);
  EXPECT_LE(b.max_y, 475);
  for (const Sample& x : samples(t, 1.0)) {
    EXPECT_TRUE(x.p.x_cm >= 0 && x.p.x_cm <= 500 && x.p.y_cm >= 0 && x.p.y_cm <= 500) << x.s;
  }
}

TEST(WorldBuiltinTracks, PaperHasThePapersFeatures) {
  const Track t = Track::builtin("paper");
  EXPECT_GE(t.length_cm(), 1200);
  EXPECT_LE(t.length_cm(), 2000);
  std::set<double> left, right;
  bool five_metre_straight = false, s_turn = false;
  const auto& segs = t.segments();
  for (size_t i = 0; i < segs.size(); ++i) {
    if (!segs[i].is_arc()) {
      five_metre_straight |= segs[i].length_cm >= 500;
      continue;
    }
    (segs[i].turn > 0 ? left : right).insert(segs[i].spec.radius_cm);
    if (i + 1 < segs.size() && segs[i + 1].is_arc() && segs[i + 1].turn == -segs[i].turn) s_turn = true;
  }
  EXPECT_TRUE(five_metre_straight);
  EXPECT_TRUE(s_turn);
  for (double r : {15.0, 25.0, 35.0, 50.0}) EXPECT_TRUE(left.count(r) || right.count(r)) << r;
  EXPECT_FALSE(left.empty());
  EXPECT_FALSE(right.empty());
  EXPECT_EQ(*std::min_element(left.begin(), left.end()), 15);
  EXPECT_EQ(*std::min_element(right.begin(), right.end()), 15);
}

TEST(WorldBuiltinTracks, PaperObstacleSitsOnALongStraight) {
  const Track t = Track::builtin("paper");
  ASSERT_EQ(t.obstacles().size(), 1u);
  const Obstacle& o = t.obstacles()[0];
  EXPECT_EQ(o.offset_cm, 0);
  EXPECT_EQ(o.width_cm, 10);
  EXPECT_EQ(o.depth_cm, 10);
  EXPECT_GE(o.at_cm, 500);  // well after the start: the robot is following by then
  const TrackSegment& seg = segment_at(t, o.at_cm);
  EXPECT_FALSE(seg.is_arc());
  EXPECT_GE(o.at_cm - seg.s0_cm, 150);                 // straight line before it
  EXPECT_GE(seg.s0_cm + seg.length_cm - o.at_cm, 150);  // and after it, to rejoin on
  // No other part of the line within 60 cm of the box.
  for (const Sample& x : samples(t, 1.0)) {
    if (std::fabs(x.s - o.at_cm) < 70) continue;
    EXPECT_GE(distance_to_quad(o.corners, x.p), 60) << x.s;
  }
}

// Parts of the line that are not consecutive (more than 100 cm apart along it)
// stay 40 cm apart, so a sensor never sees the wrong part.
TEST(WorldBuiltinTracks, PaperPartsStayApart) {
  const Track t = Track::builtin("paper");
  const std::vector<Sample> pts = samples(t, 2.0);
  double closest = 1e18;
  for (size_t i = 0; i < pts.size(); ++i)
    for (size_t j = i + 1; j < pts.size(); ++j)
      if (pts[j].s - pts[i].s > 100) closest = std::min(closest, distance(pts[i].p, pts[j].p));
  EXPECT_GE(closest, 40);
}

TEST(WorldBuiltinTracks, Curves15) {
  const Track t = Track::builtin("curves15");
  EXPECT_GE(t.length_cm(), 400);
  EXPECT_LE(t.length_cm(), 600);
  EXPECT_TRUE(t.obstacles().empty());
  int left = 0, right = 0, s_turns = 0;
  const auto& segs = t.segments();
  for (size_t i = 0; i < segs.size(); ++i) {
    if (!segs[i].is_arc()) continue;
    EXPECT_EQ(segs[i].spec.radius_cm, 15) << i;
    (segs[i].turn > 0 ? left : right)++;
    if (i + 1 < segs.size() && segs[i + 1].is_arc() && segs[i + 1].turn == -segs[i].turn) ++s_turns;
  }
  EXPECT_GE(left, 1);
  EXPECT_GE(right, 1);
  EXPECT_EQ(s_turns, 1);
  const std::vector<Sample> pts = samples(t, 2.0);
  for (size_t i = 0; i < pts.size(); ++i)
    for (size_t j = i + 1; j < pts.size(); ++j)
      if (pts[j].s - pts[i].s > 100) {
        EXPECT_GE(distance(pts[i].p, pts[j].p), 40) << pts[i].s << " " << pts[j].s;
      }
}

TEST(WorldBuiltinTracks, StraightAndObstacle) {
  const Track s = Track::builtin("straight");
  EXPECT_EQ(s.length_cm(), 500);
  EXPECT_TRUE(s.obstacles().empty());
  const Track o = Track::builtin("obstacle");
  EXPECT_EQ(o.length_cm(), 400);
  ASSERT_EQ(o.obstacles().size(), 1u);
  EXPECT_EQ(o.obstacles()[0].at_cm, 200);
  EXPECT_NEAR(o.obstacles()[0].centre.x_cm, 200, 1e-12);
}

}  // namespace
