#include "hal/adc.h"

#include <avr/interrupt.h>
#include <avr/io.h>

namespace hal {
namespace {

uint16_t samples_[2][kAdcMaxSamples];
volatile uint8_t index_;   // conversions done in this burst
volatile uint8_t total_;   // 2 * samples per channel

void start_conversion(uint8_t channel) {
  ADMUX = _BV(REFS0) | channel;           // AVcc reference, right adjusted
  ADCSRA |= _BV(ADSC);
}

}  // namespace

void adc_init() {
  DIDR0 = _BV(ADC0D) | _BV(ADC1D);        // no digital input buffers on A0/A1
  ADMUX = _BV(REFS0);
  ADCSRA = _BV(ADEN) | _BV(ADIE) | _BV(ADPS2) | _BV(ADPS1) | _BV(ADPS0);  // /128
  total_ = 0;
  index_ = 0;
}

void adc_start_burst(uint8_t samples_per_channel) {
  if (samples_per_channel == 0) samples_per_channel = 1;
  if (samples_per_channel > kAdcMaxSamples) samples_per_channel = kAdcMaxSamples;
  index_ = 0;
  total_ = static_cast<uint8_t>(2 * samples_per_channel);
  start_conversion(0);
}

bool adc_burst_done() { return index_ >= total_; }

const uint16_t* adc_samples(uint8_t channel) { return samples_[channel & 1]; }

ISR(ADC_vect) {
  const uint8_t i = index_;
  samples_[i & 1][i >> 1] = ADC;          // reads ADCL then ADCH
  index_ = static_cast<uint8_t>(i + 1);
  if (i + 1 < total_) start_conversion(static_cast<uint8_t>((i + 1) & 1));
}

}  // namespace hal
