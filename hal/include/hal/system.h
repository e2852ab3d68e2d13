// Reset cause, watchdog, stack measurement and the busy LED.
// Owns: MCUSR, the watchdog and WDT_vect, pin D13 (PB5, the Nano's LED),
// three bytes of .noinit, the free SRAM between the end of .bss and the stack.
//
// In .init3 (before constructors and main) the start-up code saves and clears
// MCUSR and disables the watchdog: after a watchdog reset it stays enabled at
// ~15 ms and would otherwise fire again during start-up. Stock Optiboot clears
// MCUSR itself, so a marker in .noinit RAM then tells why: power-up (no
// marker), watchdog (its interrupt recorded it), or another warm reset (the
// reset pin, DTR when a serial port opens, a brown-out: reported as EXTRF).
// It then paints the free SRAM with kStackPaint so stack_unused() can later
// count the bytes the stack never reached.
//
// The watchdog runs in interrupt-and-reset mode: 250 ms after the last feed
// its interrupt (WDT_vect) turns the motors off at once and records the cause;
// the reset follows 250 ms later.
//
// The busy LED is high while the main loop works on a tick, so a scope (or the
// simulator) on D13 sees the work time per tick directly. main.cpp also holds
// it on for a calibration's result (App::led_on()); the work time is then hidden.
//
//   uint8_t why = hal::reset_flags();   // MCUSR bits: PORF EXTRF BORF WDRF
//   hal::watchdog_enable_250ms();
//   for (;;) { ...; hal::watchdog_feed(); }
#pragma once
#include <stdint.h>

namespace hal {

constexpr uint8_t kResetPowerOn = 1 << 0;   // PORF
constexpr uint8_t kResetExternal = 1 << 1;  // EXTRF
constexpr uint8_t kResetBrownOut = 1 << 2;  // BORF
constexpr uint8_t kResetWatchdog = 1 << 3;  // WDRF
constexpr uint8_t kStackPaint = 0xC5;

uint8_t reset_flags();  // the kReset* bits: from MCUSR, or from the marker when a bootloader cleared it
void watchdog_enable_250ms();
void watchdog_feed();
[[noreturn]] void watchdog_reset_now();  // reset through a 15 ms watchdog timeout
uint16_t stack_unused();                 // painted bytes never touched since reset
uint16_t stack_free_now();               // bytes between the end of .bss and SP

void busy_led_init();
void busy_led(bool on);

}  // namespace hal
