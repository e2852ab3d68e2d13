#include "hal/button.h"

#include <avr/io.h>

namespace hal {

void button_init() {
  DDRB &= static_cast<uint8_t>(~_BV(PB0));  // input
  PORTB |= _BV(PB0);                        // pull-up: released reads 1
}

bool button_down() { return (PINB & _BV(PB0)) == 0; }

}  // namespace hal
