// The L298N dual H-bridge as a simavr part: six input lines, IN1-IN4 (levels)
// and ENA/ENB (PWM duty 0..255, as simavr's timer reports it), wired to the
// MCU by the board file (sim/src/board.cpp). Per side: duty > 0 with
// IN1 != IN2 drives (+ forward, - reverse), duty > 0 with IN1 == IN2 brakes,
// duty 0 coasts.
//
//   lmsim::L298n bridge(mcu);
//   avr_connect_irq(mcu.pin_irq(lm::pins::kLeftIn1), bridge.irq(lmsim::L298n::In1));   // the board does this
//   lmsim::WheelCommand c = bridge.command();   // c.left = -255..255
#pragma once
#include <stdint.h>

#include <functional>

#include "sim/wheel_command.h"

struct avr_irq_t;

namespace lmsim {

class Mcu;

class L298n {
 public:
  // The part's IRQs: "<l298n.in1" .. "<l298n.in4", "8<l298n.ena", "8<l298n.enb".
  enum Irq { In1 = 0, In2, In3, In4, EnA, EnB, kIrqCount };

  explicit L298n(Mcu& mcu);
  ~L298n();
  L298n(const L298n&) = delete;
  L298n& operator=(const L298n&) = delete;

  avr_irq_t* irq(Irq which) const;
  WheelCommand command() const;
  uint8_t duty_left() const { return duty_[0]; }
  uint8_t duty_right() const { return duty_[1]; }
  uint8_t inputs() const { return inputs_; }  // bit 0 IN1 .. bit 3 IN4
  // Called whenever the command changes, with the MCU cycle of the change.
  void on_change(std::function<void(uint64_t cycle, const WheelCommand&)> f) { on_change_ = std::move(f); }

 private:
  static void on_input(avr_irq_t* irq, uint32_t value, void* self);
  void changed();

  Mcu& mcu_;
  avr_irq_t* irq_ = nullptr;
  uint8_t duty_[2] = {0, 0};
  uint8_t inputs_ = 0;
  WheelCommand last_{};
  std::function<void(uint64_t, const WheelCommand&)> on_change_;
};

}  // namespace lmsim
