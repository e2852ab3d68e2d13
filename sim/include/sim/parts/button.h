// The optional push-button: a switch from D8 (PB0) to GND. The firmware turns
// on PB0's pull-up, so a released button reads 1. simavr 1.6 does not model
// pull-ups (an input pin nobody drives reads 0), so the part drives the pin:
// 1 released, 0 pressed, and sets the port's "external" level so that the
// firmware's own writes to PORTB do not override it.
//
//   lmsim::Button button(mcu);   // released
//   button.set_down(true);      // pressed: D8 reads 0
#pragma once

struct avr_irq_t;

namespace lmsim {

class Mcu;

class Button {
 public:
  explicit Button(Mcu& mcu);
  void set_down(bool down);
  bool down() const { return down_; }

 private:
  Mcu& mcu_;
  avr_irq_t* pin_ = nullptr;
  bool down_ = false;
};

}  // namespace lmsim
