// One drive wheel: L298N output -> geared DC motor -> tyre on the floor.
//
// Steady state (fitted to the paper's speed table, see docs/twin.md):
//   V_motor = |duty| / 255 * (supply_v - bridge_drop_v)          (7.4 - 2.0 = 5.4 V at 255)
//   rpm     = speed_constant_rpm_per_v * max(0, V_motor - static_friction_v)
//   v       = gain * rpm / 60 * pi * wheel diameter, signed like duty
// which is v = 0.003 m/s per PWM * (PWM - 17.3): 100 -> 0.248, 150 -> 0.398,
// 200 -> 0.548 m/s. The wheel approaches that speed with a first-order lag:
// tau_drive_s while driven, tau_brake_s when braking (IN1 = IN2, enable high),
// tau_coast_s when the enable is low (duty 0). The tyre follows the wheel
// unless that needs more than traction_limit_m_s2 (then it slips: the ground
// speed changes at the limit). Speed noise is a slow multiplicative wobble
// (Ornstein-Uhlenbeck, relative sigma, correlation time), drawn from the rng.
//
//   lmsim::world::MotorModel m;                       // defaults: the paper's motor
//   std::mt19937 rng(1);
//   for (int i = 0; i < 2000; ++i) m.step(0.001, 150, false, rng);
//   double v = m.ground_speed_m_s();                  // ~0.40 m/s
#pragma once
#include <random>

namespace lmsim::world {

struct MotorParams {
  double supply_v = 7.4;        // 2S Li-ion pack, nominal
  double bridge_drop_v = 2.0;   // L298N's two bipolar switches
  double speed_constant_rpm_per_v = 41.63;  // fitted to the paper's table (nameplate: 25)
  double static_friction_v = 0.367;         // dead band: ~17 PWM do not turn the wheel
  double gain = 1.0;            // per-wheel spread ("motor spread"), 1 = nominal
  double tau_drive_s = 0.08;    // lag while driven
  double tau_brake_s = 0.03;    // lag to 0 when braking
  double tau_coast_s = 0.25;    // lag to 0 when coasting (enable low)
  double traction_limit_m_s2 = 5.0;  // tyre grip; larger demands slip. <= 0: never slips
  double noise_rel = 0.01;      // speed noise, relative sigma; 0 = off
  double noise_tau_s = 0.1;     // its correlation time
};

class MotorModel {
 public:
  explicit MotorModel(const MotorParams& p = {}, double wheel_diameter_cm = 6.5);

  const MotorParams& params() const { return p_; }
  // duty -255..255 (+ forward); brake: both bridge inputs equal with enable high.
  void step(double dt_s, int duty, bool brake, std::mt19937& rng);
  void reset();  // standing still, noise state cleared

  // Noiseless steady-state wheel speed for a duty, m/s.
  double steady_speed_m_s(int duty) const;
  double wheel_speed_m_s() const { return wheel_m_s_; }  // tyre surface speed
  double ground_speed_m_s() const { return ground_m_s_ * (1.0 + noise_); }  // moves the robot
  double rpm() const;
  bool slipping() const { return slipping_; }

 private:
  MotorParams p_;
  double wheel_diameter_cm_;
  double wheel_m_s_ = 0;
  double ground_m_s_ = 0;
  double noise_ = 0;
  bool slipping_ = false;
};

}  // namespace lmsim::world
