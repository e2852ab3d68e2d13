// One trial of an experiment: what to run (TrialSpec) and what it measured
// (TrialRecord, the compact summary a worker process sends back). run_trial()
// runs the firmware on the twin and takes every measurement the experiments
// use; both structs go to and from JSON (trial_json.h) to cross a pipe.
//
//   lmsim::experiment::TrialSpec s;
//   s.elf = "build/avr/bin/linemaster.elf";
//   s.track_json = lmsim::experiment::course_track_json();
//   s.seed = 1000;                                   // same seed, same trial
//   lmsim::experiment::TrialRecord r = lmsim::experiment::run_trial(s);   // calibrates, then runs
//   r.completed, r.error_mean_cm, r.events.avoid_s ...
#pragma once
#include <stdint.h>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "sim/experiment/firmware_log.h"
#include "sim/experiment/oscillation.h"
#include "sim/twin/power.h"
#include "sim/twin/twin.h"

namespace lmsim::experiment {

struct TrialSpec {
  std::string elf;
  std::string config = "tuned";       // preset or JSON file (twin/run_config.h)
  std::string controller;             // "" = the configuration's, "pid", "onoff"
  std::vector<std::string> commands;  // more serial commands before go (e.g. "set kp 8")
  std::string track_json;             // tracks.h
  std::string robot_json;             // "" = the nominal robot; else a robot file's text (robot_spec.h)
  int base_pwm = 150;
  uint32_t seed = 1;
  bool randomize = true;              // the twin's per-trial draw and draw_variation()
  double start_lateral_cm = 0;        // + left of the line, before the random offset
  double start_heading_deg = 0;
  bool held = false;                  // wheels blocked: a robot on a stand (sonar bench)
  double max_time_s = 0;              // 0: the twin's automatic limit
  double window_s = 0;                // > 0: sonar readings within this long after go
  double straight_from_cm = -1;       // >= 0: speed over [from, to] along the line
  double straight_to_cm = -1;
  double rmse_window_s = 0;           // > 0: RMS lateral error over this long after go
  double oscillation_skip_s = -1;     // >= 0: analyse the lateral error after this long
  double trace_every_s = 0;           // > 0: keep camera frames this far apart (pictures)
};

// Two specs with the same key are the same trial (the key is the spec's JSON).
std::string spec_key(const TrialSpec& s);

struct TrialRecord {
  bool ok = true;                // false: the trial could not run (error says why)
  std::string error;
  bool completed = false;
  std::string end_reason;
  double track_length_cm = 0, progress_cm = 0;
  double run_time_s = 0, sim_time_s = 0, wall_time_s = 0;
  double mean_speed_m_s = 0;       // progress / run time
  double straight_speed_m_s = -1;  // over the spec's stretch; -1 not covered
  // |lateral error| of the chassis centre at 240 Hz while FOLLOW/DETECT
  size_t error_frames = 0;
  double error_mean_cm = 0, error_sd_cm = 0, error_max_cm = 0, error_rmse_cm = 0;
  double window_rmse_cm = 0;
  double follow_s = 0;             // time in FOLLOW + DETECT
  int line_lost_events = 0, collisions = 0, resets = 0;
  std::array<double, twin::kModes> mode_s{};
  double avg_current_ma = 0;
  // sonar
  int obstacle_mm = 0;             // the firmware's threshold (from its parameter dump)
  double truth_cm = -1;            // true sonar distance at go (held robot)
  PingStats window_pings;          // pings within window_s after go, against truth_cm
  int run_pings = 0, run_near_pings = 0;  // the whole run: near readings (false positives on a clear track)
  // state machine
  FsmEvents events;                // s after go
  double threshold_cross_s = -1;   // the sonar truly came within obstacle_mm of the box
  double stop_gap_cm = -1;         // closest chassis-to-box gap from AVOID entry to the reverse phase
  bool obstacle_met = false, obstacle_detected = false, obstacle_avoided = false;
  Oscillation oscillation;
  std::vector<twin::Sample> trace;  // t_s after go
  std::map<std::string, std::string> params;  // the firmware's parameter dump (traced trials only)
};

// The README's procedure, once per robot: every trial of the same robot (seed,
// robot, configuration, tape width) shares one calibration, saved to EEPROM,
// and boots with it, as a user calibrates once and then runs. Trials with the
// same calibration_key() calibrate identically; calibrate_trial() does it.
std::string calibration_key(const TrialSpec& s);
twin::Calibrated calibrate_trial(const TrialSpec& s);  // throws SimError

// Never throws: a failure is ok = false. Without `calibrated` it calibrates
// first (the same robot as with it: the result does not depend on which).
TrialRecord run_trial(const TrialSpec& s, const twin::Calibrated* calibrated = nullptr);
// The twin's options for a spec, and the measurements from its result (what run_trial does).
twin::TwinOptions twin_options(const TrialSpec& s);
TrialRecord measure(const TrialSpec& s, const twin::TwinResult& r);

}  // namespace lmsim::experiment
