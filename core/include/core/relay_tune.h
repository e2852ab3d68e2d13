// `tune`: the gains for this robot at this speed, by relay feedback
// (Astrom & Hagglund; the Arduino PID autotune libraries): while the robot
// follows the line, the controller is replaced by a relay, u = +d when the
// line is left of centre and -d when right (d = onoff_pwm, with a hysteresis
// of kHysteresisPermille), which makes the robot weave about the line at its
// own critical period. After one settling period, kPeriods periods are
// measured: T_u from the upward zero crossings of e, the amplitude a as half
// the mean peak-to-peak error. The describing function of a relay gives the
// ultimate gain K_u = 4 d / (pi a), and the classic Ziegler-Nichols rule the
// gains (core/ziegler_nichols.h).
//
//   lm::RelayTune t;
//   t.start(cfg);
//   int16_t u = t.step(e, line_seen);      // every tick, instead of the PID
//   if (t.done()) gains = t.gains();       // or t.failed()
#pragma once
#include <stdint.h>

#include "core/config.h"
#include "core/pid.h"

namespace lm {

class RelayTune {
 public:
  static constexpr int16_t kHysteresisPermille = 50;
  static constexpr uint8_t kPeriods = 4;
  static constexpr uint16_t kTimeoutMs = 15000;

  void start(const Config& cfg);
  int16_t step(int16_t error_permille, bool line_seen);

  bool running() const { return state_ == State::Running; }
  bool done() const { return state_ == State::Done; }
  bool failed() const { return state_ == State::LostLine || state_ == State::NoOscillation; }
  bool lost_line() const { return state_ == State::LostLine; }
  int32_t ku_milli() const { return ku_milli_; }
  uint16_t tu_ms() const { return tu_ms_; }
  uint16_t amplitude_permille() const { return amplitude_; }
  PidGains gains() const;

 private:
  enum class State : uint8_t { Idle = 0, Running, Done, LostLine, NoOscillation };
  void finish();

  const Config* cfg_ = nullptr;
  State state_ = State::Idle;
  int8_t relay_ = 1;          // +1 / -1
  uint8_t crossings_ = 0;     // upward zero crossings of e so far
  uint16_t ticks_ = 0;
  uint16_t first_ = 0;        // tick of the crossing that starts the measured periods
  int16_t peak_ = 0, trough_ = 0;  // extremes of e in the current period
  int32_t swing_sum_ = 0;     // peak - trough of the measured periods
  int32_t ku_milli_ = 0;
  uint16_t tu_ms_ = 0;
  uint16_t amplitude_ = 0;
};

}  // namespace lm
