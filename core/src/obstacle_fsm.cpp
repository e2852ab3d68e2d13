#include "core/obstacle_fsm.h"

#include "core/compiler.h"
#include "core/fixed_point.h"
#include "core/robot_model.h"

namespace lm {

const char* avoid_phase_name(AvoidPhase p) {
  switch (p) {
    case AvoidPhase::Stop: return "stop";
    case AvoidPhase::Align: return "align";
    case AvoidPhase::Reverse: return "reverse";
    case AvoidPhase::Turn: return "turn";
    case AvoidPhase::Aside: return "aside";
    case AvoidPhase::Return: return "return";
    case AvoidPhase::Pass: return "pass";
    case AvoidPhase::Done: return "done";
  }
  return "?";
}

uint16_t ms_to_ticks(uint16_t ms, uint16_t tick_ms) {
  if (tick_ms == 0) tick_ms = 1;
  return static_cast<uint16_t>((static_cast<uint32_t>(ms) + tick_ms / 2) / tick_ms);
}

MotorCommand spin(bool left, uint8_t pwm) {
  const int16_t p = pwm;
  return left ? MotorCommand{static_cast<int16_t>(-p), p, false} : MotorCommand{p, static_cast<int16_t>(-p), false};
}

void ObstacleFsm::configure(const Config& cfg, const Robot& robot) {
  cfg_ = &cfg;
  robot_ = &robot;
}

void ObstacleFsm::start(State s) {
  lost_ = 0;
  tries_ = 0;
  enter(s);
}

bool ObstacleFsm::turn_left(TurnDir d) const {
  if (d == TurnDir::Left) return true;
  if (d == TurnDir::Right) return false;
  return last_side_ >= 0;  // LastSeen: toward where the line was, left if never seen
}

void ObstacleFsm::enter(State s) {
  const State from = state_;
  state_ = s;
  ticks_ = 0;
  entered_ = true;
  if (s == State::Follow && from != State::Detect) lost_ = 0;  // DETECT -> FOLLOW keeps counting a lost line
  if (s == State::Avoid) {
    if (tries_ < 255) ++tries_;
    begin_phase(0);
  }
  if (s == State::Recover || s == State::Search) {
    const bool recover = s == State::Recover;
    spin_left_ = turn_left(recover ? cfg_->recover_turn : cfg_->search_turn);
    limit_ = ms_to_ticks(recover ? cfg_->recover_ms : cfg_->search_timeout_ms, cfg_->tick_ms);
  }
}

uint16_t ObstacleFsm::phase_ticks(uint8_t p) const {
  const Config& c = *cfg_;
  const Robot& r = *robot_;
  switch (static_cast<AvoidPhase>(p)) {
    case AvoidPhase::Stop: return ms_to_ticks(c.avoid_stop_ms, c.tick_ms);
    case AvoidPhase::Align: return side_ ? turn_ticks(r, c.avoid_align_deg, c.avoid_turn_pwm, c.tick_ms) : 0;
    case AvoidPhase::Reverse: return move_ticks(r, c.avoid_reverse_mm, c.avoid_pwm, c.tick_ms);
    case AvoidPhase::Turn: return turn_ticks(r, c.avoid_turn_deg, c.avoid_turn_pwm, c.tick_ms);
    case AvoidPhase::Aside: return move_ticks(r, c.avoid_aside_mm, c.avoid_pwm, c.tick_ms);
    case AvoidPhase::Return: return turn_ticks(r, c.avoid_return_deg, c.avoid_turn_pwm, c.tick_ms);
    case AvoidPhase::Pass: return move_ticks(r, c.avoid_pass_mm, c.avoid_pwm, c.tick_ms);
    case AvoidPhase::Done: break;
  }
  return 0;
}

// First phase at or after `from` that lasts at least one tick.
LM_NOINLINE void ObstacleFsm::begin_phase(uint8_t p) {
  uint16_t n = 0;
  while (p < static_cast<uint8_t>(AvoidPhase::Done) && (n = phase_ticks(p)) == 0) ++p;
  phase_ = static_cast<AvoidPhase>(p);
  phase_left_ = n;
  spin_left_ = side_ > 0;  // ALIGN turns toward the line (no other AVOID phase uses it)
}

bool ObstacleFsm::count_lost(bool seen) {
  if (seen) {
    lost_ = 0;
    return false;
  }
  if (lost_ < 255) ++lost_;
  return lost_ > cfg_->lost_samples;
}

FsmOutput ObstacleFsm::step(const FsmInputs& in) {
  const int16_t e = in.line_error_permille;
  side_ = e > 0 ? 1 : (e < 0 ? -1 : 0);
  if (in.line_seen && side_) last_side_ = side_;
  entered_ = false;
  GiveUp gave_up = GiveUp::None;
  const uint8_t near = in.obstacle_count;
  const uint8_t detect = cfg_->detect_samples;
  const uint16_t confirm = static_cast<uint16_t>(detect + cfg_->confirm_samples);

  switch (state_) {
    case State::Follow:
    case State::Detect:
      // Clear after kClearMs of FOLLOW: past the box. Back on the line before it
      // (the manoeuvre fell short) the next DETECT comes sooner: one more try.
      if (in.obstacle_clear && state_ == State::Follow && ticks_ >= ms_to_ticks(kClearMs, cfg_->tick_ms)) tries_ = 0;
      if (state_ == State::Follow ? near >= detect : near >= confirm) enter(state_ == State::Follow ? State::Detect : State::Avoid);
      else if (state_ == State::Detect && near == 0) enter(State::Follow);
      else if (count_lost(in.line_seen)) enter(State::Search);
      break;
    case State::Avoid:
      // ALIGN ends when the line is between the sensors or has crossed to the
      // other side (and is not begun when it is between them).
      if (phase_ == AvoidPhase::Align && (side_ == 0 || (side_ > 0) != spin_left_)) phase_left_ = 0;
      if (phase_left_ == 0) {
        if (phase_ == AvoidPhase::Turn && cfg_->watch && near >= confirm) {
          gave_up = GiveUp::Sonar;
          break;
        }
        if (phase_ != AvoidPhase::Done) begin_phase(static_cast<uint8_t>(static_cast<uint8_t>(phase_) + 1));
        if (phase_ == AvoidPhase::Done) enter(near > 0 ? State::Avoid : State::Recover);
      }
      break;
    case State::Recover:
    case State::Search:
      if (in.line_seen) enter(State::Follow);
      else if (ticks_ >= limit_) {
        if (state_ == State::Recover) enter(State::Search);
        else if (cfg_->search_timeout_ms != 0) gave_up = GiveUp::LineLost;
      }
      break;
  }
  if (state_ == State::Avoid && cfg_->avoid_tries != 0 && tries_ > cfg_->avoid_tries) gave_up = GiveUp::Obstacle;

  FsmOutput out;
  out.state = state_;
  out.entered = entered_;
  out.gave_up = gave_up;
  out.follow = state_ == State::Follow || state_ == State::Detect;
  out.command = kCoast;
  if (gave_up == GiveUp::None) {
    if (state_ == State::Avoid) {
      out.command = avoid_command();
      if (phase_left_ > 0) --phase_left_;
    } else if (state_ == State::Recover) {
      out.command = recover_command();
    } else if (state_ == State::Search) {
      out.command = spin(spin_left_, cfg_->search_pwm);
    }
  }
  if (ticks_ < 0xFFFF) ++ticks_;
  return out;
}

MotorCommand ObstacleFsm::avoid_command() const {
  const int16_t fwd = cfg_->avoid_pwm;
  switch (phase_) {
    case AvoidPhase::Reverse: return straight(*robot_, static_cast<int16_t>(-fwd));
    case AvoidPhase::Align: return spin(spin_left_, cfg_->avoid_turn_pwm);
    case AvoidPhase::Turn:
    case AvoidPhase::Return: return spin(phase_ == AvoidPhase::Turn, cfg_->avoid_turn_pwm);
    case AvoidPhase::Aside:
    case AvoidPhase::Pass: return straight(*robot_, fwd);
    default: return kBrake;  // Stop
  }
}

// Outer wheel at recover_pwm, inner wheel at outer * (R - h) / (R + h), with the
// radius R growing linearly from the start radius to recover_radius_mm.
MotorCommand ObstacleFsm::recover_command() const {
  const int32_t n = limit_;
  const int32_t r0 = cfg_->recover_start_radius_mm;
  const int32_t r1 = cfg_->recover_radius_mm;
  const int32_t t = ticks_ < n - 1 ? ticks_ : (n > 0 ? n - 1 : 0);
  // The last tick of the spiral (t = n - 1) is at the final radius.
  const int32_t radius = n > 1 ? r0 + (r1 - r0) * t / (n - 1) : r1;
  const int32_t h = robot_->wheel_track_mm / 2;
  const int32_t outer = cfg_->recover_pwm;
  const int32_t inner = radius + h > 0 ? outer * (radius - h) / (radius + h) : -outer;
  const int16_t o = static_cast<int16_t>(outer);
  const int16_t i = static_cast<int16_t>(clamp32(inner, -255, 255));
  // Trimmed as the straight phases are (a weak motor curls the spiral tighter).
  return trimmed(*robot_, spin_left_ ? MotorCommand{i, o, false} : MotorCommand{o, i, false});
}

}  // namespace lm
