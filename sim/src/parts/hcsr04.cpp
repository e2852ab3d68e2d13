#include "sim/parts/hcsr04.h"

#include <cmath>

#include "sim/mcu.h"

extern "C" {
#include <sim_avr.h>
#include <sim_cycle_timers.h>
#include <sim_irq.h>
}

namespace lmsim {
namespace {

const char* kIrqNames[Hcsr04::kIrqCount] = {"<hcsr04.trig", ">hcsr04.echo"};

}  // namespace

double Hcsr04::speed_of_sound_m_s(double t) { return 331.3 * std::sqrt(1.0 + t / 273.15); }

Hcsr04::Hcsr04(Mcu& mcu, DistanceFn distance_cm)
    : Hcsr04(mcu, ResponseFn([d = std::move(distance_cm)]() {
        Response r;
        const std::optional<double> cm = d ? d() : std::nullopt;
        if (cm.has_value()) {
          r.kind = Response::Kind::Distance;
          r.value = cm.value();
        }
        return r;
      })) {}

Hcsr04::Hcsr04(Mcu& mcu, ResponseFn response) : mcu_(mcu), response_(std::move(response)) {
  irq_ = avr_alloc_irq(&mcu.avr()->irq_pool, 0, kIrqCount, kIrqNames);
  avr_irq_register_notify(irq_ + Trig, &Hcsr04::on_trig, this);
  mcu.on_reset([this] {
    // The module is powered separately from the MCU: a reset does not clear a
    // stuck line, but pending timers are gone, so an echo in flight ends now.
    busy_ = false;
    if (fault_ != Fault::StuckHigh) set_echo(false);
    else set_echo(echo_high_);
  });
}

Hcsr04::~Hcsr04() { avr_free_irq(irq_, kIrqCount); }

avr_irq_t* Hcsr04::irq(Irq which) const { return irq_ + which; }

void Hcsr04::set_stuck(bool stuck) {
  if (stuck) {
    fault_ = Fault::StuckHigh;
    set_echo(true);
  } else if (fault_ == Fault::StuckHigh) {
    fault_ = Fault::None;
    busy_ = false;
    set_echo(false);
  }
}

void Hcsr04::set_echo(bool high) {
  echo_high_ = high;
  avr_raise_irq(irq_ + Echo, high ? 1 : 0);
}

void Hcsr04::on_trig(avr_irq_t* /*irq*/, uint32_t value, void* self) {
  auto* p = static_cast<Hcsr04*>(self);
  const bool high = value != 0;
  if (high == p->trig_high_) return;
  p->trig_high_ = high;
  const uint64_t now = p->mcu_.cycle();
  if (high) {
    p->trig_rise_cycle_ = now;
    return;
  }
  const uint64_t width_cycles = now - p->trig_rise_cycle_;
  if (width_cycles < Mcu::us_to_cycles(kMinTriggerUs) || p->busy_) return;
  p->busy_ = true;
  ++p->pings_;
  if (p->fault_ == Fault::NeverAnswers) return;  // stays busy: a dead module
  avr_cycle_timer_register_usec(
      p->mcu_.avr(), kEchoDelayUs,
      [](avr_t*, avr_cycle_count_t, void* s) -> avr_cycle_count_t {
        static_cast<Hcsr04*>(s)->start_echo();
        return 0;
      },
      p);
}

void Hcsr04::start_echo() {
  Response r = response_ ? response_() : Response{};
  if (fault_ == Fault::StuckHigh) r.kind = Response::Kind::StuckHigh;
  if (false_rate_ > 0 && std::uniform_real_distribution<double>(0, 1)(rng_) < false_rate_) {
    r.kind = Response::Kind::Distance;
    r.value = std::uniform_real_distribution<double>(2.0, 400.0)(rng_);
  }
  const double v = speed_of_sound_m_s(temperature_c_);
  switch (r.kind) {
    case Response::Kind::Distance:
      last_distance_cm_ = r.value;
      width_us_ = r.value >= 2.0 && r.value <= 400.0
                      ? static_cast<uint32_t>(std::lround(2.0 * r.value / 100.0 / v * 1e6))
                      : kNoEchoUs;
      break;
    case Response::Kind::WidthUs:
      width_us_ = static_cast<uint32_t>(std::lround(r.value));
      last_distance_cm_ = width_us_ * 1e-6 * v / 2.0 * 100.0;
      break;
    case Response::Kind::NoEcho:
      width_us_ = kNoEchoUs;
      last_distance_cm_ = -1;
      break;
    case Response::Kind::NeverAnswers:  // this ping gets nothing; the next may
      last_distance_cm_ = -1;
      busy_ = false;
      return;
    case Response::Kind::StuckHigh:
      last_distance_cm_ = -1;
      set_echo(true);
      return;
  }
  set_echo(true);
  avr_cycle_timer_register_usec(
      mcu_.avr(), width_us_,
      [](avr_t*, avr_cycle_count_t, void* s) -> avr_cycle_count_t {
        auto* self = static_cast<Hcsr04*>(s);
        self->set_echo(false);
        self->busy_ = false;
        return 0;
      },
      this);
}

}  // namespace lmsim
