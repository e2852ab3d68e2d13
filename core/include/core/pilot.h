// One control tick of the robot, from raw readings to a motor command: the
// whole of the core in the order the firmware runs it.
//
//   ADC burst -> 5-sample median per channel -> line estimate
//   fresh echoes -> distance -> obstacle debounce
//   what runs: the supervisor (ObstacleFsm) and the line controller (PID or
//   on-off) after `go`; `cal auto` (AutoCal); `tune` (RelayTune)
//   -> motor command; the sensor watch may stop any of them (SensorWatch)
//
//   lm::Pilot pilot;
//   pilot.configure(lm::tuned_config(), calibration, robot);
//   pilot.start(lm::Pilot::Mode::Follow);   // `go`
//   lm::PilotInputs in{left, right, 5, echoes, n_echoes};
//   lm::PilotOutputs out;
//   pilot.tick(in, out);                    // out.command -> motors
#pragma once
#include <stdint.h>

#include "core/auto_cal.h"
#include "core/calibration.h"
#include "core/config.h"
#include "core/line_estimator.h"
#include "core/median_filter.h"
#include "core/motor_command.h"
#include "core/obstacle_fsm.h"
#include "core/onoff.h"
#include "core/pid.h"
#include "core/relay_tune.h"
#include "core/sensor_watch.h"
#include "core/ultrasonic.h"

namespace lm {

constexpr uint8_t kMedianWindow = 5;
constexpr uint8_t kMaxSamplesPerTick = 5;

struct PilotInputs {
  const uint16_t* left_adc;   // this tick's samples, oldest first
  const uint16_t* right_adc;
  uint8_t adc_count;          // 0..kMaxSamplesPerTick
  const EchoSample* echoes;   // pings completed since the last tick, oldest first
  uint8_t echo_count;
};

// Why the pilot stopped by itself (this tick).
enum class Stop : uint8_t {
  None = 0,
  LineLost,   // SEARCH ran out (search_ms)
  Obstacle,   // AVOID tried avoid_tries times and the obstacle is still there
  Fault,      // the sensor watch named a fault (PilotOutputs::fault)
  CalDone,    // `cal auto` finished: see Pilot::auto_cal()
  CalFailed,
  TuneDone,   // `tune` finished: see Pilot::tune()
  TuneFailed,
};

struct PilotOutputs {
  uint16_t left_filtered;
  uint16_t right_filtered;
  Range range;                // the latest distance
  LineReading line;
  int16_t u_pwm;              // controller output (0 when not following)
  State state;
  RunState shown;             // what telemetry and status show
  Stop stopped;
  uint8_t stopped_in;         // with stopped: the Pilot::Mode that ended (a fault in `cal auto` or `tune`)
  Fault fault;
  MotorCommand command;
};

class Pilot {
 public:
  enum class Mode : uint8_t { Idle = 0, Follow, AutoCal, Tune };

  // Applies a configuration; safe while running (gains change bumplessly).
  // Keeps references: cfg, cal and robot must outlive the pilot. Call again
  // after changing any.
  void configure(const Config& cfg, const Calibration& cal, const Robot& robot);
  // Follow: FOLLOW with fresh filters and controller (`go`); Tune: `tune`.
  void start(Mode m);
  // `cal auto`: samples into `samples`, writes verified levels into `levels`
  // and the turn timing and trim into `robot` (the objects configure() was
  // given, so the pilot follows with what it measured).
  void start_auto_cal(Calibrator* samples, Calibration* levels, Robot* robot);
  void stop();  // motors coast; sensors are still processed
  bool running() const { return mode_ != Mode::Idle; }
  Mode mode() const { return mode_; }

  // One tick; out is the caller's (not kept: the SRAM is short).
  void tick(const PilotInputs& in, PilotOutputs& out);
  RunState shown() const;       // what telemetry and status show now
  Range last_range() const { return last_range_; }

  const Config& config() const { return *cfg_; }
  const Calibration& calibration() const { return estimator_.calibration(); }
  const Robot& robot() const { return fsm_.robot(); }
  const ObstacleFsm& fsm() const { return fsm_; }
  const AutoCal& auto_cal() const { return proc_.cal; }
  const RelayTune& tune() const { return proc_.tune; }
  uint8_t obstacle_count() const { return debounce_.count(); }
  uint16_t speed_cm_s() const { return speed_cm_s_; }  // speed of sound at temp_c

 private:
  int16_t control(int16_t error_permille, bool reset, bool reacquired);
  void follow(PilotOutputs& out, uint8_t base_pwm, bool reset, bool reacquired);
  void run_auto_cal(const PilotInputs& in, PilotOutputs& out);
  void run_tune(PilotOutputs& out);
  void finish(PilotOutputs& out, Stop why);

  // Zero until configure(): a Pilot in .bss needs no start-up code.
  const Config* cfg_ = nullptr;
  uint16_t speed_cm_s_ = 0;
  MedianFilter<kMedianWindow> left_;
  MedianFilter<kMedianWindow> right_;
  LineEstimator estimator_;
  ObstacleDebounce debounce_;
  ObstacleFsm fsm_;
  Pid pid_;
  OnOff onoff_;
  SensorWatch watch_;
  // The procedures never run together: one store for either.
  union Procedure {
    AutoCal cal;
    RelayTune tune;
  } proc_{};
  Mode mode_ = Mode::Idle;
  Range last_range_{};  // NoEcho until the first ping
  bool was_following_ = false;  // the last tick drove with the line controller
  bool line_was_seen_ = false;  // the last tick's estimate saw the line
};

}  // namespace lm
