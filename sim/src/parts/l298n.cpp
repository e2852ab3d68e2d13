#include "sim/parts/l298n.h"

#include "sim/mcu.h"

extern "C" {
#include <avr_ioport.h>
#include <avr_timer.h>
#include <sim_avr.h>
#include <sim_irq.h>
}

namespace lmsim {

L298n::L298n(Mcu& mcu) : mcu_(mcu) {
  avr_t* avr = mcu.avr();
  pwm_[0] = avr_io_getirq(avr, AVR_IOCTL_TIMER_GETIRQ('1'), TIMER_IRQ_OUT_PWM0);
  pwm_[1] = avr_io_getirq(avr, AVR_IOCTL_TIMER_GETIRQ('1'), TIMER_IRQ_OUT_PWM1);
  for (int i = 0; i < 2; ++i) avr_irq_register_notify(pwm_[i], &L298n::on_pwm, this);
  for (int i = 0; i < 4; ++i) {
    pin_[i] = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('D'), IOPORT_IRQ_PIN4 + i);
    avr_irq_register_notify(pin_[i], &L298n::on_pin, this);
  }
  mcu.on_reset([this] {  // all outputs float low at reset: the bridge lets go
    duty_[0] = duty_[1] = 0;
    inputs_ = 0;
    changed();
  });
}

void L298n::on_pwm(avr_irq_t* irq, uint32_t value, void* self) {
  auto* p = static_cast<L298n*>(self);
  const int side = irq == p->pwm_[0] ? 0 : 1;
  p->duty_[side] = static_cast<uint8_t>(value > 255 ? 255 : value);
  p->changed();
}

void L298n::on_pin(avr_irq_t* irq, uint32_t value, void* self) {
  auto* p = static_cast<L298n*>(self);
  for (int i = 0; i < 4; ++i) {
    if (irq == p->pin_[i]) {
      if (value) p->inputs_ = static_cast<uint8_t>(p->inputs_ | (1 << i));
      else p->inputs_ = static_cast<uint8_t>(p->inputs_ & ~(1 << i));
    }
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
