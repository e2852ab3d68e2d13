// What the L298N makes of its inputs, per side: a signed duty (+ forward,
// - reverse) or a brake. The bridge part reads it from the firmware's pins,
// the robot model drives its motors with it.
//
//   lmsim::WheelCommand c{150, -150, false, false};   // spin on the spot, to the right
//   robot.step(0.001, c, rng);
#pragma once

namespace lmsim {

struct WheelCommand {
  int left = 0;   // -255..255
  int right = 0;
  bool brake_left = false;
  bool brake_right = false;
  bool operator==(const WheelCommand& o) const {
    return left == o.left && right == o.right && brake_left == o.brake_left && brake_right == o.brake_right;
  }
};

}  // namespace lmsim
