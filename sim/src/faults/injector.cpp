#include "sim/faults/injector.h"

#include <algorithm>

#include "sim/board.h"

extern "C" {
#include <avr_adc.h>
#include <sim_avr.h>
#include <sim_io.h>
#include <sim_irq.h>
}

namespace lmsim::faults {
namespace {

constexpr uint16_t kRailMv = 5000;
constexpr double kFullV = 8.4, kBridgeDropV = 2.0, kBrownOutV = 4.2, kRestV = 6.5, kSagV_per_s = 0.6;
constexpr double kSlipFraction = 0.3;
constexpr double kResetWithinS = 1.5;

int scaled(int duty, double k) { return static_cast<int>(duty * k); }

}  // namespace

bool Injector::Bursts::on(double t, std::mt19937& rng) {
  if (start_s < 0 || t >= end_s) {
    start_s = t + std::uniform_real_distribution<double>(0.2, 1.5)(rng);
    end_s = start_s + std::uniform_real_distribution<double>(0.05, 0.5)(rng);
  }
  return t >= start_s && t < end_s;
}

Injector::Injector(const Cell& c, uint32_t seed, uint32_t hang_byte_address)
    : cell_(c), rng_(seed * 7919u + static_cast<uint32_t>(c.unit) * 31u + static_cast<uint32_t>(c.mode)),
      hang_address_(hang_byte_address) {}

Injector::~Injector() { detach(); }

void Injector::detach() {
  if (trigger_) avr_irq_unregister_notify(trigger_, on_conversion, this);
  trigger_ = nullptr;
  board_ = nullptr;
}

bool Injector::due(const twin::WorldStep& s) {
  if (!s.started) return false;
  if (go_t_s_ < 0) go_t_s_ = s.t_s;
  const bool following = s.state == lm::RunState::Follow || s.state == lm::RunState::Detect;
  bool moment = cell_.during == During::Follow ? following && s.t_s >= go_t_s_ + kFollowInjectS
                                               : s.state == lm::RunState::Avoid;
  if (cell_.mode != Mode::Reset) return moment;
  if (due_s_ < 0 && moment) due_s_ = s.t_s + std::uniform_real_distribution<double>(0, kResetWithinS)(rng_);
  return due_s_ >= 0 && s.t_s >= due_s_;
}

void Injector::begin(Board& b, twin::WorldStep& s) {
  injected_ = s.t_s;
  if (is_ir(cell_.unit)) held_mv_ = s.ir_mv[cell_.unit == Unit::IrLeft ? 0 : 1];
  if (cell_.unit == Unit::Sonar && cell_.mode == Mode::Stuck) b.sonar.set_stuck(true);
  if (is_ir(cell_.unit) && cell_.mode == Mode::Garbage) {
    board_ = &b;
    trigger_ = avr_io_getirq(b.mcu.avr(), AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_OUT_TRIGGER);
    avr_irq_register_notify(trigger_, on_conversion, this);
  }
  if (cell_.unit == Unit::Mcu) {
    if (cell_.mode == Mode::Hang) b.mcu.jump_soon(hang_address_);
    else b.mcu.reset_soon(Mcu::kExternalFlag), ++resets_caused_;
  }
  if (cell_.unit == Unit::Battery && cell_.mode == Mode::Brownout) {
    b.mcu.reset_soon(Mcu::kBrownOutFlag);
    ++resets_caused_;
  }
}

// Every conversion of a garbage sensor reads fresh noise (simavr converts the
// millivolts last raised on the input, after this trigger).
void Injector::on_conversion(avr_irq_t*, uint32_t, void* self) {
  Injector* in = static_cast<Injector*>(self);
  const int side = in->cell_.unit == Unit::IrLeft ? 0 : 1;
  const uint32_t mv = std::uniform_int_distribution<uint32_t>(0, kRailMv)(in->rng_);
  avr_raise_irq(in->board_->ir.irq(side == 0 ? IrSensors::Left : IrSensors::Right), mv);
}

void Injector::apply_ir(twin::WorldStep& s, int side) {
  uint16_t& mv = s.ir_mv[side];
  switch (cell_.mode) {
    case Mode::Off: mv = kRailMv; break;
    case Mode::Stuck: mv = held_mv_; break;
    case Mode::Garbage: mv = static_cast<uint16_t>(std::uniform_int_distribution<int>(0, kRailMv)(rng_)); break;
    case Mode::Intermittent:
      if (bursts_.on(s.t_s, rng_)) mv = kRailMv;
      break;
    case Mode::Wrong: {
      const double half = (s.ir_black_mv[side] - s.ir_white_mv[side]) / 2;
      mv = static_cast<uint16_t>(std::clamp(mv + half, 0.0, static_cast<double>(kRailMv)));
      break;
    }
    default: break;
  }
}

void Injector::drive(WheelCommand& c) {
  if (!injected_) return;
  if (cell_.unit == Unit::Battery) {
    const double k = std::clamp((battery_v_ - kBridgeDropV) / (kFullV - kBridgeDropV), 0.0, 1.0);
    c.left = scaled(c.left, k);
    c.right = scaled(c.right, k);
    return;
  }
  if (!is_motor(cell_.unit)) return;
  const bool left = cell_.unit == Unit::MotorLeft;
  int& duty = left ? c.left : c.right;
  switch (cell_.mode) {
    case Mode::Stalled:
      duty = 0;
      (left ? c.brake_left : c.brake_right) = true;
      break;
    case Mode::Weak: duty = scaled(duty, 0.5); break;
    case Mode::Slip:
      if (bursts_.on(t_s_, rng_)) duty = scaled(duty, kSlipFraction);
      break;
    default: break;
  }
}

// The pack sags under load until the 5 V rail browns out; unloaded it recovers.
void Injector::sag(Board& b, const twin::WorldStep& s) {
  if (cell_.mode != Mode::Sag || browned_out_) return;
  battery_v_ = kFullV - kSagV_per_s * (s.t_s - *injected_);
  if (battery_v_ >= kBrownOutV) return;
  browned_out_ = true;
  battery_v_ = kRestV;
  b.mcu.reset_soon(Mcu::kBrownOutFlag);
  ++resets_caused_;
}

void Injector::apply(Board& b, twin::WorldStep& s) {
  if (is_ir(cell_.unit)) return apply_ir(s, cell_.unit == Unit::IrLeft ? 0 : 1);
  if (cell_.unit == Unit::Battery) return sag(b, s);
  if (cell_.unit == Unit::Serial && s.t_s < *injected_ + kFloodS && b.uart.idle()) {
    std::string bytes(16, '\0');
    for (char& c : bytes) c = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng_));
    b.uart.send_raw(bytes);
  }
}

void Injector::step(Board& b, twin::WorldStep& s) {
  t_s_ = s.t_s;
  if (!injected_ && due(s)) begin(b, s);
  if (injected_) apply(b, s);
}

void Injector::ping(Hcsr04::Response& r) {
  pings_.emplace_back(t_s_, r);
  while (pings_.size() > 2 && pings_[1].first <= t_s_ - kSlowPingS) pings_.pop_front();
  if (!injected_ || cell_.unit != Unit::Sonar) return;
  switch (cell_.mode) {
    case Mode::Off: r = Hcsr04::Response{Hcsr04::Response::Kind::NeverAnswers, 0}; break;
    case Mode::Stuck: r = Hcsr04::Response{Hcsr04::Response::Kind::StuckHigh, 0}; break;
    case Mode::Wrong: r = Hcsr04::Response{Hcsr04::Response::Kind::Distance, kWrongSonarCm}; break;
    case Mode::Intermittent:
      if (bursts_.on(t_s_, rng_)) r = Hcsr04::Response{Hcsr04::Response::Kind::NeverAnswers, 0};
      break;
    case Mode::Slow: r = pings_.front().second; break;
    default: break;
  }
}

}  // namespace lmsim::faults
