// The two TCRT5000 outputs as seen by the ADC: millivolts on A0 (left) and A1
// (right), answered on every conversion the firmware starts
// (ADC_IRQ_OUT_TRIGGER -> ADC_IRQ_ADCn, with vcc = avcc = aref = 5000 mV).
//
//   lmsim::IrSensors ir(mcu);
//   ir.set_mv(700, 3900);   // left on white, right on black
#pragma once
#include <stdint.h>

struct avr_irq_t;

namespace lmsim {

class Mcu;

class IrSensors {
 public:
  explicit IrSensors(Mcu& mcu);
  void set_mv(uint16_t left_mv, uint16_t right_mv);
  uint16_t left_mv() const { return mv_[0]; }
  uint16_t right_mv() const { return mv_[1]; }
  uint64_t conversions() const { return conversions_; }

 private:
  static void on_trigger(avr_irq_t* irq, uint32_t value, void* self);
  void raise(uint8_t channel);

  Mcu& mcu_;
  avr_irq_t* trigger_ = nullptr;
  avr_irq_t* channel_[2] = {nullptr, nullptr};
  uint16_t mv_[2] = {0, 0};
  uint64_t conversions_ = 0;
};

// Millivolts for an ADC count at 5 V that the ADC turns back into exactly that
// count (simavr: count = mv * 1023 / 5000, truncated).
uint16_t adc_count_to_mv(uint16_t count);

}  // namespace lmsim
