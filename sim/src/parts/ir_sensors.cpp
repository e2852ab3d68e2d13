#include "sim/parts/ir_sensors.h"

#include "sim/mcu.h"

extern "C" {
#include <sim_avr.h>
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

IrSensors::IrSensors(Mcu& mcu) { irq_ = avr_alloc_irq(&mcu.avr()->irq_pool, 0, kIrqCount, kIrqNames); }

IrSensors::~IrSensors() { avr_free_irq(irq_, kIrqCount); }

avr_irq_t* IrSensors::irq(Irq which) const { return irq_ + which; }

void IrSensors::set_mv(uint16_t left_mv, uint16_t right_mv) {
  mv_[Left] = left_mv > 5000 ? 5000 : left_mv;
  mv_[Right] = right_mv > 5000 ? 5000 : right_mv;
  for (int i = 0; i < kIrqCount; ++i) avr_raise_irq(irq_ + i, mv_[i]);
}

}  // namespace lmsim
