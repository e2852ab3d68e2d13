#include "sim/world/robot.h"

#include <cmath>

namespace lmsim::world {

namespace {

MotorParams with_gain(MotorParams m, double gain) {
  m.gain *= gain;
  return m;
}

// sin(x) / x, continuous at 0.
double sinc(double x) { return std::fabs(x) < 1e-6 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

}  // namespace

Robot::Robot(const RobotParams& p)
    : p_(p),
      motors_{MotorModel(with_gain(p.motor, p.motor_gain[0]), p.wheel_diameter_cm),
              MotorModel(with_gain(p.motor, p.motor_gain[1]), p.wheel_diameter_cm)} {}

void Robot::reset(Pose p) {
  pose_ = p;
  for (MotorModel& m : motors_) m.reset();
  touching_ = false;
  free_travel_cm_ = kNewContactCm;
}

void Robot::step(double dt_s, const WheelCommand& cmd, std::mt19937& rng) {
  if (dt_s <= 0) return;
  const double before[2] = {wheel_speed_m_s(0), wheel_speed_m_s(1)};
  motors_[0].step(dt_s, cmd.left, cmd.brake_left, rng);
  motors_[1].step(dt_s, cmd.right, cmd.brake_right, rng);
  // Trapezoid mean over the step, in cm/s.
  const double vl = 50.0 * (before[0] + wheel_speed_m_s(0));
  const double vr = 50.0 * (before[1] + wheel_speed_m_s(1));
  const double v = (vl + vr) / 2;
  const double dh = (vr - vl) / p_.wheel_track_cm * dt_s;
  const double chord = v * dt_s * sinc(dh / 2);  // exact arc for constant speeds
  const double mid = pose_.heading_rad + dh / 2;
  const Pose next{pose_.x_cm + chord * std::cos(mid), pose_.y_cm + chord * std::sin(mid),
                  wrap_angle(pose_.heading_rad + dh)};
  if (hits_obstacle(next)) {
    if (free_travel_cm_ >= kNewContactCm) ++collisions_;
    free_travel_cm_ = 0;
    touching_ = true;
    ++blocked_steps_;
    return;
  }
  touching_ = false;
  free_travel_cm_ += std::fabs(chord);
  pose_ = next;
}

bool Robot::hits_obstacle(Pose p) const {
  if (obstacles_ == nullptr) return false;
  const Quad body = footprint_at(p);
  for (const Obstacle& o : *obstacles_)
    if (overlap(body, o.corners)) return true;
  return false;
}

double Robot::speed_m_s() const { return (wheel_speed_m_s(0) + wheel_speed_m_s(1)) / 2; }

double Robot::yaw_rate_rad_s() const {
  return (wheel_speed_m_s(1) - wheel_speed_m_s(0)) * 100.0 / p_.wheel_track_cm;
}

double Robot::wheel_speed_m_s(int side) const { return motor(side).ground_speed_m_s(); }

Vec2 Robot::ir_sensor_position(int side) const {
  const double left = side == 0 ? p_.sensor_spacing_cm / 2 : -p_.sensor_spacing_cm / 2;
  return pose_.at(p_.sensor_ahead_cm, left);
}

Pose Robot::sonar_pose() const {
  const Vec2 front = pose_.at(p_.sonar_ahead_cm, p_.sonar_offset_cm);
  return {front.x_cm, front.y_cm, pose_.heading_rad};
}

Quad Robot::footprint_at(Pose p) const {
  const double front = p_.axle_from_front_cm;
  const double rear = p_.axle_from_front_cm - p_.chassis_length_cm;
  const double half = p_.chassis_width_cm / 2;
  return {p.at(rear, -half), p.at(front, -half), p.at(front, half), p.at(rear, half)};
}

}  // namespace lmsim::world
