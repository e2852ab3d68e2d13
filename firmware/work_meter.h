// Work time per control tick (last and worst), measured by the firmware with
// hal::micros() and shown by `status`; the busy LED on D13 shows the same
// interval to a scope, and `lmsim bench` counts its cycles exactly.
#pragma once
#include <stdint.h>

namespace lm {

class WorkMeter {
 public:
  void record(uint32_t us) {
    last_ = us > 0xFFFF ? 0xFFFF : static_cast<uint16_t>(us);
    if (last_ > max_) max_ = last_;
  }
  uint16_t last_us() const { return last_; }
  uint16_t max_us() const { return max_; }

 private:
  uint16_t last_ = 0;
  uint16_t max_ = 0;
};

extern WorkMeter work_meter;

}  // namespace lm
