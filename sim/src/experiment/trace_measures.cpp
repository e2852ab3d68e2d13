#include "sim/experiment/trace_measures.h"

#include <algorithm>
#include <cmath>

#include "sim/world/robot.h"
#include "sim/world/geometry.h"
#include "sim/world/sonar_model.h"

namespace lmsim::experiment {
namespace {

constexpr double kOnLineCm = 15;  // frames farther from the line do not count as progress

}  // namespace

double stretch_speed_m_s(const std::vector<twin::Sample>& s, double from_cm, double to_cm) {
  double t_from = -1;
  for (const twin::Sample& f : s) {
    if (std::fabs(f.lateral_cm) > kOnLineCm || f.state == lm::RunState::Idle) continue;
    if (t_from < 0 && f.s_cm >= from_cm) t_from = f.t_s;
    if (t_from >= 0 && f.s_cm >= to_cm) return f.t_s > t_from ? (to_cm - from_cm) / 100.0 / (f.t_s - t_from) : -1;
  }
  return -1;
}

double window_rmse_cm(const std::vector<twin::Sample>& s, double t0_s, double t1_s) {
  double sum = 0;
  size_t n = 0;
  for (const twin::Sample& f : s) {
    if (f.t_s < t0_s || f.t_s > t1_s || !lm::is_following(f.state)) continue;
    sum += f.lateral_cm * f.lateral_cm;
    ++n;
  }
  return n ? std::sqrt(sum / n) : 0;
}

double sonar_truth_cm(const twin::Sample& frame, const std::vector<world::Obstacle>& obstacles) {
  static const world::SonarParams sonar;
  static const world::RobotParams robot;
  const world::Pose pose{frame.x_cm, frame.y_cm, frame.heading_rad};
  const world::Vec2 apex = pose.at(robot.axle_from_front_cm, 0);  // Robot::sonar_pose()
  double best = -1;
  for (const world::Obstacle& o : obstacles) {
    const std::optional<double> d = world::nearest_in_wedge_cm(o.corners, apex, pose.heading_rad,
                                                               sonar.cone_full_angle_rad / 2);
    if (d && *d <= sonar.max_cm && (best < 0 || *d < best)) best = *d;
  }
  return best;
}

double first_within_s(const std::vector<twin::Sample>& s, const std::vector<world::Obstacle>& obstacles,
                      double threshold_cm, double from_s) {
  if (obstacles.empty()) return -1;
  for (const twin::Sample& f : s) {
    if (f.t_s < from_s) continue;
    const double d = sonar_truth_cm(f, obstacles);
    if (d >= 0 && d < threshold_cm) return f.t_s;
  }
  return -1;
}

namespace {

double point_segment_cm(world::Vec2 p, world::Vec2 a, world::Vec2 b) {
  const double dx = b.x_cm - a.x_cm, dy = b.y_cm - a.y_cm;
  const double len2 = dx * dx + dy * dy;
  double u = len2 > 0 ? ((p.x_cm - a.x_cm) * dx + (p.y_cm - a.y_cm) * dy) / len2 : 0;
  u = std::min(1.0, std::max(0.0, u));
  return std::hypot(p.x_cm - (a.x_cm + u * dx), p.y_cm - (a.y_cm + u * dy));
}

// Distance between two convex quads: 0 when they overlap, else the nearest
// vertex-to-edge distance either way.
double quad_gap_cm(const world::Quad& a, const world::Quad& b) {
  if (world::overlap(a, b)) return 0;
  double best = 1e300;
  for (int k = 0; k < 2; ++k) {
    const world::Quad& p = k ? b : a;
    const world::Quad& q = k ? a : b;
    for (const world::Vec2& v : p)
      for (size_t e = 0; e < q.size(); ++e) best = std::min(best, point_segment_cm(v, q[e], q[(e + 1) % q.size()]));
  }
  return best;
}

}  // namespace

double chassis_gap_cm(const twin::Sample& frame, const std::vector<world::Obstacle>& obstacles) {
  static const world::Robot robot;
  const world::Quad chassis = robot.footprint_at(world::Pose{frame.x_cm, frame.y_cm, frame.heading_rad});
  double best = -1;
  for (const world::Obstacle& o : obstacles) {
    const double g = quad_gap_cm(chassis, o.corners);
    if (best < 0 || g < best) best = g;
  }
  return best;
}

double min_gap_cm(const std::vector<twin::Sample>& s, const std::vector<world::Obstacle>& obstacles, double t0_s,
                  double t1_s) {
  double best = -1;
  for (const twin::Sample& f : s) {
    if (f.t_s < t0_s || f.t_s > t1_s) continue;
    const double g = chassis_gap_cm(f, obstacles);
    if (g >= 0 && (best < 0 || g < best)) best = g;
  }
  return best;
}

std::vector<twin::Sample> decimate(const std::vector<twin::Sample>& s, double every_s) {
  std::vector<twin::Sample> out;
  double next = -1e300;
  for (const twin::Sample& f : s) {
    if (f.t_s + 1e-9 < next) continue;
    out.push_back(f);
    next = f.t_s + every_s;
  }
  return out;
}

}  // namespace lmsim::experiment
