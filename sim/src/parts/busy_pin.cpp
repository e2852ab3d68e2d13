#include "sim/parts/busy_pin.h"

#include "sim/mcu.h"

extern "C" {
#include <sim_avr.h>
#include <sim_irq.h>
}

namespace lmsim {
namespace {

const char* kIrqNames[BusyPin::kIrqCount] = {"<busy.led"};

}  // namespace

BusyPin::BusyPin(Mcu& mcu) : mcu_(mcu) {
  irq_ = avr_alloc_irq(&mcu.avr()->irq_pool, 0, kIrqCount, kIrqNames);
  avr_irq_register_notify(irq_ + Led, &BusyPin::on_pin, this);
}

BusyPin::~BusyPin() { avr_free_irq(irq_, kIrqCount); }

avr_irq_t* BusyPin::irq(Irq which) const { return irq_ + which; }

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
