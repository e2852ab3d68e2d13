// The same pseudo-random inputs through every core component, folded into one
// hash per component. Compiled into an AVR program (tests/avr/) and into the
// host test (tests/sim/core_vectors_test.cpp), which runs that program in
// simavr and checks that both targets produced identical hashes: the core's
// "same inputs, same outputs on the ATmega328P and the host" guarantee, with
// int 16 bits wide on one side and 32 on the other.
//
//   lm::run_core_vectors([](const char* name, uint32_t hash) { print(name, hash); });
#pragma once
#include <stdint.h>

namespace lm {

using VectorSink = void (*)(const char* component, uint32_t hash);
void run_core_vectors(VectorSink sink);

}  // namespace lm
