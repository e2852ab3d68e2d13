// The optional push-button: a switch from D8 (PB0) to GND. The firmware turns
// on PB0's pull-up, so a released button reads 1. simavr 1.6 reads an input
// pin nobody drives as 0 until the firmware writes PORTB (its pull-up model),
// and again after every reset, so the part drives the pin itself: 1 released,
// 0 pressed, at start and after each reset, and sets the port's "external"
// level so the firmware's own PORTB writes (the busy LED, every tick) keep it.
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
  void drive();

  Mcu& mcu_;
  avr_irq_t* pin_ = nullptr;
  bool down_ = false;
};

}  // namespace lmsim
