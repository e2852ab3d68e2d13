// HC-SR04 driver, interrupt-driven: nothing here busy-waits.
// Owns: pins D2 (PD2, TRIG, output) and D3 (PD3, ECHO, input = INT1),
// INT1_vect, Timer0 compare unit B (TIMER0_COMPB_vect) for the TRIG pulse.
// Runs from the 1 kHz tick ISR (hal/tick) and times the echo with
// hal::micros() (4 us = 0.7 mm resolution).
//
// A ping: TRIG high, Timer0 compare B drops it 4 counts later (12-16 us,
// datasheet minimum 10 us). INT1 on any edge stamps ECHO rising and falling.
// Outcomes: Ok(width), NoEcho (the module's ~38 ms "nothing" pulse, > 30 ms),
// NoResponse (ECHO never rose within 30 ms), StuckHigh (ECHO high for > 60 ms;
// reported again every period while it stays high, and no new ping starts).
// The next ping starts when the previous echo has ended and period_ms has
// passed since the previous ping started.
//
//   hal::ultrasonic_init(50);
//   Echo e[hal::kEchoPerTick];
//   uint8_t n = hal::ultrasonic_take(e);   // pings that ended since the last tick
#pragma once
#include <stdint.h>

namespace hal {

enum class EchoStatus : uint8_t { Ok = 0, NoEcho, NoResponse, StuckHigh };

struct Echo {
  EchoStatus status;
  uint16_t width_us;
};

// Pings reported per tick; with a ping period under half the tick period the
// pings beyond the second are dropped (ping_ms >= 20: two fit a 50 ms tick).
constexpr uint8_t kEchoPerTick = 2;

void ultrasonic_init(uint16_t period_ms);
void ultrasonic_set_period(uint16_t period_ms);
uint8_t ultrasonic_take(Echo* out);   // the pings that ended since the last call (up to kEchoPerTick)

// Called by hal/tick from its ISR, every millisecond.
void ultrasonic_on_ms();

}  // namespace hal
