// The five-state supervisor (paper, "Obstacle Avoidance Finite State Machine").
// Driven by ticks and inputs only: no clock, no delay, so it runs the same on
// the AVR and on the host. Durations are configured in ms and counted in ticks
// (rounded to the nearest tick); AVOID's distances and angles become ticks
// through the robot's measured turn timing (robot_model.h). "near" is the
// obstacle debounce's count (ultrasonic.h): in a row, or among the last pings.
//
//  #  from     condition (checked in this order)                 to       entry action
//  1  FOLLOW   near >= detect (3)                                 DETECT   - (keeps following)
//  2  FOLLOW   line not seen for > lost_samples (10) ticks        SEARCH   pick spin direction
//  3  DETECT   near >= detect + confirm (3 + 2)                   AVOID    phase = STOP, one more try
//  4  DETECT   near == 0                                          FOLLOW   - (keeps following; lost count kept)
//  5  DETECT   line not seen for > lost_samples ticks             SEARCH   pick spin direction
//  6  AVOID    phases done, still near, tries left                AVOID    phase = STOP, one more try
//  7  AVOID    phases done, clear                                 RECOVER  spiral from start radius
//  8  RECOVER  line seen                                          FOLLOW   reset controller
//  9  RECOVER  recover_ms elapsed                                 SEARCH   pick spin direction
// 10  SEARCH   line seen                                          FOLLOW   reset controller
// 11  SEARCH   search_timeout_ms elapsed (when > 0)               SEARCH   motors off, gave up (line)
// 12  AVOID    entering it once more than avoid_tries (when > 0)  AVOID    motors off, gave up (obstacle)
// 13  AVOID    TURN done and still near (watch on)                AVOID    motors off, gave up (sonar): a box
//              straight ahead is not ahead after turning away from it; a sonar stuck on a near reading is (Fault::SonarNear)
// Tries count AVOID entries; a clear ping after kClearMs in FOLLOW starts
// the count again (a robot back on the line before the box meets it sooner). (Pilot: entering AVOID or SEARCH makes the line
// estimator forget the line, so only a sensor that sees it counts.)
//
// Outputs per state: FOLLOW and DETECT drive with the line controller
// (follow = true); AVOID runs STOP (brake, ms), ALIGN (spin toward the line
// until the estimate says it is between the sensors or has crossed to the
// other side, at most align_deg: the manoeuvre starts square to the line,
// not turned as the weave left it at the brake), REVERSE (mm), TURN (spin
// left, deg), ASIDE (forward, mm), RETURN (spin right, deg), PASS (forward,
// mm), skipping 0 phases, straight phases trimmed (robot_model.h); RECOVER
// curls a spiral whose radius grows linearly to recover_radius_mm; SEARCH
// spins in place at search_pwm. docs/state_machine.md has the diagram.
//
//   lm::ObstacleFsm fsm;
//   fsm.configure(cfg, robot);
//   fsm.start(lm::State::Follow);
//   lm::FsmOutput out = fsm.step({line.seen, line.error_permille, debounce.count(), debounce.last_clear()});
//   lm::MotorCommand cmd = out.follow ? mix(...) : out.command;
#pragma once
#include <stdint.h>

#include "contract/states.h"
#include "core/config.h"
#include "core/motor_command.h"

namespace lm {

// lm::State and its printed names: contract/states.h.

enum class AvoidPhase : uint8_t { Stop = 0, Align, Reverse, Turn, Aside, Return, Pass, Done };
const char* avoid_phase_name(AvoidPhase p);

// Why the supervisor stopped the robot by itself.
enum class GiveUp : uint8_t { None = 0, LineLost, Obstacle, Sonar };

struct FsmInputs {
  bool line_seen;
  int16_t line_error_permille;
  uint8_t obstacle_count;  // near pings (ObstacleDebounce::count)
  bool obstacle_clear;     // the latest ping was measured and not near
};

struct FsmOutput {
  State state;
  bool entered;          // the state was (re-)entered on this tick
  bool follow;           // drive with the line controller this tick
  GiveUp gave_up;        // the motors are off and the robot has stopped
  MotorCommand command;  // the manoeuvre when !follow
};

// ms -> ticks, rounded to the nearest tick.
uint16_t ms_to_ticks(uint16_t ms, uint16_t tick_ms);

class ObstacleFsm {
 public:
  static constexpr uint16_t kClearMs = 3000;  // FOLLOW this long, then a clear ping: tries start again
  // Keeps references: cfg and robot must outlive the FSM (the firmware owns one of each).
  void configure(const Config& cfg, const Robot& robot);
  void start(State s);  // enter any state (entry action included); tries start again
  FsmOutput step(const FsmInputs& in);

  State state() const { return state_; }
  const Robot& robot() const { return *robot_; }
  AvoidPhase avoid_phase() const { return phase_; }
  uint8_t lost_count() const { return lost_; }
  uint8_t avoid_tries() const { return tries_; }
  uint16_t ticks_in_state() const { return ticks_; }

 private:
  void enter(State s);
  bool count_lost(bool seen);  // true when the line has been lost too long
  void begin_phase(uint8_t from);
  uint16_t phase_ticks(uint8_t phase) const;
  MotorCommand avoid_command() const;
  MotorCommand recover_command() const;
  bool turn_left(TurnDir d) const;

  const Config* cfg_ = nullptr;
  const Robot* robot_ = nullptr;
  State state_ = State::Follow;
  AvoidPhase phase_ = AvoidPhase::Stop;
  uint16_t phase_left_ = 0;   // ticks left in the current AVOID phase
  uint16_t ticks_ = 0;        // ticks since the state was entered
  uint16_t limit_ = 0;        // RECOVER / SEARCH: its duration in ticks, set on entry
  uint8_t lost_ = 0;
  uint8_t tries_ = 0;         // AVOID entries since a clear ping kClearMs into FOLLOW
  int8_t last_side_ = 0;      // +1 line last seen left, -1 right
  int8_t side_ = 0;           // this tick's error: +1 line left, -1 right, 0 between (or none)
  bool spin_left_ = false;    // chosen on SEARCH / RECOVER entry, and for ALIGN
  bool entered_ = false;
};

// Spin in place at pwm, to the left (counter-clockwise) or to the right.
MotorCommand spin(bool left, uint8_t pwm);

}  // namespace lm
