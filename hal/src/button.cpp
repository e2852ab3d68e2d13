#include "hal/button.h"

#include <avr/io.h>

#include "contract/pins.h"

namespace hal {

static_assert(lm::pins::kButton.port == 'B', "the button is read through PINB");
constexpr uint8_t kButtonBit = lm::pins::kButton.bit;

void button_init() {
  DDRB &= static_cast<uint8_t>(~_BV(kButtonBit));  // input
  PORTB |= _BV(kButtonBit);                        // pull-up: released reads 1
}

bool button_down() { return (PINB & _BV(kButtonBit)) == 0; }

}  // namespace hal
