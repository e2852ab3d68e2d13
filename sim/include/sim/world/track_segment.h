// One piece of a track's centreline placed in the world: a straight or an arc
// with its start pose and arc length from the track's start. Track builds
// these; the queries work on a local arc-length range so that Track can ask
// "nearest point between s = a and s = b".
//
//   using namespace lmsim::world;
//   TrackSegment arc = TrackSegment::place(SegmentSpec::arc(25, 90), Pose{0, 0, 0}, 0);
//   Pose end = arc.end();                                   // (25, 25) facing +y
//   TrackSegment::Nearest n = arc.nearest({25, 0}, 0, arc.length_cm);
//   // n.lateral_cm = 25 - 25*sqrt(2) = -10.4: (25, 0) lies right of the arc (outside the left turn)
#pragma once
#include "sim/world/geometry.h"
#include "sim/world/track_spec.h"

namespace lmsim::world {

struct TrackSegment {
  SegmentSpec spec;
  Pose start;
  double s0_cm = 0;      // arc length of the start along the track
  double length_cm = 0;  // arc length of this piece
  Vec2 centre;           // arcs: centre of the turn
  double turn = 0;       // arcs: +1 left, -1 right; 0 for straights
  Bounds box;            // bounding box of this piece of centreline

  static TrackSegment place(const SegmentSpec& spec, Pose start, double s0_cm);

  bool is_arc() const { return turn != 0; }
  // Pose (position, tangent heading) at local arc length s, 0 <= s <= length.
  Pose point_at(double local_s_cm) const;
  Pose end() const { return point_at(length_cm); }

  struct Nearest {
    double local_s_cm;   // arc length of the nearest point, within [lo, hi]
    double lateral_cm;   // signed offset from the tangent there, + = left
    double distance_cm;  // Euclidean distance to that point
  };
  // Nearest centreline point with local arc length in [lo, hi] (0 <= lo <= hi <= length).
  Nearest nearest(Vec2 p, double lo_cm, double hi_cm) const;
};

}  // namespace lmsim::world
