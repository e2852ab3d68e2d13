// Integer helpers shared by the core: rounding division, clamping, integer
// square root. All arithmetic is on fixed-width types so the ATmega328P (16-bit
// int) and the host (32-bit int) give bit-identical results.
//
//   int32_t pwm = lm::div_round(u_mpwm, 1000);   // milli-PWM -> PWM, half away from 0
//   uint16_t v  = lm::isqrt32(1177962700UL);     // 34321
#pragma once
#include <stdint.h>

namespace lm {

// num / den rounded half away from zero; den > 0.
int32_t div_round(int32_t num, int32_t den);

inline int32_t clamp32(int32_t v, int32_t lo, int32_t hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}
// The 16-bit clamp: on the AVR a 32-bit compare costs twice the code.
inline int16_t clamp16(int16_t v, int16_t lo, int16_t hi) { return v < lo ? lo : (v > hi ? hi : v); }

// floor(sqrt(v)) for any 32-bit value (bitwise method, no division).
uint16_t isqrt32(uint32_t v);

}  // namespace lm
