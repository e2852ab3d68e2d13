// Millisecond clock and the supervisory tick.
// Owns: Timer2 (TIMER2_COMPA_vect), the CPU sleep mode.
//
// CTC mode, prescaler 128, OCR2A = 124: 16 MHz / 128 / 125 = 1000 Hz exactly.
// Every millisecond the ISR advances millis(), runs the ultrasonic ping
// scheduler, and every period_ms raises the control tick (which takes the
// pings that ended since the previous one).
//
//   hal::tick_init(50);
//   for (;;) {
//     while (!hal::tick_take()) { poll_serial(); hal::sleep_idle(); }
//     control_step();
//   }
#pragma once
#include <stdint.h>

namespace hal {

void tick_init(uint16_t period_ms);
void tick_set_period(uint16_t period_ms);  // 1..1000, applies from the next tick
bool tick_take();                          // true once per tick; clears the flag
uint32_t millis();
uint16_t ticks_missed();                   // ticks raised while the previous was untaken
void sleep_idle();                         // idle sleep until the next interrupt

}  // namespace hal
