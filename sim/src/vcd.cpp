#include "sim/vcd.h"

#include <cstdio>

#include "contract/pins.h"
#include "sim/error.h"
#include "sim/mcu.h"

extern "C" {
#include <sim_avr.h>
#include <sim_vcd_file.h>
}

namespace lmsim {

struct VcdRecorder::Impl {
  avr_vcd_t vcd;
};

VcdRecorder::VcdRecorder(Mcu& mcu, const std::string& path) : impl_(new Impl{}) {
  std::FILE* probe = std::fopen(path.c_str(), "w");
  if (!probe) throw SimError(path + ": cannot write the VCD file");
  std::fclose(probe);
  avr_vcd_init(mcu.avr(), path.c_str(), &impl_->vcd, 1000 /* flush period, us */);
  for (const lm::pins::PinRole& p : lm::pins::kPinTable) {
    if (p.pin.port == 'C' || p.pin == lm::pins::kRxd || p.pin == lm::pins::kTxd) continue;
    const std::string name = std::string(p.role) + "_" + p.nano;
    if (lm::pins::is_timer1_output(p.pin))
      avr_vcd_add_signal(&impl_->vcd, mcu.timer1_pwm_irq(p.pin), 8, (name + "_duty").c_str());
    else
      avr_vcd_add_signal(&impl_->vcd, mcu.pin_irq(p.pin), 1, name.c_str());
  }
  avr_vcd_start(&impl_->vcd);
}

VcdRecorder::~VcdRecorder() {
  avr_vcd_stop(&impl_->vcd);
  avr_vcd_close(&impl_->vcd);
}

}  // namespace lmsim
