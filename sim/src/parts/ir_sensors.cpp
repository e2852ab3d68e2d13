#include "sim/parts/ir_sensors.h"

#include "sim/mcu.h"

extern "C" {
#include <avr_adc.h>
#include <sim_avr.h>
#include <sim_irq.h>
}

namespace lmsim {

uint16_t adc_count_to_mv(uint16_t count) {
  if (count >= 1023) return 5000;
  return static_cast<uint16_t>((static_cast<uint32_t>(count) * 5000 + 1022) / 1023);
}

IrSensors::IrSensors(Mcu& mcu) : mcu_(mcu) {
  avr_t* avr = mcu.avr();
  trigger_ = avr_io_getirq(avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_OUT_TRIGGER);
  channel_[0] = avr_io_getirq(avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0);
  channel_[1] = avr_io_getirq(avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC1);
  avr_irq_register_notify(trigger_, &IrSensors::on_trigger, this);
}

void IrSensors::set_mv(uint16_t left_mv, uint16_t right_mv) {
  mv_[0] = left_mv > 5000 ? 5000 : left_mv;
  mv_[1] = right_mv > 5000 ? 5000 : right_mv;
  raise(0);
  raise(1);
}

void IrSensors::raise(uint8_t channel) { avr_raise_irq(channel_[channel], mv_[channel]); }

void IrSensors::on_trigger(avr_irq_t* /*irq*/, uint32_t value, void* self) {
  auto* p = static_cast<IrSensors*>(self);
  union {
    avr_adc_mux_t mux;
    uint32_t v;
  } e;
  e.v = value;
  ++p->conversions_;
  if (e.mux.kind == ADC_MUX_SINGLE && e.mux.src < 2) p->raise(static_cast<uint8_t>(e.mux.src));
}

}  // namespace lmsim
