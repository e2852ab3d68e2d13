#include "hal/adc.h"

#include <avr/interrupt.h>
#include <avr/io.h>

#include "contract/pins.h"

namespace hal {
namespace {

// Left on even conversions, right on odd: the multiplexer is the channel.
constexpr uint8_t kChannel[2] = {lm::pins::adc_channel(lm::pins::kIrLeft), lm::pins::adc_channel(lm::pins::kIrRight)};
static_assert(lm::pins::kIrLeft.port == 'C' && lm::pins::kIrRight.port == 'C', "IR inputs are ADC pins (port C)");

uint16_t samples_[2][kAdcMaxSamples];
volatile uint8_t index_;   // conversions done in this burst
volatile uint8_t total_;   // 2 * samples per channel

void start_conversion(uint8_t channel) {
  ADMUX = _BV(REFS0) | channel;           // AVcc reference, right adjusted
  ADCSRA |= _BV(ADSC);
}

}  // namespace

void adc_init() {
  DIDR0 = static_cast<uint8_t>(_BV(kChannel[0]) | _BV(kChannel[1]));  // no digital input buffers on them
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
  start_conversion(kChannel[0]);
}

bool adc_burst_done() { return index_ >= total_; }

const uint16_t* adc_samples(uint8_t channel) { return samples_[channel & 1]; }

ISR(ADC_vect) {
  const uint8_t i = index_;
  samples_[i & 1][i >> 1] = ADC;          // reads ADCL then ADCH
  index_ = static_cast<uint8_t>(i + 1);
  if (i + 1 < total_) start_conversion(kChannel[(i + 1) & 1]);
}

}  // namespace hal
