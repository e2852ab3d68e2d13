#include "sim/world/track_segment.h"

#include <algorithm>
#include <cmath>

namespace lmsim::world {

TrackSegment TrackSegment::place(const SegmentSpec& spec, Pose start, double s0_cm) {
  TrackSegment t;
  t.spec = spec;
  t.start = start;
  t.s0_cm = s0_cm;
  t.length_cm = spec.arc_length_cm();
  if (spec.kind == SegmentSpec::Kind::Arc) {
    t.turn = spec.angle_rad > 0 ? 1.0 : -1.0;
    t.centre = start.position() + left_of(start.heading_rad) * (t.turn * spec.radius_cm);
  }
  t.box = Bounds::around(start.position());
  t.box.include(t.end().position());
  if (t.is_arc()) {
    // The circle's extreme points (radial angle k * 90 degrees) inside the sweep.
    const Vec2 r0 = start.position() - t.centre;
    const double a0 = std::atan2(r0.y_cm, r0.x_cm);
    const double sweep = std::fabs(spec.angle_rad);
    for (int k = 0; k < 4; ++k) {
      const double a = k * kPi / 2;
      double progress = std::fmod(t.turn * (a - a0), 2 * kPi);
      if (progress < 0) progress += 2 * kPi;
      if (progress <= sweep) t.box.include(t.centre + unit(a) * spec.radius_cm);
    }
  }
  return t;
}

Pose TrackSegment::point_at(double local_s_cm) const {
  const double s = std::clamp(local_s_cm, 0.0, length_cm);
  if (!is_arc()) {
    const Vec2 p = start.position() + unit(start.heading_rad) * s;
    return {p.x_cm, p.y_cm, start.heading_rad};
  }
  const double heading = start.heading_rad + turn * s / spec.radius_cm;
  const Vec2 p = centre - left_of(heading) * (turn * spec.radius_cm);
  return {p.x_cm, p.y_cm, heading};
}

TrackSegment::Nearest TrackSegment::nearest(Vec2 p, double lo_cm, double hi_cm) const {
  if (!is_arc()) {
    const Vec2 u = unit(start.heading_rad);
    const double s = std::clamp(dot(p - start.position(), u), lo_cm, hi_cm);
    const Vec2 q = start.position() + u * s;
    return {s, cross(u, p - q), distance(p, q)};
  }
  const double r = spec.radius_cm;
  const Vec2 v = p - centre;
  const double rho = norm(v);
  if (rho > 0) {
    const Vec2 r0 = start.position() - centre;
    double progress = std::fmod(turn * (std::atan2(v.y_cm, v.x_cm) - std::atan2(r0.y_cm, r0.x_cm)), 2 * kPi);
    if (progress < 0) progress += 2 * kPi;
    const double s = progress * r;
    if (s >= lo_cm && s <= hi_cm) return {s, turn * (r - rho), std::fabs(r - rho)};
  }
  // Outside the range (or at the centre): the nearer end of the range.
  Nearest best{};
  bool first = true;
  for (double s : {lo_cm, hi_cm}) {
    const Pose q = point_at(s);
    const double d = distance(p, q.position());
    if (first || d < best.distance_cm) best = {s, cross(unit(q.heading_rad), p - q.position()), d};
    first = false;
  }
  return best;
}

}  // namespace lmsim::world
