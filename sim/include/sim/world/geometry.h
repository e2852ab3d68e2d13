// 2-D primitives of the world model: points in cm, poses with a heading in
// radians (0 = +x, counter-clockwise positive), and the few polygon tests the
// robot and the sonar need (convex quads only: chassis and obstacles).
//
//   using namespace lmsim::world;
//   Pose p{10, 0, kPi / 2};                    // at (10, 0) cm, facing +y
//   Vec2 ahead = p.at(8, 0);                   // 8 cm ahead: (10, 8)
//   double d = distance(ahead, {0, 0});        // 12.8 cm
//   double h = wrap_angle(3 * kPi);            // pi
#pragma once
#include <array>
#include <cmath>
#include <optional>

namespace lmsim::world {

inline constexpr double kPi = 3.14159265358979323846;

inline constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

struct Vec2 {
  double x_cm = 0;
  double y_cm = 0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x_cm + b.x_cm, a.y_cm + b.y_cm}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x_cm - b.x_cm, a.y_cm - b.y_cm}; }
inline Vec2 operator-(Vec2 a) { return {-a.x_cm, -a.y_cm}; }
inline Vec2 operator*(Vec2 a, double k) { return {a.x_cm * k, a.y_cm * k}; }
inline Vec2 operator*(double k, Vec2 a) { return a * k; }
inline bool operator==(Vec2 a, Vec2 b) { return a.x_cm == b.x_cm && a.y_cm == b.y_cm; }

inline double dot(Vec2 a, Vec2 b) { return a.x_cm * b.x_cm + a.y_cm * b.y_cm; }
// z of the 3-D cross product: > 0 when b is counter-clockwise (left) of a.
inline double cross(Vec2 a, Vec2 b) { return a.x_cm * b.y_cm - a.y_cm * b.x_cm; }
inline double norm(Vec2 a) { return std::hypot(a.x_cm, a.y_cm); }
inline double distance(Vec2 a, Vec2 b) { return norm(a - b); }
// Unit vector at heading h; left_of(h) is that turned +90 degrees.
inline Vec2 unit(double heading_rad) { return {std::cos(heading_rad), std::sin(heading_rad)}; }
inline Vec2 left_of(double heading_rad) { return {-std::sin(heading_rad), std::cos(heading_rad)}; }
inline Vec2 rotate(Vec2 a, double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return {c * a.x_cm - s * a.y_cm, s * a.x_cm + c * a.y_cm};
}

// Angle in (-pi, pi].
inline double wrap_angle(double a_rad) {
  double w = std::remainder(a_rad, 2.0 * kPi);  // [-pi, pi]
  if (w <= -kPi) w += 2.0 * kPi;
  return w;
}

struct Pose {
  double x_cm = 0;
  double y_cm = 0;
  double heading_rad = 0;

  Vec2 position() const { return {x_cm, y_cm}; }
  // The point `ahead_cm` along the heading and `left_cm` to its left.
  Vec2 at(double ahead_cm, double left_cm) const {
    return position() + unit(heading_rad) * ahead_cm + left_of(heading_rad) * left_cm;
  }
};

// Axis-aligned bounding box.
struct Bounds {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;  // cm
  bool contains(Vec2 p, double margin_cm = 0) const {
    return p.x_cm >= min_x - margin_cm && p.x_cm <= max_x + margin_cm && p.y_cm >= min_y - margin_cm &&
           p.y_cm <= max_y + margin_cm;
  }
  void include(Vec2 p) {
    if (p.x_cm < min_x) min_x = p.x_cm;
    if (p.x_cm > max_x) max_x = p.x_cm;
    if (p.y_cm < min_y) min_y = p.y_cm;
    if (p.y_cm > max_y) max_y = p.y_cm;
  }
  static Bounds around(Vec2 p) { return {p.x_cm, p.y_cm, p.x_cm, p.y_cm}; }
};

using Quad = std::array<Vec2, 4>;  // convex, corners in order (either sense)

// Separating-axis test for two convex quads; touching edges count as overlap.
bool overlap(const Quad& a, const Quad& b);
// Point inside or on a convex quad.
bool contains(const Quad& q, Vec2 p);
// Nearest point of the quad's edges to p that lies inside the wedge at `apex`
// of half-angle `half_angle_rad` (< 90 degrees) around `heading_rad`; its
// distance from the apex, or nullopt when no edge enters the wedge. 0 when
// the apex is inside the quad.
std::optional<double> nearest_in_wedge_cm(const Quad& q, Vec2 apex, double heading_rad, double half_angle_rad);

}  // namespace lmsim::world
