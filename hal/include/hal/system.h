// Reset cause, watchdog, stack measurement and the busy LED.
// Owns: MCUSR, the watchdog, pin D13 (PB5, the Nano's LED), the free SRAM
// between the end of .bss and the stack.
//
// In .init3 (before constructors and main) the start-up code saves and clears
// MCUSR and disables the watchdog: after a watchdog reset it stays enabled at
// ~15 ms and would otherwise fire again during start-up. It then paints the
// free SRAM with kStackPaint so stack_unused() can later count the bytes the
// stack never reached.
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

uint8_t reset_flags();
void watchdog_enable_250ms();
void watchdog_feed();
[[noreturn]] void watchdog_reset_now();  // reset through a 15 ms watchdog timeout
uint16_t stack_unused();                 // painted bytes never touched since reset
uint16_t stack_free_now();               // bytes between the end of .bss and SP

void busy_led_init();
void busy_led(bool on);

}  // namespace hal
