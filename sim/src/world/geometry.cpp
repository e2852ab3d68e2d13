#include "sim/world/geometry.h"

#include <algorithm>
#include <limits>

namespace lmsim::world {

namespace {

// Projection interval of a quad on an axis.
void project(const Quad& q, Vec2 axis, double* lo, double* hi) {
  *lo = *hi = dot(q[0], axis);
  for (size_t i = 1; i < q.size(); ++i) {
    const double v = dot(q[i], axis);
    *lo = std::min(*lo, v);
    *hi = std::max(*hi, v);
  }
}

bool separated_along_edges_of(const Quad& a, const Quad& b) {
  for (size_t i = 0; i < a.size(); ++i) {
    const Vec2 e = a[(i + 1) % a.size()] - a[i];
    const Vec2 axis{-e.y_cm, e.x_cm};
    double alo, ahi, blo, bhi;
    project(a, axis, &alo, &ahi);
    project(b, axis, &blo, &bhi);
    if (ahi < blo || bhi < alo) return true;
  }
  return false;
}

}  // namespace

bool overlap(const Quad& a, const Quad& b) {
  return !separated_along_edges_of(a, b) && !separated_along_edges_of(b, a);
}

bool contains(const Quad& q, Vec2 p) {
  bool pos = false, neg = false;
  for (size_t i = 0; i < q.size(); ++i) {
    const double c = cross(q[(i + 1) % q.size()] - q[i], p - q[i]);
    if (c > 0) pos = true;
    if (c < 0) neg = true;
  }
  return !(pos && neg);
}

std::optional<double> nearest_in_wedge_cm(const Quad& q, Vec2 apex, double heading_rad, double half_angle_rad) {
  if (contains(q, apex)) return 0.0;
  // The wedge is the intersection of two half-planes n . (x - apex) >= 0.
  const Vec2 normals[2] = {-left_of(heading_rad + half_angle_rad), left_of(heading_rad - half_angle_rad)};
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < q.size(); ++i) {
    const Vec2 p = q[i];
    const Vec2 d = q[(i + 1) % q.size()] - p;
    double t0 = 0, t1 = 1;
    for (const Vec2& n : normals) {  // Liang-Barsky clip of the edge to the wedge
      const double f0 = dot(n, p - apex);
      const double df = dot(n, d);
      if (df == 0) {
        if (f0 < 0) t1 = -1;  // parallel and outside
      } else if (df > 0) {
        t0 = std::max(t0, -f0 / df);
      } else {
        t1 = std::min(t1, -f0 / df);
      }
    }
    if (t0 > t1) continue;
    const double len2 = dot(d, d);
    const double t = len2 > 0 ? std::clamp(dot(apex - p, d) / len2, t0, t1) : t0;
    best = std::min(best, distance(p + d * t, apex));
  }
  if (best == std::numeric_limits<double>::infinity()) return std::nullopt;
  return best;
}

}  // namespace lmsim::world
