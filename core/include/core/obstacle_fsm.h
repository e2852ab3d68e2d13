// The five-state supervisor (paper, "Obstacle Avoidance Finite State Machine").
// Driven by ticks and inputs only: no clock, no delay, so it runs the same on
// the AVR and on the host. Durations are configured in ms and counted in ticks
// (rounded to the nearest tick). Obstacle "samples" are ultrasonic samples:
// the input is the debounced run of consecutive near samples.
//
//  #  from     condition (checked in this order)                 to       entry action
//  1  FOLLOW   streak >= detect (3)                               DETECT   - (keeps following)
//  2  FOLLOW   line not seen for > lost_samples (10) ticks        SEARCH   pick spin direction
//  3  DETECT   streak >= detect + confirm (3 + 2)                 AVOID    phase = STOP
//  4  DETECT   streak == 0 (a clear sample)                       FOLLOW   - (keeps following; lost count kept)
//  5  DETECT   line not seen for > lost_samples ticks             SEARCH   pick spin direction
//  6  AVOID    phases done, latest sample still near (streak > 0) AVOID    phase = STOP (loop)
//  7  AVOID    phases done, clear                                 RECOVER  spiral from start radius
// (Pilot: entering AVOID or SEARCH makes the line estimator forget the line,
// so only a sensor that sees it again counts as "line seen".)
//  8  RECOVER  line seen                                          FOLLOW   reset controller
//  9  RECOVER  recover_ms elapsed                                 SEARCH   pick spin direction
// 10  SEARCH   line seen                                          FOLLOW   reset controller
// 11  SEARCH   search_timeout_ms elapsed (when > 0)               SEARCH   motors off, gave_up
//
// Outputs per state: FOLLOW and DETECT drive with the line controller
// (follow = true); AVOID runs STOP (brake), REVERSE, TURN (spin left), FORWARD,
// RETURN (spin right), PASS (forward), skipping 0 ms phases; RECOVER curls a
// spiral whose radius grows linearly to recover_radius_mm; SEARCH spins in
// place at search_pwm. docs/state_machine.md has the diagram.
//
//   lm::ObstacleFsm fsm;
//   fsm.configure(cfg);
//   fsm.start(lm::State::Follow);
//   lm::FsmOutput out = fsm.step({line.seen, line.error_permille, debounce.streak()});
//   lm::MotorCommand cmd = out.follow ? mix(...) : out.command;
#pragma once
#include <stdint.h>

#include "contract/states.h"
#include "core/config.h"
#include "core/motor_command.h"

namespace lm {

// lm::State and its printed names: contract/states.h.

enum class AvoidPhase : uint8_t { Stop = 0, Reverse, Turn, Forward, Return, Pass, Done };
const char* avoid_phase_name(AvoidPhase p);

struct FsmInputs {
  bool line_seen;
  int16_t line_error_permille;
  uint8_t obstacle_streak;
};

struct FsmOutput {
  State state;
  bool entered;          // the state was (re-)entered on this tick
  bool follow;           // drive with the line controller this tick
  MotorCommand command;  // the manoeuvre when !follow
  bool gave_up;          // SEARCH timed out: motors off, report the line lost
};

// ms -> ticks, rounded to the nearest tick.
uint16_t ms_to_ticks(uint16_t ms, uint16_t tick_ms);

class ObstacleFsm {
 public:
  // Keeps a reference: cfg must outlive the FSM (the firmware owns one Config).
  void configure(const Config& cfg);
  void start(State s);  // enter any state (entry action included)
  FsmOutput step(const FsmInputs& in);

  State state() const { return state_; }
  AvoidPhase avoid_phase() const { return phase_; }
  uint8_t lost_count() const { return lost_; }
  uint16_t ticks_in_state() const { return ticks_; }

 private:
  void enter(State s);
  bool count_lost(bool seen);  // true when the line has been lost too long
  void begin_phase(AvoidPhase from);
  uint16_t phase_ticks(AvoidPhase p) const;
  MotorCommand avoid_command() const;
  MotorCommand recover_command() const;
  MotorCommand spin(bool left, uint8_t pwm) const;
  bool turn_left(TurnDir d) const;

  const Config* cfg_ = nullptr;
  State state_ = State::Follow;
  AvoidPhase phase_ = AvoidPhase::Stop;
  uint16_t phase_left_ = 0;   // ticks left in the current AVOID phase
  uint16_t ticks_ = 0;        // ticks since the state was entered
  uint16_t limit_ = 0;        // RECOVER / SEARCH: its duration in ticks, set on entry
  uint8_t lost_ = 0;
  int8_t last_side_ = 0;      // +1 line last seen left, -1 right
  bool spin_left_ = false;    // chosen on SEARCH / RECOVER entry
  bool entered_ = false;
};

}  // namespace lm
