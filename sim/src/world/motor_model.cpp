#include "sim/world/motor_model.h"

#include <algorithm>
#include <cmath>

#include "sim/world/geometry.h"

namespace lmsim::world {

MotorModel::MotorModel(const MotorParams& p, double wheel_diameter_cm) : p_(p), wheel_diameter_cm_(wheel_diameter_cm) {}

void MotorModel::reset() {
  wheel_m_s_ = ground_m_s_ = noise_ = 0;
  slipping_ = false;
}

double MotorModel::steady_speed_m_s(int duty) const {
  const int d = std::clamp(duty, -255, 255);
  const double volts = std::abs(d) / 255.0 * (p_.supply_v - p_.bridge_drop_v);
  const double rpm = p_.speed_constant_rpm_per_v * std::max(0.0, volts - p_.static_friction_v);
  const double v = p_.gain * rpm / 60.0 * kPi * wheel_diameter_cm_ / 100.0;
  return d < 0 ? -v : v;
}

double MotorModel::rpm() const { return wheel_m_s_ / (kPi * wheel_diameter_cm_ / 100.0) * 60.0; }

void MotorModel::step(double dt_s, int duty, bool brake, std::mt19937& rng) {
  if (dt_s <= 0) return;
  double target = 0, tau = p_.tau_coast_s;
  if (brake) {
    tau = p_.tau_brake_s;
  } else if (duty != 0) {
    target = steady_speed_m_s(duty);
    tau = p_.tau_drive_s;
  }
  // Exact for a target held over the step.
  wheel_m_s_ = target + (wheel_m_s_ - target) * (tau > 0 ? std::exp(-dt_s / tau) : 0.0);

  const double dv = wheel_m_s_ - ground_m_s_;
  const double grip = p_.traction_limit_m_s2 * dt_s;
  slipping_ = p_.traction_limit_m_s2 > 0 && std::fabs(dv) > grip;
  ground_m_s_ = slipping_ ? ground_m_s_ + std::copysign(grip, dv) : wheel_m_s_;

  if (p_.noise_rel > 0 && p_.noise_tau_s > 0) {
    const double a = std::exp(-dt_s / p_.noise_tau_s);
    std::normal_distribution<double> n(0.0, 1.0);
    noise_ = noise_ * a + p_.noise_rel * std::sqrt(1.0 - a * a) * n(rng);
  } else {
    noise_ = 0;
  }
}

}  // namespace lmsim::world
