#include "core/pilot.h"

#include "core/robot_model.h"

namespace lm {

void Pilot::configure(const Config& cfg, const Calibration& cal, const Robot& robot) {
  cfg_ = &cfg;
  speed_cm_s_ = speed_of_sound_cm_s(cfg.temperature_dc);
  estimator_.configure(cfg.line_mode, cal, cfg.tick_ms, cfg.base_pwm);
  fsm_.configure(cfg, robot);
  // Kp and Ki scale with the speed (gain_ref_pwm): the same steering per
  // distance travelled, so the same path, at any base_pwm (docs/configurations.md).
  const int32_t ref = cfg.gain_ref_pwm, base = cfg.base_pwm;
  const int32_t kp = ref ? cfg.kp_milli * base / ref : cfg.kp_milli;
  const int32_t ki = ref ? cfg.ki_milli * base / ref : cfg.ki_milli;
  pid_.configure(PidGains{kp, ki, cfg.kd_milli}, cfg.tick_ms, cfg.integral_limit_milli, 255,
                 cfg.conditional_integration != 0);
  onoff_.configure(cfg.onoff_pwm);
  watch_.configure(cfg.tick_ms);
}

void Pilot::start(Mode m) {
  was_following_ = false;
  line_was_seen_ = true;
  left_.reset();
  right_.reset();
  estimator_.reset();
  debounce_.reset();
  watch_.reset();
  fsm_.start(State::Follow);
  pid_.reset(0);
  mode_ = m;
  if (m == Mode::Tune) {
    proc_.tune = RelayTune();
    proc_.tune.start(*cfg_);
  }
}

void Pilot::start_auto_cal(Calibrator* samples, Calibration* levels, Robot* robot) {
  start(Mode::AutoCal);
  proc_.cal = AutoCal();
  proc_.cal.start(*cfg_, robot, samples, levels);
}

void Pilot::stop() { mode_ = Mode::Idle; }

void Pilot::finish(PilotOutputs& out, Stop why) {
  out.stopped_in = static_cast<uint8_t>(mode_);
  mode_ = Mode::Idle;
  out.stopped = why;
  out.command = kCoast;
}

RunState Pilot::shown() const {
  if (mode_ == Mode::AutoCal) return RunState::Cal;
  if (mode_ == Mode::Tune) return RunState::Tune;
  return run_state(fsm_.state(), mode_ != Mode::Idle);
}

int16_t Pilot::control(int16_t e, bool reset, bool reacquired) {
  if (cfg_->controller == ControllerKind::OnOff) return onoff_.step(e);
  if (reset) pid_.reset(e);
  // Found again after a loss: e steps from +-1000 to a sensor's reading.
  // That is not motion, so no derivative kick (it would stop the turn that
  // is bringing the line in).
  else if (reacquired) pid_.rebase(e);
  return pid_.step(e);
}

// The line controller at base_pwm: FOLLOW, DETECT, and the straight of `cal auto`.
void Pilot::follow(PilotOutputs& out, uint8_t base_pwm, bool reset, bool reacquired) {
  out.u_pwm = control(out.line.error_permille, reset, reacquired);
  out.command = mix(base_pwm, out.u_pwm, cfg_->steer_toward != 0, cfg_->turn_slowdown_pct);
}

void Pilot::run_auto_cal(const PilotInputs& in, PilotOutputs& out) {
  AutoCal& a = proc_.cal;
  const AutoCal::Drive d =
      a.tick(out.left_filtered, out.right_filtered, in.left_adc, in.right_adc, in.adc_count, out.line.seen);
  if (d.follow) {
    const bool first = !was_following_;
    if (first) {  // the levels are fresh: the robot is on the line, about between its sensors
      estimator_.configure(cfg_->line_mode, estimator_.calibration(), cfg_->tick_ms);
      estimator_.reset();
    }
    follow(out, d.pwm, first, false);
    a.steered(out.command, out.line.error_permille);
  } else {
    out.command = d.command;
  }
  was_following_ = d.follow;
  if (a.running()) return;
  finish(out, a.step() == AutoCal::Step::Done ? Stop::CalDone : Stop::CalFailed);
}

void Pilot::run_tune(PilotOutputs& out) {
  RelayTune& t = proc_.tune;
  out.u_pwm = t.step(out.line.error_permille, out.line.seen);
  out.command = mix(cfg_->base_pwm, out.u_pwm, cfg_->steer_toward != 0, cfg_->turn_slowdown_pct);
  if (!t.running()) finish(out, t.done() ? Stop::TuneDone : Stop::TuneFailed);
}

void Pilot::tick(const PilotInputs& in, PilotOutputs& out) {
  const uint8_t n = in.adc_count > kMaxSamplesPerTick ? kMaxSamplesPerTick : in.adc_count;
  for (uint8_t i = 0; i < n; ++i) {
    left_.push(in.left_adc[i]);
    right_.push(in.right_adc[i]);
  }

  out.left_filtered = left_.value();
  out.right_filtered = right_.value();
  uint8_t faulted = 0;
  for (uint8_t i = 0; i < in.echo_count; ++i) {
    last_range_ = echo_to_range(in.echoes[i], speed_cm_s_);
    if (last_range_.status == RangeStatus::Fault) ++faulted;
    debounce_.add(last_range_, cfg_->obstacle_mm, cfg_->echo_forgive, cfg_->near_window);
  }
  out.range = last_range_;
  out.line = estimator_.update(out.left_filtered, out.right_filtered);
  out.u_pwm = 0;
  out.stopped = Stop::None;
  out.fault = Fault::None;
  out.command = kCoast;
  out.state = fsm_.state();
  bool lost_now = false;  // SEARCH entered this tick

  switch (mode_) {
    case Mode::Idle: break;
    case Mode::AutoCal: run_auto_cal(in, out); break;
    case Mode::Tune: run_tune(out); break;
    case Mode::Follow: {
      const FsmOutput f = fsm_.step(FsmInputs{out.line.seen, out.line.error_permille, debounce_.count(),
                                              debounce_.last_clear()});
      out.state = f.state;
      lost_now = f.state == State::Search && f.entered;
      if (f.follow) {
        // FOLLOW -> DETECT keeps following: reset the controller only when following resumes.
        follow(out, cfg_->base_pwm, !was_following_, out.line.seen && !line_was_seen_);
      } else {
        out.command = f.command;
      }
      was_following_ = f.follow;
      line_was_seen_ = out.line.seen;
      // Leaving the line on purpose (AVOID, from the end of STOP and ALIGN to
      // its end) or having lost it (SEARCH): only a sensor that sees the line
      // counts as finding it again.
      if (f.state == State::Search ? f.entered : f.state == State::Avoid && fsm_.avoid_phase() > AvoidPhase::Align)
        estimator_.forget();
      if (f.gave_up == GiveUp::Sonar) out.fault = Fault::SonarNear;
      if (f.gave_up != GiveUp::None)
        finish(out, f.gave_up == GiveUp::LineLost ? Stop::LineLost : f.gave_up == GiveUp::Sonar ? Stop::Fault : Stop::Obstacle);
      break;
    }
  }
  if (mode_ != Mode::Idle && cfg_->watch) {
    const int16_t dl = out.command.left_pwm, dr = out.command.right_pwm;
    const int16_t diff = dl > dr ? static_cast<int16_t>(dl - dr) : static_cast<int16_t>(dr - dl);
    uint8_t flags = 0;
    if (mode_ == Mode::Follow && was_following_) flags |= SensorWatch::kFollowing;
    // not while `cal auto` spins: its levels are not known yet
    if (diff >= SensorWatch::kTurningPwm && mode_ != Mode::AutoCal) flags |= SensorWatch::kTurning;
    if (lost_now) flags |= SensorWatch::kLost;
    out.fault = watch_.tick(in.left_adc, in.right_adc, n, estimator_.calibration(), out.u_pwm, flags, in.echo_count, faulted);
    if (out.fault != Fault::None) finish(out, Stop::Fault);
  }
  out.shown = shown();
}

}  // namespace lm
