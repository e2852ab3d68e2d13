#include "sim/parts/busy_pin.h"

#include "sim/mcu.h"

extern "C" {
#include <avr_ioport.h>
#include <sim_avr.h>
#include <sim_irq.h>
}

namespace lmsim {

BusyPin::BusyPin(Mcu& mcu) : mcu_(mcu) {
  pin_ = avr_io_getirq(mcu.avr(), AVR_IOCTL_IOPORT_GETIRQ('B'), IOPORT_IRQ_PIN5);
  avr_irq_register_notify(pin_, &BusyPin::on_pin, this);
}

void BusyPin::on_pin(avr_irq_t* /*irq*/, uint32_t value, void* self) {
  auto* p = static_cast<BusyPin*>(self);
  const bool high = value != 0;
  if (high == p->high_) return;
  p->high_ = high;
  const uint64_t now = p->mcu_.cycle();
  if (high) {
    if (p->have_current_ && now - p->last_fall_ > Mcu::us_to_cycles(kGapUs)) {
      ++p->stats_.ticks;
      p->stats_.total_cycles += p->current_;
      if (p->current_ > p->stats_.max_cycles) p->stats_.max_cycles = p->current_;
      p->current_ = 0;
    }
    p->rise_ = now;
    p->have_current_ = true;
  } else {
    p->current_ += now - p->rise_;
    p->last_fall_ = now;
  }
}

WorkStats BusyPin::stats() const { return stats_; }

void BusyPin::reset_stats() {
  stats_ = WorkStats{};
  current_ = 0;
  have_current_ = false;
}

}  // namespace lmsim
