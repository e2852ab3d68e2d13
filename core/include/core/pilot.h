// One control tick of the robot, from raw readings to a motor command: the
// whole of the core in the order the firmware runs it.
//
//   ADC burst -> 5-sample median per channel -> line estimate
//   fresh echoes -> distance -> obstacle debounce
//   supervisor (ObstacleFsm) -> line controller (PID or on-off) when following
//   -> motor command
//
//   lm::Pilot pilot;
//   pilot.configure(lm::tuned_config(), calibration);
//   pilot.start();                          // FOLLOW
//   lm::PilotInputs in{left, right, 5, echoes, n_echoes};
//   lm::PilotOutputs out = pilot.tick(in);  // out.command -> motors
#pragma once
#include <stdint.h>

#include "core/calibration.h"
#include "core/config.h"
#include "core/line_estimator.h"
#include "core/median_filter.h"
#include "core/motor_command.h"
#include "core/obstacle_fsm.h"
#include "core/onoff.h"
#include "core/pid.h"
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

struct PilotOutputs {
  uint16_t left_filtered;
  uint16_t right_filtered;
  bool range_fresh;           // an echo arrived this tick; range is the latest
  Range range;
  LineReading line;
  int16_t u_pwm;              // controller output (0 when not following)
  State state;
  bool running;
  bool gave_up;               // SEARCH timed out; the pilot has stopped itself
  MotorCommand command;
};

class Pilot {
 public:
  // Applies a configuration; safe while running (gains change bumplessly).
  // Keeps references: cfg and cal must outlive the pilot. Call again after
  // changing either.
  void configure(const Config& cfg, const Calibration& cal);
  void start();  // enter FOLLOW with fresh filters and controller
  void stop();   // motors coast; sensors are still processed
  bool running() const { return running_; }

  // The outputs stay valid until the next tick (kept in the pilot, not copied).
  const PilotOutputs& tick(const PilotInputs& in);
  const PilotOutputs& outputs() const { return out_; }

  const Config& config() const { return *cfg_; }
  const Calibration& calibration() const { return *cal_; }
  const ObstacleFsm& fsm() const { return fsm_; }
  uint8_t obstacle_streak() const { return debounce_.streak(); }
  uint16_t speed_cm_s() const { return speed_cm_s_; }  // speed of sound at temp_c

 private:
  int16_t control(int16_t error_permille, bool reset, bool reacquired);

  // Zero until configure(): a Pilot in .bss needs no start-up code.
  const Config* cfg_ = nullptr;
  const Calibration* cal_ = nullptr;
  uint16_t speed_cm_s_ = 0;
  MedianFilter<kMedianWindow> left_;
  MedianFilter<kMedianWindow> right_;
  LineEstimator estimator_;
  ObstacleDebounce debounce_;
  ObstacleFsm fsm_;
  Pid pid_;
  OnOff onoff_;
  bool running_ = false;
  Range last_range_{};  // NoEcho until the first ping
  bool was_following_ = false;  // the last tick drove with the line controller
  bool line_was_seen_ = false;  // the last tick's estimate saw the line
  PilotOutputs out_{};
};

}  // namespace lm
