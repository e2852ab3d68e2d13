#include "core/auto_cal.h"

#include "core/obstacle_fsm.h"
#include "core/robot_model.h"

namespace lm {

void AutoCal::start(const Config& cfg, Robot* robot, Calibrator* samples, Calibration* levels) {
  cfg_ = &cfg;
  robot_ = robot;
  cal_ = samples;
  levels_ = levels;
  cal_->reset();
  s_[0] = s_[1] = Sensor{0xFFFF, 0, 0, 0, 0, 0, 0, 0};
  begin_turn(Step::Fast);
}

void AutoCal::begin_turn(Step s) {
  step_ = s;
  ticks_ = 0;
  turn_ticks_ = 0;
  for (Sensor& x : s_) x.edges = 0;
}

uint8_t AutoCal::track(Sensor& s, uint16_t v, const uint16_t* raw, uint8_t n, uint8_t index) {
  if (v < s.lo) s.lo = v;
  if (v > s.hi) s.hi = v;
  if (s.hi < s.lo + limits().min_contrast_lsb) return kNoCrossing;  // floor and line not both seen yet
  const uint16_t span = static_cast<uint16_t>(s.hi - s.lo);
  const uint16_t mid = static_cast<uint16_t>(s.lo + span / 2), band = static_cast<uint16_t>(span / 8);
  // Sampled once the span is known (a whole crossing seen): the first one's
  // rising edge would pass for the top of the line. A tick's samples count
  // only if all are near one extreme: a tick spent on the line's edge (the
  // spot partly on the tape) is neither floor nor line.
  uint16_t tick_lo = 0xFFFF, tick_hi = 0;
  for (uint8_t i = 0; i < n; ++i) {
    if (raw[i] < tick_lo) tick_lo = raw[i];
    if (raw[i] > tick_hi) tick_hi = raw[i];
  }
  const uint16_t near = static_cast<uint16_t>(span / 16);  // 40 LSB on a 650 LSB span
  const bool white = n > 0 && tick_hi <= s.lo + near, black = n > 0 && tick_lo + near >= s.hi;
  // Only the slow turn samples: at the fast one's speed a tick is never all on the line.
  for (uint8_t i = 0; s.armed && step_ == Step::Slow && (white || black) && i < n; ++i)
    cal_->add(index, white ? Surface::White : Surface::Black, raw[i]);
  if (s.above && v + band < mid) {
    s.above = 0;
    s.armed = 1;
  } else if (!s.above && v > mid + band) {
    s.above = 1;
    if (!s.armed) return kUntimed;  // the crossing that showed the line: its rise is not timed
    // The motors still coming round: an interval from a crossing then was up to 15 % long.
    if (coming_round()) return kUntimed;
    if (s.edges == 0) s.first = ticks_;
    else if (s.edges == 1) s.second = ticks_;
    if (s.edges < 2) ++s.edges;
    return kTimed;
  }
  return kNoCrossing;
}

// The slow turn's first half fast turn: the motors (lag up to 0.15 s) are
// still coming round from the fast turn the other way.
bool AutoCal::coming_round() const {
  return step_ == Step::Slow && ticks_ < ms_to_ticks(robot_->spin_fast_ms / 2, cfg_->tick_ms);
}

bool AutoCal::measured() const {
  const uint8_t need = limits().samples;
  for (uint8_t i = 0; i < 2; ++i)
    if (s_[i].edges < 2 || (step_ == Step::Slow && (cal_->white(i).count() < need || cal_->black(i).count() < need)))
      return false;
  return true;
}

// Two crossings of one sensor are half a turn apart: the turn is twice the
// mean of both sensors' intervals.
uint16_t AutoCal::half_turns_ms() const {
  const uint32_t ticks = static_cast<uint32_t>(s_[0].second - s_[0].first) + (s_[1].second - s_[1].first);
  return static_cast<uint16_t>(ticks * cfg_->tick_ms);  // (a + b) / 2 * 2
}

void AutoCal::steered(const MotorCommand& c, int16_t error_permille) {
  if (step_ != Step::Straight) return;
  // The line's side, not the sign of the steering: between the sensors the
  // steering is the integral's, whose sign may flip at any heading.
  const bool was_right = steer_right_;
  const bool right = error_permille < 0 ? true : (error_permille > 0 ? false : was_right);
  steer_right_ = right;
  if (ticks_ < ms_to_ticks(kSettleMs, cfg_->tick_ms)) return;
  if (right && !was_right) {  // a switch: a cycle ends and the next begins here
    if (turn_ticks_ == 0) {
      sums_[kLeft] = sums_[kRight] = 0;
    } else {
      sums_[kLeftWhole] = sums_[kLeft];
      sums_[kRightWhole] = sums_[kRight];
    }
    if (turn_ticks_ < 0xFFFF) ++turn_ticks_;
  }
  // Follow duties are 0..255 (mix clamps them).
  sums_[kLeft] += static_cast<uint16_t>(c.left_pwm);
  sums_[kRight] += static_cast<uint16_t>(c.right_pwm);
}

AutoCal::Drive AutoCal::tick(uint16_t left, uint16_t right, const uint16_t* raw_l, const uint16_t* raw_r, uint8_t n,
                             bool line_seen) {
  Drive d{false, 0, kCoast};
  if (!running()) return d;
  if (ticks_ < 0xFFFF) ++ticks_;
  if (step_ == Step::Straight) {
    // The spin has just stopped with a sensor on the line's edge: the line may
    // slip out from under both sensors for a moment while the controller
    // brings the robot round.
    unseen_ = line_seen ? 0 : static_cast<uint8_t>(unseen_ == 255 ? 255 : unseen_ + 1);
    if (unseen_ > ms_to_ticks(kStraightLostMs, cfg_->tick_ms)) {
      step_ = Step::LostLine;
      return d;
    }
    if (ticks_ >= ms_to_ticks(kStraightMs, cfg_->tick_ms)) {
      // Whole cycles when there were two switches; else all since the settling.
      const bool whole = turn_ticks_ >= 2;
      const uint8_t at = whole ? kLeftWhole : kLeft;
      robot_->trim_permille = trim_from_wheels(sums_[at], sums_[at + 1]);
      robot_->measured = 1;
      step_ = Step::Done;
      return d;
    }
    d.follow = true;
    d.pwm = cfg_->avoid_pwm;
    return d;
  }
  const bool slow = step_ == Step::Slow;
  const uint8_t crossed_l = track(s_[0], left, raw_l, n, 0), crossed_r = track(s_[1], right, raw_r, n, 1);
  const bool crossed = crossed_l == kTimed || crossed_r == kTimed;
  // The phase counts from the turn's start heading, aligned with the line (the
  // robot was put down so, or the fast turn ended so). But when the fast
  // turn's momentum carries the robot past that (the motors' lag), the slow
  // turn first brings it back: the sensor that ended the fast turn crosses
  // the line again within half a fast turn, and the phase counts from there.
  if (coming_round() && ((crossed_l && s_[0].ended) || (crossed_r && s_[1].ended))) ticks_ = 0;
  if (turn_ticks_ == 0 && measured()) {
    const uint16_t ms = half_turns_ms();
    turn_ticks_ = static_cast<uint16_t>(ms / cfg_->tick_ms);
    // Written now (the old values are no longer needed): kept even if the straight then fails.
    if (slow) robot_->spin_slow_ms = ms;
    else robot_->spin_fast_ms = ms;
  }
  // A crossing within a quarter turn of the start heading ends the turn.
  const uint16_t phase = turn_ticks_ ? static_cast<uint16_t>(ticks_ % turn_ticks_) : 0;
  if (crossed && turn_ticks_ && (phase < turn_ticks_ / 4 || phase > turn_ticks_ - turn_ticks_ / 4)) {
    if (!slow) {
      s_[0].ended = crossed_l == kTimed;
      s_[1].ended = crossed_l != kTimed;
      begin_turn(Step::Slow);  // the slow turn ends the spinning: it overshoots least
    } else {
      check_ = cal_->verify(limits(), levels_);
      if (check_.status != CalStatus::Ok) {
        step_ = Step::Refused;
        return d;
      }
      step_ = Step::Straight;  // the levels are written (verify)
      ticks_ = 0;
      turn_ticks_ = 0;
      for (uint32_t& x : sums_) x = 0;
      unseen_ = 0;
      steer_right_ = false;
      d.follow = true;
      d.pwm = cfg_->avoid_pwm;
      return d;
    }
  } else if (ticks_ >= ms_to_ticks(kTurnTimeoutMs, cfg_->tick_ms)) {
    step_ = Step::NoLine;
    return d;
  }
  d.command = spin(step_ == Step::Slow, step_ == Step::Slow ? robot_->cal_pwm : robot_->cal_fast_pwm);
  return d;
}

}  // namespace lm
