// Watches the sensors and the steering while the robot runs, and names what
// has gone wrong so the pilot can stop instead of circling or driving off on
// a reading that cannot be trusted (docs/faults.md). What a real TCRT5000 and
// HC-SR04 never do, and a broken one does:
//
//   IR at the rail       a tick's readings all >= 1018 or <= 5 for 250 ms: a dead
//                        LED or an open pull-up reads the 5 V rail, a pulled-out
//                        signal wire floats to either rail (a black line reads ~800)
//   IR stuck             over 1 s of turning (|left - right| duty >= 100) its partner
//                        swung by kSwing or more and the sensor read black (at or above
//                        its threshold) all the time, or stayed within 1 LSB: turning
//                        sweeps both sensors over floor and line alike, so a sensor
//                        that does neither is stuck or offset (a quiet real sensor over
//                        a plain floor has a quiet partner, and so has one that holds
//                        the line through a curve the turn matches; a wide line is left
//                        behind by a turn: no fault)
//   IR flat              every sample of 500 ms of ticks the same value: a working
//                        sensor always jitters by a count or two (this one is stuck, or its wire holds a level)
//   IR noisy             the 5 samples of one tick 300 LSB or more apart, 3 ticks in 5:
//                        the line cannot cross a sensor in the 1 ms they take
//   steering saturated   |u| at the limit for 2 s while following: one motor stalled,
//                        or a sensor stuck on a grey reading pulls the robot round
//   sonar silent         10 pings in a row without an echo pulse, or ECHO stuck high
//                        (300 ms at the tuned ping period)
//   line lost again      SEARCH entered 5 times within 5 s (a leaky count: each entry
//                        adds 5 s, time takes it away; over 4 x 5 s is a fault, so a loss
//                        every 0.8 s faults at the 5th, one every 4 s after a minute): a
//                        stalled or slipping wheel pivots the robot off the line as soon
//                        as SEARCH finds it, or the line has ended. The tuned robot at
//                        PWM 255 on curves15 loses it up to 3 times in 3 s and recovers
//
// Only while running; reset() at `go`.
//
//   lm::SensorWatch w;
//   w.configure(20);                         // tick_ms
//   lm::Fault f = w.tick(left, right, 5, cal, u_pwm, lm::SensorWatch::kFollowing | lm::SensorWatch::kTurning,
//                        pings, faulted_pings);
//   if (f != lm::Fault::None) stop_and_report(f);
#pragma once
#include <stdint.h>

#include "core/calibration.h"

namespace lm {

enum class Fault : uint8_t {
  None = 0,
  LeftRail, RightRail,
  LeftStuck, RightStuck,
  LeftNoisy, RightNoisy,
  Steering,
  Sonar,
  SonarNear,  // the obstacle stayed ahead while AVOID turned away (obstacle_fsm.h, row 13)
  Losses,     // the line lost kLosses times within kLossWindowMs (leaky)
};

class SensorWatch {
 public:
  static constexpr uint16_t kRailHigh = 1018;
  static constexpr uint16_t kRailLow = 5;
  static constexpr uint16_t kNoisySpread = 300;
  static constexpr int16_t kTurningPwm = 100;
  static constexpr uint16_t kSwing = 200;

  void configure(uint16_t tick_ms);
  void reset();
  static constexpr uint8_t kSilentPings = 10;
  static constexpr uint8_t kLosses = 5;
  static constexpr uint16_t kLossWindowMs = 5000;

  // What the robot does this tick (tick's flags; eight arguments fit the AVR's registers).
  static constexpr uint8_t kFollowing = 1;  // the line controller drives
  static constexpr uint8_t kTurning = 2;    // the wheels differ by kTurningPwm or more
  static constexpr uint8_t kLost = 4;       // SEARCH was entered: the line is lost

  // One tick: this tick's raw samples, the calibration (thresholds), the
  // controller output, the flags above, and this tick's pings and how many
  // of them were faults.
  Fault tick(const uint16_t* left, const uint16_t* right, uint8_t n, const Calibration& cal, int16_t u_pwm,
             uint8_t flags, uint8_t pings, uint8_t faulted_pings);

 private:
  struct Side {
    uint16_t lo, hi;   // raw range over the current stuck window
    uint8_t rail;      // ticks in a row at a rail
    uint8_t noisy;     // bit history of noisy ticks (last 5)
    uint8_t flat;      // ticks in a row whose samples all equal the last tick's
    uint8_t last_lsb;  // low byte of the last tick's sample
  };
  Fault side(Side& s, const uint16_t* v, uint8_t n, bool turning, uint8_t index);
  Fault stuck(const Calibration& cal) const;

  Side s_[2] = {};
  uint8_t window_ = 0;      // turning ticks in the current stuck window
  uint8_t steering_ = 0;    // ticks in a row at the steering limit
  uint8_t sonar_ = 0;       // faulted pings in a row
  uint8_t quarter_ = 0;     // ticks in 250 ms (rail 1, stuck 4, steering 8, loss window 20 of them)
  uint16_t loss_left_ = 0;  // leaky count of SEARCH entries: a loss window's ticks each
};

}  // namespace lm
