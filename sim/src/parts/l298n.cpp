#include "sim/parts/l298n.h"

#include "sim/mcu.h"

extern "C" {
#include <sim_avr.h>
#include <sim_irq.h>
}

namespace lmsim {
namespace {

const char* kIrqNames[L298n::kIrqCount] = {"<l298n.in1", "<l298n.in2", "<l298n.in3",
                                           "<l298n.in4", "8<l298n.ena", "8<l298n.enb"};

}  // namespace

L298n::L298n(Mcu& mcu) : mcu_(mcu) {
  irq_ = avr_alloc_irq(&mcu.avr()->irq_pool, 0, kIrqCount, kIrqNames);
  for (int i = 0; i < kIrqCount; ++i) avr_irq_register_notify(irq_ + i, &L298n::on_input, this);
  mcu.on_reset([this] {  // all outputs float low at reset: the bridge lets go
    duty_[0] = duty_[1] = 0;
    inputs_ = 0;
    changed();
  });
}

L298n::~L298n() { avr_free_irq(irq_, kIrqCount); }

avr_irq_t* L298n::irq(Irq which) const { return irq_ + which; }

void L298n::on_input(avr_irq_t* irq, uint32_t value, void* self) {
  auto* p = static_cast<L298n*>(self);
  const uint32_t which = irq->irq;
  if (which == EnA || which == EnB) {
    p->duty_[which - EnA] = static_cast<uint8_t>(value > 255 ? 255 : value);
  } else if (value) {
    p->inputs_ = static_cast<uint8_t>(p->inputs_ | (1 << which));
  } else {
    p->inputs_ = static_cast<uint8_t>(p->inputs_ & ~(1 << which));
  }
  p->changed();
}

WheelCommand L298n::command() const {
  WheelCommand c;
  const bool in[4] = {(inputs_ & 1) != 0, (inputs_ & 2) != 0, (inputs_ & 4) != 0, (inputs_ & 8) != 0};
  const int duty[2] = {duty_[0], duty_[1]};
  int* out[2] = {&c.left, &c.right};
  bool* brake[2] = {&c.brake_left, &c.brake_right};
  for (int s = 0; s < 2; ++s) {
    const bool a = in[2 * s], b = in[2 * s + 1];
    if (duty[s] == 0) continue;          // enable low: coast
    if (a == b) *brake[s] = true;        // enable high, inputs equal: fast stop
    else *out[s] = a ? duty[s] : -duty[s];
  }
  return c;
}

void L298n::changed() {
  const WheelCommand c = command();
  if (c == last_) return;
  last_ = c;
  if (on_change_) on_change_(mcu_.cycle(), c);
}

}  // namespace lmsim
