#include "core/relay_tune.h"

#include "core/obstacle_fsm.h"
#include "core/ziegler_nichols.h"

namespace lm {

void RelayTune::start(const Config& cfg) {
  cfg_ = &cfg;
  state_ = State::Running;
  relay_ = 1;
  crossings_ = 0;
  ticks_ = 0;
  peak_ = trough_ = 0;
  swing_sum_ = 0;
}

int16_t RelayTune::step(int16_t e, bool line_seen) {
  if (state_ != State::Running) return 0;
  ++ticks_;
  if (!line_seen) {
    state_ = State::LostLine;
    return 0;
  }
  if (e > peak_) peak_ = e;
  if (e < trough_) trough_ = e;
  if (relay_ < 0 && e > kHysteresisPermille) {  // an upward crossing: one period ends
    relay_ = 1;
    ++crossings_;
    if (crossings_ == 2) first_ = ticks_;  // the first period settles
    if (crossings_ > 2) swing_sum_ += peak_ - trough_;
    peak_ = trough_ = e;
    if (crossings_ == kPeriods + 2) finish();
  } else if (relay_ > 0 && e < -kHysteresisPermille) {
    relay_ = -1;
  }
  if (state_ == State::Running && ticks_ >= ms_to_ticks(kTimeoutMs, cfg_->tick_ms)) state_ = State::NoOscillation;
  return static_cast<int16_t>(relay_ * cfg_->onoff_pwm);
}

void RelayTune::finish() {
  tu_ms_ = static_cast<uint16_t>(static_cast<uint32_t>(ticks_ - first_) * cfg_->tick_ms / kPeriods);
  amplitude_ = static_cast<uint16_t>(swing_sum_ / (2 * kPeriods));
  if (amplitude_ == 0 || tu_ms_ == 0) {
    state_ = State::NoOscillation;
    return;
  }
  // K_u = 4 d / (pi a) with a in units (permille / 1000), x1000: 4/pi = 1.273239.
  ku_milli_ = static_cast<int32_t>(static_cast<uint32_t>(cfg_->onoff_pwm) * 1273239UL / amplitude_);
  state_ = State::Done;
}

PidGains RelayTune::gains() const { return ziegler_nichols_classic(ku_milli_, tu_ms_); }

}  // namespace lm
