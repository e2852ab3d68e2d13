#include "sim/parts/ir_sensors.h"

#include "sim/mcu.h"

extern "C" {
#include <avr_adc.h>
#include <sim_avr.h>
#include <sim_io.h>
#include <sim_irq.h>
}

namespace lmsim {
namespace {

const char* kIrqNames[IrSensors::kIrqCount] = {"16>tcrt5000.left_mv", "16>tcrt5000.right_mv"};

}  // namespace

uint16_t adc_count_to_mv(uint16_t count) {
  if (count >= 1023) return 5000;
  return static_cast<uint16_t>((static_cast<uint32_t>(count) * 5000 + 1022) / 1023);
}

IrSensors::IrSensors(Mcu& mcu) : mcu_(mcu) { irq_ = avr_alloc_irq(&mcu.avr()->irq_pool, 0, kIrqCount, kIrqNames); }

IrSensors::~IrSensors() {
  if (hooked_)
    avr_irq_unregister_notify(avr_io_getirq(mcu_.avr(), AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_OUT_TRIGGER), &IrSensors::on_conversion,
                              this);
  avr_free_irq(irq_, kIrqCount);
}

void IrSensors::set_adc_noise(bool on) {
  noise_ = on;
  if (on && !hooked_) {
    avr_irq_register_notify(avr_io_getirq(mcu_.avr(), AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_OUT_TRIGGER), &IrSensors::on_conversion,
                            this);
    hooked_ = true;
  }
  raise();
}

// simavr raises the trigger as a conversion starts, before it reads the input.
void IrSensors::on_conversion(avr_irq_t*, uint32_t, void* self) {
  IrSensors* ir = static_cast<IrSensors*>(self);
  if (!ir->noise_) return;
  ir->step_ = static_cast<uint8_t>((ir->step_ + 1) % 3);  // odd period: each input of a burst gets all three
  ir->raise();
}

void IrSensors::raise() {
  static const int kOffsetMv[3] = {0, 5, -5};
  const int d = noise_ ? kOffsetMv[step_] : 0;
  for (int i = 0; i < kIrqCount; ++i) {
    const int v = mv_[i] + d;
    avr_raise_irq(irq_ + i, static_cast<uint32_t>(v < 0 ? 0 : v > 5000 ? 5000 : v));
  }
}

avr_irq_t* IrSensors::irq(Irq which) const { return irq_ + which; }

void IrSensors::set_mv(uint16_t left_mv, uint16_t right_mv) {
  mv_[Left] = left_mv > 5000 ? 5000 : left_mv;
  mv_[Right] = right_mv > 5000 ? 5000 : right_mv;
  raise();
}

}  // namespace lmsim
