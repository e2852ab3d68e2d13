#include "sim/vcd.h"

#include <cstdio>

#include "sim/error.h"
#include "sim/mcu.h"

extern "C" {
#include <avr_ioport.h>
#include <avr_timer.h>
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
  avr_t* avr = mcu.avr();
  avr_vcd_init(avr, path.c_str(), &impl_->vcd, 1000 /* flush period, us */);
  struct Signal {
    char port;
    int pin;
    const char* name;
  };
  const Signal pins[] = {{'D', 2, "TRIG_D2"}, {'D', 3, "ECHO_D3"}, {'D', 4, "IN1_D4"}, {'D', 5, "IN2_D5"},
                         {'D', 6, "IN3_D6"},  {'D', 7, "IN4_D7"},  {'B', 5, "BUSY_D13"}};
  for (const auto& s : pins)
    avr_vcd_add_signal(&impl_->vcd, avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(s.port), IOPORT_IRQ_PIN0 + s.pin), 1,
                       s.name);
  avr_vcd_add_signal(&impl_->vcd, avr_io_getirq(avr, AVR_IOCTL_TIMER_GETIRQ('1'), TIMER_IRQ_OUT_PWM0), 8, "ENA_D9_duty");
  avr_vcd_add_signal(&impl_->vcd, avr_io_getirq(avr, AVR_IOCTL_TIMER_GETIRQ('1'), TIMER_IRQ_OUT_PWM1), 8, "ENB_D10_duty");
  avr_vcd_start(&impl_->vcd);
}

VcdRecorder::~VcdRecorder() {
  avr_vcd_stop(&impl_->vcd);
  avr_vcd_close(&impl_->vcd);
}

}  // namespace lmsim
