// A robot on a straight line for the tests of `cal auto` (auto_cal_test.cpp,
// pilot_test.cpp): its heading advances at the rate a spin command asks of the
// robot's true turn timing, and each sensor reads white or black from where it
// is over the line. Host-only (double).
//
//   SpinSim sim(3000, 1500);          // true turn times at PWM 70 and 140
//   uint16_t l[5], r[5];
//   sim.samples(l, r);                // this tick's raw readings
//   sim.drive(command, 20);           // one 20 ms tick of the command
#pragma once
#include <stdint.h>

#include <cmath>

#include "core/motor_command.h"

namespace lm_test {

struct SpinSim {
  // Geometry (mm): the sensors 30 mm apart, 60 mm ahead of the axle; a 20 mm line.
  static constexpr double kAheadMm = 60;
  static constexpr double kHalfSpacingMm = 15;
  static constexpr double kHalfLineMm = 10;
  static constexpr uint16_t kWhite = 150;
  static constexpr uint16_t kBlack = 800;

  SpinSim(double slow_ms, double fast_ms, uint8_t slow_pwm = 70, uint8_t fast_pwm = 140)
      : slow_ms_(slow_ms), fast_ms_(fast_ms), slow_pwm_(slow_pwm), fast_pwm_(fast_pwm) {}

  double heading_deg = 0;  // counter-clockwise from the line's direction
  double offset_mm = 0;    // the axle's distance right of the line's centre
  double turned_deg = 0;   // all the turning so far, either way
  double blur_mm = 0;      // the sensor spot blurs the line's edge over +-this (0: a sharp edge)

  // Where a sensor is across the line (mm, > 0 right of it).
  double sensor_x_mm(bool left) const {
    const double t = heading_deg * 3.14159265358979 / 180;
    const double side = left ? -kHalfSpacingMm : kHalfSpacingMm;
    return offset_mm + side * std::cos(t) - kAheadMm * std::sin(t);
  }
  // The sensor's reading: black over the line, white beyond its blurred edge.
  uint16_t level(bool left) const {
    const double x = std::fabs(sensor_x_mm(left));
    const double f = x <= kHalfLineMm - blur_mm ? 1.0
                     : x >= kHalfLineMm + blur_mm ? 0.0
                                                  : (kHalfLineMm + blur_mm - x) / (2 * blur_mm);
    return static_cast<uint16_t>(std::lround(kWhite + (kBlack - kWhite) * f));
  }
  // Five raw samples per sensor: the level with a little noise (sigma ~1.4 LSB);
  // the median of the five is the level.
  void samples(uint16_t* l, uint16_t* r) const {
    static const int kNoise[5] = {0, 2, -2, 1, -1};
    for (int i = 0; i < 5; ++i) {
      l[i] = static_cast<uint16_t>(level(true) + kNoise[i]);
      r[i] = static_cast<uint16_t>(level(false) + kNoise[(i + 2) % 5]);
    }
  }
  // Turn rate at a spin duty (deg/ms): the line through the two true timings.
  double rate_deg_ms(int pwm) const {
    const double w1 = 360 / slow_ms_, w2 = 360 / fast_ms_;
    return w1 + (w2 - w1) * (pwm - slow_pwm_) / (fast_pwm_ - slow_pwm_);
  }
  // One tick of a command: a spin turns the robot; anything else stops it.
  // With lag_ms > 0 the turn rate follows the command's as a first-order lag
  // (the motors' time constant), so the heading trails the command.
  void drive(const lm::MotorCommand& c, uint16_t tick_ms) {
    double target = 0;  // deg/ms, counter-clockwise
    if (!c.brake && c.left_pwm == -c.right_pwm && c.right_pwm != 0) {
      const int p = c.right_pwm > 0 ? c.right_pwm : -c.right_pwm;
      target = c.right_pwm > 0 ? rate_deg_ms(p) : -rate_deg_ms(p);  // right wheel forward: counter-clockwise
    }
    rate_ = lag_ms > 0 ? target + (rate_ - target) * std::exp(-tick_ms / lag_ms) : target;
    heading_deg += rate_ * tick_ms;
    turned_deg += std::fabs(rate_) * tick_ms;
  }
  double lag_ms = 0;
  // The heading as an angle to the line's direction, -180..180 (0: aligned).
  double heading_to_line_deg() const {
    double h = std::fmod(heading_deg, 360.0);
    if (h > 180) h -= 360;
    if (h < -180) h += 360;
    return h;
  }

 private:
  double slow_ms_, fast_ms_;
  uint8_t slow_pwm_, fast_pwm_;
  double rate_ = 0;  // deg/ms now
};

}  // namespace lm_test
