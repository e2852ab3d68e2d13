// sim/src/world/track_spec.cpp: segment lengths, number formatting and
// validate() called directly on a TrackSpec. The JSON reader's messages are in
// track_json_test.cpp; here are the values JSON cannot carry (inf, NaN) and the
// limits themselves.
#include "sim/world/track_spec.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "sim/error.h"

namespace {

using namespace lmsim::world;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

TrackSpec spec_of(std::vector<SegmentSpec> segments, std::vector<ObstaclePlacement> obstacles = {}) {
  TrackSpec t;
  t.segments = std::move(segments);
  t.obstacles = std::move(obstacles);
  return t;
}

ObstaclePlacement box_at(double at_cm) {
  ObstaclePlacement o;
  o.at_cm = at_cm;
  return o;
}

std::string message_of(const TrackSpec& t) {
  try {
    validate(t, "code");
  } catch (const lmsim::SimError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(WorldTrackSpec, ArcLengthTable) {
  struct Case { SegmentSpec seg; double length; };
  const Case cases[] = {
      {SegmentSpec::straight(42), 42},
      {SegmentSpec::arc(25, 90), 12.5 * kPi},
      {SegmentSpec::arc(25, -90), 12.5 * kPi},  // a right turn is as long
      {SegmentSpec::arc(10, 360), 20 * kPi},
      {SegmentSpec::arc(40, 45), 10 * kPi},
  };
  for (const Case& c : cases) EXPECT_NEAR(c.seg.arc_length_cm(), c.length, 1e-12) << c.seg.radius_cm;
}

TEST(WorldTrackSpec, TotalLengthSumsTheSegments) {
  EXPECT_EQ(total_length_cm(TrackSpec{}), 0);
  EXPECT_NEAR(total_length_cm(spec_of({SegmentSpec::straight(100), SegmentSpec::arc(20, -180), SegmentSpec::straight(7.5)})),
              107.5 + 20 * kPi, 1e-12);
}

TEST(WorldTrackSpec, FormatNumberTable) {
  struct Case { double v; const char* text; };
  const Case cases[] = {
      {-5, "-5"},     {612.4, "612.4"},        {0.001, "0.001"},  {0, "0"},     {100, "100"},
      {1.0 / 3, "0.333333"},                   {1234567, "1.23457e+06"},        {2.5e-7, "2.5e-07"},
      {kInf, "inf"},  {-kInf, "-inf"},         {kNan, "nan"},
  };
  for (const Case& c : cases) EXPECT_EQ(format_number(c.v), c.text) << c.v;
}

// Each limit is inclusive where the header says so.
TEST(WorldTrackSpec, ValidateAcceptsTheLimits) {
  const double quarter = total_length_cm(spec_of({SegmentSpec::arc(25, 90)}));
  struct Case { TrackSpec spec; const char* what; };
  std::vector<Case> cases = {
      {spec_of({SegmentSpec::arc(1, 90)}), "radius exactly half of the 2 cm tape"},
      {spec_of({SegmentSpec::arc(10, 360)}), "a full left circle"},
      {spec_of({SegmentSpec::arc(10, -360)}), "a full right circle"},
      {spec_of({SegmentSpec::arc(25, 90)}, {box_at(0), box_at(quarter)}), "obstacles at both ends"},
      {spec_of({SegmentSpec::straight(1e-3)}), "a tiny straight"},
  };
  TrackSpec wide = spec_of({SegmentSpec::arc(5, 30)});
  wide.line_width_cm = kMaxLineWidthCm;
  cases.push_back({wide, "widest tape, radius half of it"});
  TrackSpec away = spec_of({SegmentSpec::straight(10)}, {box_at(5)});
  away.obstacles[0].offset_cm = -250;
  away.start = {-kMaxCoordinateCm, 3e4, -6};  // -6 rad: -343.8 deg
  cases.push_back({away, "far start, box well right of the line"});
  for (const Case& c : cases) EXPECT_EQ(message_of(c.spec), "(no error)") << c.what;
}

// The values a JSON file cannot hold, and the exact limits; every message
// starts with the source and names the key.
TEST(WorldTrackSpec, ValidateErrorTable) {
  struct Case { TrackSpec spec; std::string message; };
  std::vector<Case> cases;
  auto add = [&](TrackSpec t, const std::string& m) { cases.push_back({std::move(t), "code: " + m}); };
  const TrackSpec one = spec_of({SegmentSpec::straight(100)});

  TrackSpec t = one;
  t.line_width_cm = kNan;
  add(t, "line_width_cm: expected a number in (0, 10], got nan");
  t.line_width_cm = 10.5;
  add(t, "line_width_cm: expected a number in (0, 10], got 10.5");
  t = one;
  t.start.x_cm = kInf;
  add(t, "start.x_cm: expected a number in [-100000, 100000], got inf");
  t = one;
  t.start.y_cm = kNan;
  add(t, "start.y_cm: expected a number in [-100000, 100000], got nan");
  t = one;
  t.start.heading_rad = -kInf;
  add(t, "start.heading_deg: expected a number in [-360, 360], got -inf");

  add(spec_of({SegmentSpec::straight(kInf)}), "segments[0].length_cm: expected a finite number > 0, got inf");
  add(spec_of({SegmentSpec::straight(10), SegmentSpec::arc(kNan, 90)}), "segments[1].radius_cm: expected a finite number > 0, got nan");
  t = spec_of({SegmentSpec::arc(1.2, 90)});
  t.line_width_cm = 3;
  add(t, "segments[0].radius_cm: expected a number >= 1.5 (half of line_width_cm), got 1.2");
  add(spec_of({SegmentSpec::arc(10, -360.5)}), "segments[0].angle_deg: expected a non-zero number in [-360, 360], got -360.5");
  add(spec_of({SegmentSpec::arc(10, kNan)}), "segments[0].angle_deg: expected a non-zero number in [-360, 360], got nan");

  add(spec_of({SegmentSpec::straight(10)}, {box_at(kNan)}), "obstacles[0].at_cm: expected a number >= 0, got nan");
  // The track's length is shown to one decimal: 12.5 pi = 39.27 cm.
  add(spec_of({SegmentSpec::arc(25, 90)}, {box_at(40)}), "obstacles[0].at_cm: 40 is beyond the end of the track (39.3 cm)");
  t = spec_of({SegmentSpec::straight(10)}, {box_at(5)});
  t.obstacles[0].offset_cm = kInf;
  add(t, "obstacles[0].offset_cm: expected a number in [-1000, 1000], got inf");
  t = spec_of({SegmentSpec::straight(10)}, {box_at(1), box_at(2)});
  t.obstacles[1].width_cm = kNan;
  add(t, "obstacles[1].width_cm: expected a number > 0, got nan");
  t = spec_of({SegmentSpec::straight(10)}, {box_at(1)});
  t.obstacles[0].depth_cm = kInf;
  add(t, "obstacles[0].depth_cm: expected a number in [0, 1000], got inf");

  for (const Case& c : cases) EXPECT_EQ(message_of(c.spec), c.message);
}

// Checked in order: the tape first, then the segments, then the obstacles.
TEST(WorldTrackSpec, ValidateReportsTheFirstProblem) {
  TrackSpec t = spec_of({SegmentSpec::straight(-1), SegmentSpec::arc(0, 90)}, {box_at(-1)});
  t.line_width_cm = 0;
  EXPECT_NE(message_of(t).find(": line_width_cm:"), std::string::npos) << message_of(t);
  t.line_width_cm = 2;
  EXPECT_NE(message_of(t).find(": segments[0].length_cm:"), std::string::npos) << message_of(t);
  t.segments[0] = SegmentSpec::straight(1);
  EXPECT_NE(message_of(t).find(": segments[1].radius_cm:"), std::string::npos) << message_of(t);
  t.segments[1] = SegmentSpec::arc(5, 90);
  EXPECT_NE(message_of(t).find(": obstacles[0].at_cm:"), std::string::npos) << message_of(t);
}

}  // namespace
