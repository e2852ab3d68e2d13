// The wires between the MCU's pins and the parts of a board, undone before the
// parts free their IRQs (declare a Wiring after the parts it connects, so it is
// destroyed first). Both boards wire their sensors and button through it: the
// test board (sim/board.h) and the bench on a pty (sim/board_pty.h).
//
//   lmsim::Wiring w(mcu);
//   w.connect(ir.irq(IrSensors::Left), mcu.adc_irq(pins::kIrLeft));
//   w.sensors(ir, sonar, button);   // IR A0/A1, HC-SR04 D2/D3, button D8, as on the robot
#pragma once
#include <stdint.h>

#include <utility>
#include <vector>

struct avr_irq_t;

namespace lmsim {

class Mcu;
class IrSensors;
class Hcsr04;
class Button;

class Wiring {
 public:
  explicit Wiring(Mcu& mcu) : mcu_(mcu) {}
  ~Wiring();
  Wiring(const Wiring&) = delete;
  Wiring& operator=(const Wiring&) = delete;

  // Like a wire: from now on `to` follows `from`, starting with the level
  // `from` already carries (a part drives its output from its constructor on).
  void connect(avr_irq_t* from, avr_irq_t* to);
  // The robot's sensor and button wiring (docs/wiring.md, contract/pins.h).
  void sensors(IrSensors& ir, Hcsr04& sonar, Button& button);

 private:
  static void hold_button_level(avr_irq_t* irq, uint32_t value, void* self);

  Mcu& mcu_;
  std::vector<std::pair<avr_irq_t*, avr_irq_t*>> wires_;
};

}  // namespace lmsim
