// On-off (bang-bang) baseline for the paper's PID-vs-on-off comparison, with
// the same interface as lm::Pid: u = +onoff_pwm when the line is left of
// centre, -onoff_pwm when right, 0 when centred or lost.
//
//   lm::OnOff onoff;
//   onoff.configure(60);
//   int16_t u = onoff.step(e);
#pragma once
#include <stdint.h>

namespace lm {

class OnOff {
 public:
  void configure(uint8_t turn_pwm) { turn_pwm_ = turn_pwm; }
  void reset(int16_t /*error_permille*/) {}
  int16_t step(int16_t error_permille) const {
    if (error_permille > 0) return turn_pwm_;
    if (error_permille < 0) return static_cast<int16_t>(-turn_pwm_);
    return 0;
  }

 private:
  int16_t turn_pwm_ = 0;
};

}  // namespace lm
