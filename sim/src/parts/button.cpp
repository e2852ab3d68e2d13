#include "sim/parts/button.h"

#include "sim/mcu.h"

extern "C" {
#include <sim_avr.h>
#include <sim_irq.h>
}

namespace lmsim {
namespace {

const char* kIrqNames[Button::kIrqCount] = {">button.out"};

}  // namespace

Button::Button(Mcu& mcu) {
  irq_ = avr_alloc_irq(&mcu.avr()->irq_pool, 0, kIrqCount, kIrqNames);
  mcu.on_reset([this] {
    avr_raise_irq(irq_ + Out, down_ ? 1 : 0);
    drive();
  });
  drive();
}

Button::~Button() { avr_free_irq(irq_, kIrqCount); }

avr_irq_t* Button::irq(Irq which) const { return irq_ + which; }

void Button::set_down(bool down) {
  down_ = down;
  drive();
}

void Button::drive() { avr_raise_irq(irq_ + Out, down_ ? 0 : 1); }

}  // namespace lmsim
