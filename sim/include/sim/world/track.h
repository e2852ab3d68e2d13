// The floor the robot drives on: a black tape line of line_width_cm on a white
// floor, laid along a centreline of straights and arcs (see track_spec.h for
// the JSON), plus obstacles placed along it. The track is an open path that
// ends where its last segment ends; it may cross itself.
//
// Arc length s runs from 0 at start() to length_cm() at the end. Lateral
// offsets are + to the LEFT of the line's direction.
//
//   using namespace lmsim::world;
//   Track t = Track::load("paper");                     // built-in, or a path to a .json
//   Pose p = t.point_at(100);                           // on the line, 1 m from the start
//   Track::Projection pr = t.project(p.at(0, 2));       // pr.s_cm ~ 100, pr.lateral_cm ~ +2
//   double f = t.black_fraction(p.position(), 0.25);    // ~1: the spot is on the tape
#pragma once
#include <string>
#include <vector>

#include "sim/world/geometry.h"
#include "sim/world/obstacle.h"
#include "sim/world/track_segment.h"
#include "sim/world/track_spec.h"

namespace lmsim::world {

class Track {
 public:
  // Throws SimError naming the source, the key path and what was expected.
  static Track from_spec(const TrackSpec& spec, const std::string& source_name);
  static Track from_json_text(const std::string& text, const std::string& source_name);
  static Track from_file(const std::string& path);  // name defaults to the file stem
  static Track builtin(const std::string& name);     // see builtin_tracks.h
  static std::vector<std::string> builtin_names();
  // A built-in name if it is one, otherwise a file path.
  static Track load(const std::string& name_or_path);

  const TrackSpec& spec() const { return spec_; }
  std::string to_json_text() const { return track_json_text(spec_); }
  const std::string& name() const { return spec_.name; }
  double line_width_cm() const { return spec_.line_width_cm; }
  Pose start() const { return spec_.start; }
  double length_cm() const { return length_cm_; }
  // It ends where it starts, heading the same way (within 1 cm and 1 degree): a loop to drive laps on.
  bool closed() const;
  const std::vector<TrackSegment>& segments() const { return segments_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }

  // Position and tangent heading at arc length s, clamped to [0, length].
  Pose point_at(double s_cm) const;

  struct Projection {
    double s_cm;         // arc length of the nearest centreline point
    double lateral_cm;   // signed offset from the line there, + = p is left of it
    double distance_cm;  // |lateral_cm|; beyond either end of the track, the distance to the end
  };
  // Nearest point of the whole centreline.
  Projection project(Vec2 p) const;
  // Nearest point with s within hint -+ window: measures a robot against the
  // part of the line it is following even where another part passes close by.
  Projection project_near(Vec2 p, double s_hint_cm, double window_cm) const;

  // Fraction (0..1) of a disc lying over the tape. Tape is every point within
  // line_width / 2 of the centreline; crossings take the larger coverage of
  // the two parts (not their union). The tape's two ends are round, not square.
  double black_fraction(Vec2 centre, double spot_radius_cm) const;

  // Points every <= step_cm along the centreline, both ends included (plots).
  std::vector<Vec2> polyline(double step_cm) const;
  using Bounds = world::Bounds;
  Bounds bounds() const { return bounds_; }

 private:
  explicit Track(TrackSpec spec);
  Projection nearest_in(Vec2 p, double lo_cm, double hi_cm) const;

  TrackSpec spec_;
  double length_cm_ = 0;
  std::vector<TrackSegment> segments_;
  std::vector<Obstacle> obstacles_;
  Bounds bounds_;
};

}  // namespace lmsim::world
