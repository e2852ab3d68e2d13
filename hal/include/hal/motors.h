// L298N dual H-bridge.
// Owns: Timer1 (no ISR), pins D9 (PB1 = OC1A, ENA, left) and D10 (PB2 = OC1B,
// ENB, right), direction pins D4-D7 (PD4 IN1, PD5 IN2 left; PD6 IN3, PD7 IN4 right).
//
// Timer1 fast PWM, 8-bit (WGM mode 5, TOP = 0xFF), prescaler 64:
// 16 MHz / 64 / 256 = 976.6 Hz. The L298N's bipolar outputs switch in a few
// microseconds, so at ~1 kHz switching loss is negligible and the duty is
// linear over the whole 0..255 range; the motors' electrical time constant
// (~1 ms) smooths the current. (Phase-correct modes would be quieter but
// simavr 1.6 does not simulate them; fast PWM behaves the same in both.)
// Duty 0 disconnects OC1x so the enable pin is truly low (fast PWM would
// otherwise leave a 1-count glitch per period).
//
// Direction per side:  forward IN1=1 IN2=0,  reverse IN1=0 IN2=1,
// brake IN1=IN2=0 with EN high (L298N "fast motor stop"),  coast EN low.
//
//   hal::motors_init();            // everything off
//   hal::motors_set(150, -150, false);
//   hal::motors_set(0, 0, true);   // brake
#pragma once
#include <stdint.h>

namespace hal {

void motors_init();
void motors_set(int16_t left_pwm, int16_t right_pwm, bool brake);  // -255..255
void motors_off();                                                 // coast

}  // namespace hal
