#include "hal/system.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/wdt.h>

extern uint8_t __heap_start;  // end of .bss / .noinit (linker symbol)

namespace hal {
namespace {
uint8_t reset_flags_ __attribute__((section(".noinit")));
}  // namespace

// Runs before .data/.bss initialisation is finished being used and before
// main(); no stack frame (naked), registers only.
extern "C" void lm_early_init() __attribute__((naked, used, section(".init3")));
extern "C" void lm_early_init() {
  reset_flags_ = MCUSR;
  MCUSR = 0;
  wdt_disable();
  for (uint8_t* p = &__heap_start; p < reinterpret_cast<uint8_t*>(SP); ++p) *p = kStackPaint;
}

uint8_t reset_flags() { return reset_flags_; }

void watchdog_enable_250ms() { wdt_enable(WDTO_250MS); }

void watchdog_feed() { wdt_reset(); }

void watchdog_reset_now() {
  cli();
  wdt_enable(WDTO_15MS);
  for (;;) {
  }
}

uint16_t stack_unused() {
  uint16_t n = 0;
  for (const uint8_t* p = &__heap_start; *p == kStackPaint && p < reinterpret_cast<uint8_t*>(SP); ++p) ++n;
  return n;
}

uint16_t stack_free_now() {
  return static_cast<uint16_t>(SP - reinterpret_cast<uint16_t>(&__heap_start));
}

void busy_led_init() { DDRB |= _BV(PB5); }

void busy_led(bool on) {
  if (on) PORTB |= _BV(PB5);
  else PORTB &= static_cast<uint8_t>(~_BV(PB5));
}

}  // namespace hal
