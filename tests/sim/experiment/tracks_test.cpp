// sim/src/experiment/tracks.cpp: each experiment track, read back through the
// JSON reader as the twin would, against its description in tracks.h.
#include "sim/experiment/tracks.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/world/robot.h"
#include "sim/world/track.h"

namespace {

using namespace lmsim::experiment;
using namespace lmsim::world;

Track read(const std::string& json) { return Track::from_json_text(json, "experiment"); }

TEST(ExperimentTracks, FigureIsTwoNinetyDegreeCurvesBetweenStraights) {
  const Track t = read(figure_track_json());
  EXPECT_EQ(t.name(), "two-curves");
  EXPECT_TRUE(t.obstacles().empty());
  ASSERT_EQ(t.segments().size(), 5u);
  EXPECT_NEAR(t.length_cm(), 300 + 30 * kPi, 1e-9);  // the 3.9 m of the header
  EXPECT_EQ(t.segments()[1].turn, 1);
  EXPECT_EQ(t.segments()[3].turn, -1);
  // East 100, round R30 to north, 100 north, round R30 back to east, 100 east.
  const Pose end = t.point_at(t.length_cm());
  EXPECT_NEAR(end.x_cm, 260, 1e-9);
  EXPECT_NEAR(end.y_cm, 160, 1e-9);
  EXPECT_NEAR(wrap_angle(end.heading_rad), 0, 1e-12);
}

TEST(ExperimentTracks, CourseIsThePaperTrackWithoutItsObstacle) {
  const Track course = read(course_track_json());
  const Track paper = Track::builtin("paper");
  EXPECT_EQ(course.name(), "paper-course");
  EXPECT_TRUE(course.obstacles().empty());
  EXPECT_FALSE(paper.obstacles().empty());
  ASSERT_EQ(course.segments().size(), paper.segments().size());
  EXPECT_NEAR(course.length_cm(), paper.length_cm(), 1e-9);
  EXPECT_NEAR(course.length_cm(), 1810, 10);  // "18.1 m"
}

// The window where Table V measures speed lies on the 5 m straight, about
// 50 cm clear of the curves at both ends.
TEST(ExperimentTracks, CourseStraightWindowIsOnOneStraight) {
  const Track course = read(course_track_json());
  bool found = false;
  for (const TrackSegment& s : course.segments()) {
    if (kCourseStraightFromCm < s.s0_cm || kCourseStraightFromCm > s.s0_cm + s.length_cm) continue;
    found = true;
    EXPECT_FALSE(s.is_arc());
    EXPECT_GE(s.length_cm, 500);
    EXPECT_LE(s.s0_cm + 40, kCourseStraightFromCm);
    EXPECT_GE(s.s0_cm + s.length_cm - 40, kCourseStraightToCm);
  }
  EXPECT_TRUE(found);
}

TEST(ExperimentTracks, PaperAndEncounterAreTheBuiltIns) {
  const Track paper = read(paper_track_json());
  EXPECT_EQ(paper.name(), "paper");
  EXPECT_EQ(paper.obstacles().size(), 1u);
  const Track encounter = read(encounter_track_json());
  EXPECT_EQ(encounter.name(), "obstacle");
  EXPECT_EQ(encounter.length_cm(), 400);
  ASSERT_EQ(encounter.obstacles().size(), 1u);
  EXPECT_EQ(encounter.obstacles()[0].at_cm, 200);
}

TEST(ExperimentTracks, SonarSitsAtTheChassisFront) {
  EXPECT_EQ(sonar_ahead_of_axle_cm(), RobotParams{}.sonar_ahead_cm);
  EXPECT_EQ(RobotParams{}.sonar_ahead_cm, RobotParams{}.axle_from_front_cm);  // on the front edge
}

TEST(ExperimentTracks, BenchBoxFollowsTheRobotsSonar) {
  const Track t = Track::from_json_text(bench_track_json(20, 11), "bench");
  const Obstacle& o = t.obstacles().at(0);
  EXPECT_NEAR(o.centre.x_cm - o.depth_cm / 2, 11 + 20, 1e-12);
}

// The box's near face is d cm ahead of the sonar of a robot at the start.
TEST(ExperimentTracks, BenchTable) {
  struct Case { double d; const char* name; };
  const Case cases[] = {{20, "bench-20cm"}, {12.5, "bench-12.5cm"}, {0, "bench-0cm"}};
  for (const Case& c : cases) {
    const Track t = read(bench_track_json(c.d));
    EXPECT_EQ(t.name(), c.name);
    ASSERT_EQ(t.segments().size(), 1u);
    EXPECT_EQ(t.length_cm(), 150);
    ASSERT_EQ(t.obstacles().size(), 1u);
    const Obstacle& o = t.obstacles()[0];
    EXPECT_EQ(o.width_cm, 10);
    EXPECT_EQ(o.depth_cm, 10);
    EXPECT_EQ(o.offset_cm, 0);
    EXPECT_NEAR(o.at_cm, 14 + c.d + 5, 1e-12) << c.name;  // axle 14 cm behind the front, half the depth
    EXPECT_NEAR(o.centre.x_cm - o.depth_cm / 2 - sonar_ahead_of_axle_cm(), c.d, 1e-12) << c.name;
  }
}

TEST(ExperimentTracks, HairpinTable) {
  for (double angle : {110.0, -120.0, 180.0}) {
    const Track t = read(hairpin_track_json(angle));
    EXPECT_EQ(t.name(), "hairpin");
    ASSERT_EQ(t.segments().size(), 3u);
    EXPECT_EQ(t.segments()[0].length_cm, 100);
    const SegmentSpec& corner = t.segments()[1].spec;
    EXPECT_EQ(corner.radius_cm, 1);  // as tight as a 2 cm tape allows
    EXPECT_NEAR(rad_to_deg(corner.angle_rad), angle, 1e-9);
    EXPECT_EQ(t.segments()[2].length_cm, 150);
    EXPECT_NEAR(t.length_cm(), 250 + deg_to_rad(std::fabs(angle)), 1e-9) << angle;
    EXPECT_TRUE(t.obstacles().empty());
  }
}

TEST(ExperimentTracks, LongStraightIsNamedForItsLength) {
  const Track t = read(long_straight_track_json(2000));
  EXPECT_EQ(t.name(), "straight-2000cm");
  ASSERT_EQ(t.segments().size(), 1u);
  EXPECT_EQ(t.length_cm(), 2000);
  EXPECT_EQ(read(long_straight_track_json(750.5)).name(), "straight-750.5cm");
}

}  // namespace
