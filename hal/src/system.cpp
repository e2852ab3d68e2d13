#include "hal/system.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/wdt.h>

#include "contract/pins.h"
#include "hal/motors.h"

extern uint8_t __heap_start;  // end of .bss / .noinit (linker symbol)

namespace hal {
namespace {

static_assert(lm::pins::kLed.port == 'B', "the LED is driven through PORTB");
constexpr uint8_t kLedBit = lm::pins::kLed.bit;

// Survive a reset that keeps power (.noinit: the start-up code leaves them):
// marker_ says the firmware ran before, cause_ what it knew was coming.
constexpr uint16_t kAlive = 0x4C4D;  // "LM"
constexpr uint8_t kCauseWatchdog = 1;
uint16_t marker_ __attribute__((section(".noinit")));
uint8_t cause_ __attribute__((section(".noinit")));
uint8_t reset_flags_ __attribute__((section(".noinit")));

}  // namespace

// Runs before .data/.bss initialisation and before main(); no stack frame
// (naked), registers only. Stock Optiboot clears MCUSR before it starts the
// firmware, so when MCUSR says nothing the marker tells a warm reset
// (watchdog: its interrupt recorded it; otherwise the reset pin, DTR or a
// brown-out) from power-up.
extern "C" void lm_early_init() __attribute__((naked, used, section(".init3")));
extern "C" void lm_early_init() {
  uint8_t flags = MCUSR & (kResetPowerOn | kResetExternal | kResetBrownOut | kResetWatchdog);
  MCUSR = 0;
  wdt_disable();
  if (flags == 0) flags = marker_ != kAlive ? kResetPowerOn : (cause_ == kCauseWatchdog ? kResetWatchdog : kResetExternal);
  reset_flags_ = flags;
  marker_ = kAlive;
  cause_ = 0;
  for (uint8_t* p = &__heap_start; p < reinterpret_cast<uint8_t*>(SP); ++p) *p = kStackPaint;
}

uint8_t reset_flags() { return reset_flags_; }

// Interrupt, then reset: 250 ms after the last feed the interrupt stops the
// motors and records the cause; 250 ms later (if nothing fed it) the reset.
void watchdog_enable_250ms() {
  wdt_enable(WDTO_250MS);
  WDTCSR |= _BV(WDIE);
}

void watchdog_feed() {
  wdt_reset();
  WDTCSR |= _BV(WDIE);  // re-arm the interrupt (the hardware clears it when it fires)
}

ISR(WDT_vect) {
  motors_off();
  cause_ = kCauseWatchdog;
}

void watchdog_reset_now() {
  cli();
  cause_ = kCauseWatchdog;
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

void busy_led_init() { DDRB |= _BV(kLedBit); }

void busy_led(bool on) {
  if (on) PORTB |= _BV(kLedBit);
  else PORTB &= static_cast<uint8_t>(~_BV(kLedBit));
}

}  // namespace hal
