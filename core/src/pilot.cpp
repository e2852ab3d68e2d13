#include "core/pilot.h"

namespace lm {

void Pilot::configure(const Config& cfg, const Calibration& cal) {
  cfg_ = &cfg;
  cal_ = &cal;
  speed_cm_s_ = speed_of_sound_cm_s(cfg.temperature_dc);
  estimator_.configure(cfg.line_mode, cal);
  fsm_.configure(cfg);
  pid_.configure(PidGains{cfg.kp_milli, cfg.ki_milli, cfg.kd_milli}, cfg.tick_ms,
                 cfg.integral_limit_milli, 255, cfg.conditional_integration != 0);
  onoff_.configure(cfg.onoff_pwm);
}

void Pilot::start() {
  was_following_ = false;
  line_was_seen_ = true;
  left_.reset();
  right_.reset();
  estimator_.reset();
  debounce_.reset();
  fsm_.start(State::Follow);
  pid_.reset(0);
  running_ = true;
}

void Pilot::stop() { running_ = false; }

int16_t Pilot::control(int16_t e, bool reset, bool reacquired) {
  if (cfg_->controller == ControllerKind::OnOff) return onoff_.step(e);
  if (reset) pid_.reset(e);
  // Found again after a loss: e steps from +-1000 to a sensor's reading.
  // That is not motion, so no derivative kick (it would stop the turn that
  // is bringing the line in).
  else if (reacquired) pid_.rebase(e);
  return pid_.step(e);
}

const PilotOutputs& Pilot::tick(const PilotInputs& in) {
  const uint8_t n = in.adc_count > kMaxSamplesPerTick ? kMaxSamplesPerTick : in.adc_count;
  for (uint8_t i = 0; i < n; ++i) {
    left_.push(in.left_adc[i]);
    right_.push(in.right_adc[i]);
  }

  PilotOutputs& out = out_;
  out.left_filtered = left_.value();
  out.right_filtered = right_.value();
  out.range_fresh = in.echo_count > 0;
  for (uint8_t i = 0; i < in.echo_count; ++i) {
    last_range_ = echo_to_range(in.echoes[i], speed_cm_s_);
    debounce_.add(last_range_, cfg_->obstacle_mm, cfg_->echo_forgive);
  }
  out.range = last_range_;
  out.line = estimator_.update(out.left_filtered, out.right_filtered);
  out.u_pwm = 0;
  out.gave_up = false;
  out.command = kCoast;
  out.state = fsm_.state();

  if (running_) {
    const FsmOutput f = fsm_.step(FsmInputs{out.line.seen, out.line.error_permille, debounce_.streak()});
    out.state = f.state;
    if (f.follow) {
      // FOLLOW -> DETECT keeps following: reset the controller only when following resumes.
      out.u_pwm = control(out.line.error_permille, !was_following_, out.line.seen && !line_was_seen_);
      out.command = mix(cfg_->base_pwm, out.u_pwm, cfg_->steer_toward != 0, cfg_->turn_slowdown_pct);
    } else {
      out.command = f.command;
    }
    was_following_ = f.follow;
    line_was_seen_ = out.line.seen;
    // Leaving the line on purpose (AVOID) or having lost it (SEARCH): only a
    // sensor that sees the line counts as finding it again.
    if (f.entered && (f.state == State::Search || f.state == State::Avoid)) estimator_.forget();
    if (f.gave_up) {
      running_ = false;
      out.gave_up = true;
      out.command = kCoast;
    }
  }
  out.running = running_;
  return out;
}

}  // namespace lm
