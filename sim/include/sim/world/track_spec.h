// What a track file says, before any geometry is built: the start pose, the
// centreline as a list of straights and arcs, obstacles placed by arc length.
// JSON (angles in degrees only here; a key not shown is an error, except
// "description" and "note", which may sit in any object):
//
//   {"name": "example", "line_width_cm": 2.0,
//    "start": {"x_cm": 0, "y_cm": 0, "heading_deg": 0},
//    "segments": [{"type": "straight", "length_cm": 100},
//                 {"type": "arc", "radius_cm": 25, "angle_deg": 90}],   // > 0 turns left
//    "obstacles": [{"at_cm": 50, "offset_cm": 0, "width_cm": 10, "depth_cm": 10}]}
//
// Defaults: name = the file stem (or "track"), line_width_cm 2, start at the
// origin facing +x, no obstacles; in an obstacle offset_cm 0 and width_cm and
// depth_cm 10. "segments" is required; so are x_cm, y_cm, heading_deg when
// "start" is given, and at_cm in an obstacle. Every error is a SimError that
// starts with the source name and gives the key path, what was expected and
// what was found:
//   tracks/x.json: segments[2].radius_cm: expected a number > 0, got -5
//
//   using namespace lmsim::world;
//   TrackSpec spec = parse_track_json(text, "tracks/mine.json", "mine");
//   spec.segments.push_back(SegmentSpec::arc(15, -90));   // a right turn
//   validate(spec, "mine");                                // throws on nonsense
//   std::string text_again = track_json_text(spec);
#pragma once
#include <string>
#include <vector>

#include "sim/world/geometry.h"

namespace lmsim::world {

struct SegmentSpec {
  enum class Kind { Straight, Arc };
  Kind kind = Kind::Straight;
  double length_cm = 0;  // straights
  double radius_cm = 0;  // arcs
  double angle_rad = 0;  // arcs: > 0 turns left (counter-clockwise)

  static SegmentSpec straight(double length_cm) { return {Kind::Straight, length_cm, 0, 0}; }
  static SegmentSpec arc(double radius_cm, double angle_deg) {
    return {Kind::Arc, 0, radius_cm, deg_to_rad(angle_deg)};
  }
  double arc_length_cm() const;
};

struct ObstaclePlacement {
  double at_cm = 0;      // arc length of the centre
  double offset_cm = 0;  // + left of the line
  double width_cm = 10;  // across the line
  double depth_cm = 10;  // along the line
};

struct TrackSpec {
  std::string name = "track";
  double line_width_cm = 2.0;
  Pose start;
  std::vector<SegmentSpec> segments;
  std::vector<ObstaclePlacement> obstacles;
};

// Limits a valid spec keeps. Sizes stop at a kilometre: the twin's run time
// grows with the track's length, and beyond that numbers only hide mistakes
// (a length of 1e308 ran for ever, a radius of 1e300 lost every digit).
inline constexpr double kMaxLineWidthCm = 10.0;
inline constexpr double kMaxArcAngleDeg = 360.0;
inline constexpr double kMaxTrackLengthCm = 100000.0;  // all segments together (1 km)
inline constexpr double kMaxRadiusCm = 100000.0;
inline constexpr double kMaxCoordinateCm = 100000.0;   // |start.x_cm|, |start.y_cm|
inline constexpr double kMaxHeadingDeg = 360.0;        // |start.heading_deg|
inline constexpr double kMaxObstacleCm = 1000.0;       // width_cm, depth_cm, |offset_cm|
inline constexpr size_t kMaxSegments = 10000;
inline constexpr size_t kMaxObstacles = 1000;

// Range checks (the JSON reader runs these too); throws SimError.
void validate(const TrackSpec& spec, const std::string& source);
double total_length_cm(const TrackSpec& spec);
// How messages show numbers: "-5", "612.4", "0.001" (up to 6 significant digits).
std::string format_number(double v);

TrackSpec parse_track_json(const std::string& text, const std::string& source, const std::string& default_name);
std::string track_json_text(const TrackSpec& spec);

}  // namespace lmsim::world
