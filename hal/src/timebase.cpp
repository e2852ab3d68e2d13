#include "hal/timebase.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

namespace hal {
namespace {
volatile uint32_t overflows_;
}

void timebase_init() {
  TCCR0A = 0;                         // normal mode
  TCCR0B = _BV(CS01) | _BV(CS00);     // clk/64
  TIMSK0 = _BV(TOIE0);
}

uint8_t timebase_count() { return TCNT0; }

uint32_t micros() {
  uint32_t ovf;
  uint8_t count;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    ovf = overflows_;
    count = TCNT0;
    // An overflow pending but not yet serviced belongs to this reading.
    if ((TIFR0 & _BV(TOV0)) && count < 255) ++ovf;
  }
  return ((ovf << 8) | count) * kTimebaseUsPerCount;
}

ISR(TIMER0_OVF_vect) { overflows_ = overflows_ + 1; }

}  // namespace hal
