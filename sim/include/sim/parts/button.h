// The optional push-button as a simavr part: a switch to GND on one output
// line, 1 released (the firmware's pull-up), 0 pressed. The board file
// (sim/src/board.cpp) wires it to D8. The MCU forgets a driven level at reset
// (simavr clears PINx, and a pin's IRQ ignores a repeat of its last value), so
// the part drives its line again after every reset, the other level first.
//
//   lmsim::Button button(mcu);   // released
//   button.set_down(true);      // pressed: the line goes to 0
#pragma once

struct avr_irq_t;

namespace lmsim {

class Mcu;

class Button {
 public:
  // The part's IRQ: ">button.out".
  enum Irq { Out = 0, kIrqCount };

  explicit Button(Mcu& mcu);
  ~Button();
  Button(const Button&) = delete;
  Button& operator=(const Button&) = delete;

  avr_irq_t* irq(Irq which = Out) const;
  void set_down(bool down);
  bool down() const { return down_; }

 private:
  void drive();

  avr_irq_t* irq_ = nullptr;
  bool down_ = false;
};

}  // namespace lmsim
