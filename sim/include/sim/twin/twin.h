// The digital twin: the real firmware ELF drives the world model of a robot
// (robot_spec.h: the nominal one or a robot file's) in closed loop. Every millisecond of simulated time (a cycle timer, so physics and MCU
// share one clock) the L298N outputs move the robot, and the IR sensors' new
// millivolts go to the ADC; each ping asks the sonar model. The firmware is
// configured over serial exactly as a user would (preset, `set`s, then the
// README's procedure: the robot on a straight calibration mat, `cal auto`,
// wait for its answer, then at the start of the track; or the paper's: robot
// on white, `cal white`, on black, `cal black`), streams telemetry, `go`, and
// runs until it finishes the track, gives up, or the time runs out. A 240 Hz "camera" (as in the paper) samples the lateral
// error of the chassis centre against the part of the line being followed.
//
//   lmsim::twin::TwinOptions o;
//   o.elf = "build/avr/bin/linemaster.elf";
//   o.track = "paper";
//   lmsim::twin::TwinResult r = lmsim::twin::run_twin(o);
//   r.completed, r.tracking.mean, r.state_time_s[lm::RunState::Avoid] ...
//   o.eeprom = lmsim::twin::calibrate_robot(o).eeprom;   // calibrate once, then
//   for (int pwm : {100, 200}) { o.base_pwm = pwm; run_twin(o); }   // run it as often as you like
#pragma once
#include <stdint.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "contract/states.h"
#include "sim/parts/hcsr04.h"
#include "sim/parts/uart_link.h"
#include "sim/wheel_command.h"
#include "sim/stats.h"
#include "sim/twin/power.h"
#include "sim/world/robot_spec.h"

namespace lmsim {
class Board;
}
namespace lmsim::world {
struct WorldParams;
class Track;
class Robot;
}

