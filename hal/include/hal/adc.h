// ADC sampler for the two TCRT5000 sensors.
// Owns: the ADC, ADC_vect, pins A0 (PC0, left) and A1 (PC1, right).
//
// AVcc reference, right-adjusted 10-bit results, prescaler 128:
// 16 MHz / 128 = 125 kHz ADC clock (datasheet: 50-200 kHz for 10 bits),
// 13 ADC clocks = 104 us per conversion (25 clocks for the very first).
// A burst converts L, R, L, R, ... in single-conversion mode, the ISR
// switching the multiplexer between conversions, so the channel of each
// result is the one set before its conversion started (true in hardware and
// in simavr alike). 5 samples per channel take ~1.04 ms.
//
//   hal::adc_init();
//   hal::adc_start_burst(5);
//   while (!hal::adc_burst_done()) hal::sleep_idle();
//   const uint16_t* left = hal::adc_samples(0);
#pragma once
#include <stdint.h>

namespace hal {

constexpr uint8_t kAdcMaxSamples = 5;

void adc_init();
void adc_start_burst(uint8_t samples_per_channel);  // 1..kAdcMaxSamples
bool adc_burst_done();
const uint16_t* adc_samples(uint8_t channel);       // 0 = left (A0), 1 = right (A1)

}  // namespace hal
