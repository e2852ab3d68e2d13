// `cal auto`: the robot calibrates itself on the line, as Pololu's 3pi and
// Zumo examples do, and times its own turning while it does (robot_model.h).
// Put it on a straight stretch of line, centred:
//
//   1 FAST   spin right at cal_fast_pwm. Each sensor sweeps floor and line; the
//            extremes seen set each sensor's span, and from then on a tick
//            whose samples all lie within span/16 of the low extreme goes to
//            the white accumulator, of the high one to the black
//            (core/calibration.h); a tick on the line's edge to neither.
//            (The slow turn samples; this one arms the sensors and times.)
//            A reading rising through mid-span (after the crossing that set
//            the span) is a line crossing; on a straight line each sensor
//            crosses it twice per turn, so the time between two of its
//            crossings is half a turn. Once both sensors have crossed twice
//            and the accumulators are full, the turn time is known, and the
//            spin ends at the next crossing in front of the robot (within a
//            quarter turn of the start heading): a sensor on the line's edge,
//            the robot about aligned with the line.
//   2 SLOW   the same spinning left at cal_pwm: a second duty for the
//            turn-rate line. Slow, it ends nearest the line (the motors'
//            lag turns it on a little after the crossing). Its first half
//            fast turn is not timed (the motors still coming round), and its
//            phase counts from the sensor that ended the fast turn crossing
//            back over the line, if it does then: the fast turn's momentum
//            carried the robot past the line before it came round.
//   3 CHECK  the levels are verified like `cal black`'s (noise, contrast,
//            polarity) and applied.
//   4 STRAIGHT  follow the line at avoid_pwm for kStraightMs (4 s). On a
//            straight the two-sensor controller weaves from edge to edge of
//            the line (each half-cycle ~0.3 s at PWM 100); after kSettleMs the
//            wheel duties are summed over whole cycles, from one time the
//            line comes under the right sensor after the left to the last
//            such time, where the heading is about the same. The ratio of
//            the sums is the trim that drives straight (robot_model.h); a
//            follow that never switches counts all of it. (A mean of u over
//            the last 2.56 s, not whole cycles, was off by up to 150
//            permille on the twin's robots; cycles of the steering's sign,
//            which between the sensors is the integral's, 37 permille rms
//            and 97 at most on 30 joint robots; of the line's side, 29 and 68.)
//
// Each turn ends once both sensors have crossed the line twice and the
// accumulators have their samples; a turn that sees no line in
// kTurnTimeoutMs fails, as does a straight that loses the line for more than
// kStraightLostMs. Put it down with a metre of straight line ahead.
//
//   lm::AutoCal a;
//   a.start(cfg, &settings.robot, &calibrator, &settings.cal);
//   // every tick, with the filtered readings:
//   lm::AutoCal::Drive d = a.tick(left, right, samples, n, line_seen);
//   // d.follow: run the line controller at d.pwm, then a.steered(command, line_error);
//   // else drive d.command
//   (verified levels and the turn timing are written at the start of
//   STRAIGHT, which follows with them; the trim when it is Done)
#pragma once
#include <stdint.h>

#include "core/calibration.h"
#include "core/config.h"
#include "core/motor_command.h"

namespace lm {

class AutoCal {
 public:
  enum class Step : uint8_t { Idle = 0, Slow, Fast, Straight, Done, NoLine, Refused, LostLine };
  static constexpr uint16_t kTurnTimeoutMs = 12000;
  static constexpr uint16_t kStraightMs = 4000;
  static constexpr uint16_t kStraightLostMs = 400;
  static constexpr uint16_t kSettleMs = 600;  // the straight's start (the robot coming round) is not summed

  // The limits its levels must pass: fewer samples than `cal white`/`cal
  // black` (a line crossing gives a few ticks of black), and twice the noise
  // of a still sensor: a moving spot's samples include some of the line's
  // edge, where the spot is not quite all on the tape (docs/calibration.md).
  static CalLimits limits() {
    CalLimits l;  // C++11: a struct with member initialisers takes no braced list
    l.samples = 16;
    l.max_sigma_lsb = 16;
    l.min_contrast_lsb = 100;
    return l;
  }

  struct Drive {
    bool follow;           // run the line controller at pwm (STRAIGHT)
    uint8_t pwm;
    MotorCommand command;  // otherwise: this
  };

  // samples: where the levels are measured (the firmware shares the
  // calibrator of `cal white`/`cal black`); levels: written when verified;
  // robot: its duties and straight time read, its turn timing and trim written
  // when done.
  void start(const Config& cfg, Robot* robot, Calibrator* samples, Calibration* levels);
  void stop() { step_ = Step::Idle; }
  // One tick: the median-filtered readings (edges, extremes), this tick's raw
  // samples (the accumulators), and while following whether the line is seen.
  Drive tick(uint16_t left, uint16_t right, const uint16_t* raw_l, const uint16_t* raw_r, uint8_t n, bool line_seen);
  // After a tick that said follow: the wheel duties the controller gave.
  void steered(const MotorCommand& c, int16_t error_permille);

  Step step() const { return step_; }
  bool running() const { return step_ >= Step::Slow && step_ <= Step::Straight; }
  const Calibrator& calibrator() const { return *cal_; }
  const CalCheck& check() const { return check_; }  // Refused: why

 private:
  struct Sensor {
    uint16_t lo, hi;   // extremes seen
    uint8_t above : 1; // the last reading was above mid-span
    uint8_t armed : 1; // the span was known before this crossing began
    uint8_t edges : 2; // timed crossings this turn (counts to 2)
    uint8_t ended : 1; // its crossing ended the fast turn
    uint16_t first, second;  // ticks of the first two
  };
  void begin_turn(Step s);
  enum : uint8_t { kNoCrossing = 0, kUntimed, kTimed };
  uint8_t track(Sensor& s, uint16_t v, const uint16_t* raw, uint8_t n, uint8_t index);  // a crossing?
  bool coming_round() const;  // SLOW, its first half fast turn
  bool measured() const;
  uint16_t half_turns_ms() const;  // the turn's time from both sensors' crossings

  const Config* cfg_ = nullptr;
  Robot* robot_ = nullptr;
  Calibrator* cal_ = nullptr;
  Calibration* levels_ = nullptr;
  CalCheck check_{};
  // STRAIGHT's duty sums (kept scalar: gcc 5.4 takes a union member of
  // struct type for one that needs a constructor, and App must stay constant)
  enum : uint8_t { kLeft = 0, kRight, kLeftWhole, kRightWhole };
  union {
    Sensor s_[2] = {};    // the turns
    uint32_t sums_[4];    // STRAIGHT: duties since the first switch; the same up to the latest switch
  };
  Step step_ = Step::Idle;
  uint16_t ticks_ = 0;       // ticks in this step
  uint16_t turn_ticks_ = 0;  // once measured: one turn at this step's duty; STRAIGHT: switches seen
  uint8_t unseen_ = 0;       // STRAIGHT: ticks in a row without the line (saturates)
  bool steer_right_ = false; // STRAIGHT: the last tick's left duty was above the right
};

}  // namespace lm
