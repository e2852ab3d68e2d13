// What the firmware knows of its own robot's motion, as `cal auto` measures it
// (core/auto_cal.h): how long one turn in place takes at two spin duties, the
// wheel track, and the trim that drives it straight. From these it turns the
// AVOID manoeuvre's angles and distances into ticks at any duty, and gives
// open-loop commands that go straight on mismatched motors.
//
//   spin rate w(p) in deg/s: the straight line through (cal_pwm, 360/spin_slow)
//                            and (cal_fast_pwm, 360/spin_fast) (dead band included)
//   wheel speed v(p) in mm/s: w(p) * pi/180 * track/2 (a wheel turns the robot
//                            about the axle midpoint at w = 2 v / track)
//   trim: left = p (1 - t/2), right = p (1 + t/2), t = trim_permille / 1000
//
//   uint16_t n = lm::turn_ticks(robot, 90, cfg.avoid_turn_pwm, cfg.tick_ms);  // a 90 degree spin
//   uint16_t m = lm::move_ticks(robot, 220, cfg.avoid_pwm, cfg.tick_ms);      // 22 cm straight
//   lm::MotorCommand c = lm::straight(robot, -100);                            // reverse, trimmed
#pragma once
#include <stdint.h>

#include "core/config.h"
#include "core/motor_command.h"

namespace lm {

// Spin rate at duty pwm in deg/s (0 at or below the dead band).
int32_t spin_rate_deg_s(const Robot& r, uint8_t pwm);
// Ticks to turn `deg` in place, or to drive `mm` straight, at that duty
// (rounded, at least 1; 0 for 0; 0xFFFF when the duty does not move the robot).
uint16_t turn_ticks(const Robot& r, uint16_t deg, uint8_t pwm, uint16_t tick_ms);
uint16_t move_ticks(const Robot& r, uint16_t mm, uint8_t pwm, uint16_t tick_ms);
// The command c with the trim: left x (1 - t/2), right x (1 + t/2).
MotorCommand trimmed(const Robot& r, MotorCommand c);
// Both wheels at |pwm| (sign: direction), trimmed so the robot goes straight.
inline MotorCommand straight(const Robot& r, int16_t pwm) { return trimmed(r, MotorCommand{pwm, pwm, false}); }
// The trim that drives straight with the wheel duties a line-following run
// gave on a straight, summed over whole steering cycles (the robot's heading
// the same at both ends): left/right = (1 - t/2)/(1 + t/2), so
// t = 2 (right - left) / (left + right), in permille, within +-500. The sums
// must total below 2^24 (AutoCal's: at most 4 s of 1 ms ticks, 4000 x 2 x 255).
int16_t trim_from_wheels(uint32_t left_sum, uint32_t right_sum);

}  // namespace lm