namespace lmsim::twin {

// How the robot is prepared before `go`.
enum class Procedure {
  FromConfig,  // what the configuration says (run_config.h): Auto for tuned, Manual for paper
  Auto,    // README: on a straight line (the mat, kMatCm long), `cal auto`; then at the start
  Manual,  // the paper's: over white `cal white`, over black `cal black`
  None,    // the firmware's defaults (or what --set gave it)
};
constexpr double kMatCm = 300;        // the calibration mat: a straight line this long...
constexpr double kMatStartCm = 100;   // ...with the robot put down on it this far along

// Failure injection (lmsim faults, sim/include/sim/faults/): what the world is
// about to apply in one 1 ms physics step, which a hook may change.
struct WorldStep {
  double t_s = 0;
  bool started = false;           // `go` was sent
  lm::RunState state{};           // as the telemetry last reported it
  double x_cm = 0, y_cm = 0, heading_rad = 0;  // the chassis
  double line_distance_cm = 0;    // chassis centre to the line (the last camera frame)
  double line_heading_rad = 0;    // the line's direction there
  int collisions = 0;             // touches of an obstacle so far
  uint16_t ir_mv[2] = {0, 0};     // left, right: about to go to the ADC
  double ir_white_mv[2] = {0, 0}, ir_black_mv[2] = {0, 0};  // the sensors' nominal levels
  bool end = false;               // set by the hook: the run ends here
};
struct FaultHooks {
  std::function<void(Board&, WorldStep&)> step;    // every physics step, after the robot moved
  std::function<void(WheelCommand&)> drive;        // every physics step: the bridge's output, before it moves the robot
  std::function<void(Hcsr04::Response&)> ping;     // every ping's answer
  std::function<void(Board&)> end;                 // after the run, the board still live
};

struct TwinOptions {
  std::string elf;
  std::string track = "paper";   // built-in name or JSON file
  std::string track_json;        // if set: the track itself, as JSON text (overrides track)
  world::RobotSpec robot;        // the robot (default nominal; world::load_robot_file for --robot)
  std::string config = "tuned";  // preset or JSON file (run_config.h)
  int base_pwm = -1;             // > 0: `set base_pwm`
  std::string controller;        // "pid" / "onoff": `set controller`
  std::vector<std::string> extra_commands;  // more serial commands before `go`
  uint32_t seed = 1;
  bool randomize = false;        // draw sensor levels, motor spread, start pose from the seed
  double start_lateral_cm = 0;   // start pose displaced left (+) of the line
  double start_heading_deg = 0;  // and turned (+ = left)
  double ambient_mv = 0;         // IR ambient offset (sunlight)
  double max_time_s = 0;         // 0: 3 x the track (each lap) at the nominal speed, + 30 s
  int laps = 1;                  // > 1: laps of a closed track (Track::closed); ends after them or at max_time_s
  bool status_at_end = false;    // ask `status` when the run ends (TwinResult::final_status)
  Procedure procedure = Procedure::FromConfig;
  // Non-empty: the robot was calibrated before (calibrate_robot()) and these
  // are its EEPROM contents. It boots with them, as a user's robot does after
  // `save`, and skips the procedure and the configuration's commands (the
  // saved record has them); base_pwm, controller and extra_commands follow.
  std::vector<uint8_t> eeprom;
  double camera_hz = 240;
  bool keep_trace = true;        // samples and serial lines for pictures/CSV
  // Called after the per-trial draw, before the robot is built: change any
  // model parameter (sonar dropout rate, sensor noise, motor lag...).
  std::function<void(world::WorldParams&)> tweak_world;
  std::function<void(double progress_fraction, double sim_time_s)> on_progress;  // about once per simulated second
  // Set (hooks.step): resets and the firmware's stops no longer end the run;
  // the hook does (WorldStep::end), or the track's end, the time limit, 30 s stuck.
  FaultHooks hooks;
};

struct Sample {  // one camera frame
  double t_s, x_cm, y_cm, heading_rad, s_cm, lateral_cm;
  lm::RunState state;  // Idle before the firmware first left IDLE after `go`
};

struct StateChange {
  double t_s;
  lm::RunState state;  // as the telemetry reported it
};

struct ObstacleReport {
  double at_cm = 0;
  bool met = false;       // the robot came within 30 cm (true sonar distance) of it
  bool detected = false;  // DETECT or AVOID while it was within 40 cm
  bool avoided = false;   // got past it without touching it and was following the line again
  double met_t_s = -1, detect_t_s = -1, avoid_t_s = -1, passed_t_s = -1;
};

struct LapReport {
  double time_s = 0;               // start line to start line
  double mean_cm = 0, max_cm = 0;  // |lateral| while FOLLOW/DETECT in it
};

struct TwinResult {
  std::string track, config, end_reason;  // completed / timeout / gave up / watchdog reset / stuck
  bool completed = false;
  double track_length_cm = 0, progress_cm = 0;
  double sim_time_s = 0, wall_time_s = 0, realtime_factor = 0;
  double run_time_s = 0;               // from `go` to the end
  double mean_speed_m_s = 0;           // progress / run_time_s (0 if it never reached FOLLOW/DETECT)
  stats::Summary tracking;             // |lateral| in cm while FOLLOW/DETECT, 240 Hz
  double tracking_signed_mean_cm = 0;
  std::map<lm::RunState, double> state_time_s;  // since `go`; the five FSM states always present
  std::vector<ObstacleReport> obstacles;
  int line_lost_events = 0;            // entries into SEARCH
  int collisions = 0;
  int resets = 0;
  ModeTimes modes;
  double avg_current_ma = 0, battery_runtime_h = 0;
  std::vector<StateChange> states;     // every state change, from telemetry
  std::vector<Sample> samples;         // camera frames (keep_trace)
  std::vector<SerialLine> serial;      // everything the firmware printed (keep_trace)
  uint64_t telemetry_rows = 0;
  std::vector<std::string> procedure_replies;  // the firmware's answers to the procedure's commands
  std::vector<LapReport> laps;         // every lap driven on a closed track (laps > 1)
  std::string final_status;            // status_at_end: the reply ("" if none came)
};

// Throws SimError for bad tracks, configurations or firmware that will not boot.
TwinResult run_twin(const TwinOptions& opt);

// A robot calibrated once and saved: boot, the configuration's commands, the
// procedure (auto: on the calibration mat, with the track's tape), `save`.
// Deterministic in the options it reads: elf, config, robot, seed, randomize,
// ambient_mv, tweak_world, procedure and the track's line width (not the
// start pose, extra_commands, base_pwm or controller).
struct Calibrated {
  std::vector<uint8_t> eeprom;                 // 1024 bytes
  std::vector<std::string> procedure_replies;  // the procedure's answers, then save's
  double sim_time_s = 0, wall_time_s = 0;
};
Calibrated calibrate_robot(const TwinOptions& opt);

// The twin as a live robot for a person at a screen (lmsim dashboard): built
// and prepared as run_twin does it (boot, the configuration's commands and
// procedure, or the saved opt.eeprom), then standing at the start of the
// track, its firmware waiting for commands. The caller runs it in slices and
// types into board().uart; nothing is sent on its own (no `go`). The robot
// can be picked up and put back at the start. Not thread-safe: one thread
// runs, reads and commands it.
//
//   lmsim::twin::LiveTwin t(o);            // ~1 s: boots and calibrates
//   t.board().uart.send("go");
//   t.run_ms(20);  t.robot().pose() ...
class LiveTwin {
 public:
  explicit LiveTwin(const TwinOptions& opt);  // throws SimError as run_twin does
  ~LiveTwin();
  LiveTwin(const LiveTwin&) = delete;
  LiveTwin& operator=(const LiveTwin&) = delete;

  void run_ms(double ms);
  Board& board();
  const world::Robot& robot() const;
  const world::Track& track() const;
  double time_s() const;  // simulated, since power-up
  void place_at_start();  // lifted and put down at the start, as on the first run

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lmsim::twin
