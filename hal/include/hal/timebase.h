// Free-running microsecond timebase.
// Owns: Timer0 (TCNT0, TIMER0_OVF_vect). Timer0's compare unit B is lent to
// hal/ultrasonic for the TRIG pulse.
//
// Normal mode, prescaler 64: 16 MHz / 64 = 250 kHz, 4 us per count; the
// overflow ISR (every 256 counts = 1.024 ms) extends the count to 32 bits,
// so micros() wraps after ~71.6 minutes (unsigned differences stay right).
//
//   uint32_t t0 = hal::micros();
//   ...
//   uint32_t dt_us = hal::micros() - t0;
#pragma once
#include <stdint.h>

namespace hal {

constexpr uint8_t kTimebaseUsPerCount = 4;

void timebase_init();
uint32_t micros();       // any context; 4 us resolution
uint8_t timebase_count();  // raw TCNT0, for scheduling compare B

}  // namespace hal
