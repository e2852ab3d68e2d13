#include "core/fixed_point.h"

namespace lm {

int32_t div_round(int32_t num, int32_t den) {
  // C++11 division truncates toward zero on every target, so the bias can be
  // added with the sign of the numerator.
  return num >= 0 ? (num + den / 2) / den : (num - den / 2) / den;
}

uint16_t isqrt32(uint32_t v) {
  uint32_t root = 0;
  uint32_t bit = 1UL << 30;
  while (bit > v) bit >>= 2;
  while (bit != 0) {
    if (v >= root + bit) {
      v -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return static_cast<uint16_t>(root);
}

}  // namespace lm
