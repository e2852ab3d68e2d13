#include "sim/parts/button.h"

#include "sim/mcu.h"

extern "C" {
#include <avr_ioport.h>
#include <sim_avr.h>
#include <sim_irq.h>
}

namespace lmsim {

Button::Button(Mcu& mcu) : mcu_(mcu) {
  pin_ = avr_io_getirq(mcu.avr(), AVR_IOCTL_IOPORT_GETIRQ('B'), IOPORT_IRQ_PIN0);
  // A reset clears PINB, and the pin IRQ filters a repeat of the value it
  // last carried, so drive the other level first: the pin reads the button again.
  mcu.on_reset([this] {
    avr_raise_irq(pin_, down_ ? 1 : 0);
    drive();
  });
  drive();
}

void Button::set_down(bool down) {
  down_ = down;
  drive();
}

void Button::drive() {
  const uint32_t level = down_ ? 0 : 1;
  avr_ioport_external_t ext{};
  ext.name = 'B';
  ext.mask = 1;  // PB0
  ext.value = level & 1;
  avr_ioctl(mcu_.avr(), AVR_IOCTL_IOPORT_SET_EXTERNAL('B'), &ext);
  avr_raise_irq(pin_, level);
}

}  // namespace lmsim
