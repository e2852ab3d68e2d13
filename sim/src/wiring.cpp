#include "sim/wiring.h"

#include "contract/pins.h"
#include "sim/mcu.h"
#include "sim/parts/button.h"
#include "sim/parts/hcsr04.h"
#include "sim/parts/ir_sensors.h"

extern "C" {
#include <avr_ioport.h>
#include <sim_avr.h>
#include <sim_irq.h>
}

namespace lmsim {

namespace pins = lm::pins;

Wiring::~Wiring() {
  for (const auto& w : wires_) avr_unconnect_irq(w.first, w.second);
}

void Wiring::connect(avr_irq_t* from, avr_irq_t* to) {
  avr_connect_irq(from, to);
  wires_.push_back({from, to});
  if (!(avr_irq_get_flags(from) & IRQ_FLAG_INIT)) avr_raise_irq(from, from->value);
}

void Wiring::sensors(IrSensors& ir, Hcsr04& sonar, Button& button) {
  connect(ir.irq(IrSensors::Left), mcu_.adc_irq(pins::kIrLeft));
  connect(ir.irq(IrSensors::Right), mcu_.adc_irq(pins::kIrRight));
  connect(mcu_.pin_irq(pins::kSonarTrig), sonar.irq(Hcsr04::Trig));
  connect(sonar.irq(Hcsr04::Echo), mcu_.pin_irq(pins::kSonarEcho));
  avr_irq_register_notify(button.irq(), &Wiring::hold_button_level, this);
  connect(button.irq(), mcu_.pin_irq(pins::kButton));
}

// simavr's port drives an input pin from PORTx (the pull-up) on every PORTx
// write unless it is told the pin's level comes from outside: the button's
// level holds against the firmware's writes to PORTB (the busy LED, every tick).
void Wiring::hold_button_level(avr_irq_t* /*irq*/, uint32_t value, void* self) {
  avr_ioport_external_t ext{};
  ext.name = static_cast<unsigned char>(pins::kButton.port);
  ext.mask = 1u << pins::kButton.bit;
  ext.value = (value & 1u) << pins::kButton.bit;
  avr_ioctl(static_cast<Wiring*>(self)->mcu_.avr(), AVR_IOCTL_IOPORT_SET_EXTERNAL(pins::kButton.port), &ext);
}

}  // namespace lmsim
