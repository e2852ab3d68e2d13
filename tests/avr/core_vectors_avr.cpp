// Runs tests/vectors/core_vectors on the ATmega328P and prints "V name hash"
// per component, then "V done", over the UART; tests/sim/core_vectors_test.cpp
// runs this program in simavr and compares with the host.
#include <avr/interrupt.h>

#include "core_vectors.h"
#include "hal/tick.h"
#include "hal/uart.h"

namespace {

void put(const char* s) {
  uint8_t n = 0;
  while (s[n]) ++n;
  while (!hal::uart_write(s, n)) {
  }
}

void emit(const char* name, uint32_t hash) {
  char hex[10];
  for (int8_t i = 7; i >= 0; --i) {
    const uint8_t nib = static_cast<uint8_t>((hash >> (4 * i)) & 0xF);
    hex[7 - i] = static_cast<char>(nib < 10 ? '0' + nib : 'a' + nib - 10);
  }
  hex[8] = '\n';
  hex[9] = '\0';
  put("V ");
  put(name);
  put(" ");
  put(hex);
}

}  // namespace

int main() {
  hal::uart_init();
  sei();
  lm::run_core_vectors(emit);
  put("V done\n");
  for (;;) hal::sleep_idle();
}
