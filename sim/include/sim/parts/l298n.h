// L298N inputs as the firmware drives them: ENA/ENB duty from Timer1's PWM
// IRQs (OCR1A = D9 left, OCR1B = D10 right; fast PWM only, see docs/timers.md)
// and IN1-IN4 from PD4-PD7. Per side: duty > 0 with IN1 != IN2 drives
// (+ forward, - reverse), duty > 0 with IN1 == IN2 brakes, duty 0 coasts.
//
//   lmsim::L298n bridge(mcu);
//   lmsim::WheelCommand c = bridge.command();   // c.left = -255..255
#pragma once
#include <stdint.h>

#include <functional>

struct avr_irq_t;

namespace lmsim {

class Mcu;

struct WheelCommand {
  int left = 0;   // -255..255
  int right = 0;
  bool brake_left = false;
  bool brake_right = false;
  bool operator==(const WheelCommand& o) const {
    return left == o.left && right == o.right && brake_left == o.brake_left && brake_right == o.brake_right;
  }
};

class L298n {
 public:
  explicit L298n(Mcu& mcu);
  WheelCommand command() const;
  uint8_t duty_left() const { return duty_[0]; }
  uint8_t duty_right() const { return duty_[1]; }
  uint8_t inputs() const { return inputs_; }  // bit 0 IN1 .. bit 3 IN4
  // Called whenever the command changes, with the MCU cycle of the change.
  void on_change(std::function<void(uint64_t cycle, const WheelCommand&)> f) { on_change_ = std::move(f); }

 private:
  static void on_pwm(avr_irq_t* irq, uint32_t value, void* self);
  static void on_pin(avr_irq_t* irq, uint32_t value, void* self);
  void changed();

  Mcu& mcu_;
  avr_irq_t* pwm_[2] = {nullptr, nullptr};
  avr_irq_t* pin_[4] = {nullptr, nullptr, nullptr, nullptr};
  uint8_t duty_[2] = {0, 0};
  uint8_t inputs_ = 0;
  WheelCommand last_{};
  std::function<void(uint64_t, const WheelCommand&)> on_change_;
};

}  // namespace lmsim
