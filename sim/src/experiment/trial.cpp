#include "sim/experiment/trial.h"

#include <algorithm>
#include <exception>
#include <limits>

#include "sim/experiment/trace_measures.h"
#include "sim/experiment/trial_json.h"
#include "sim/experiment/trial_variation.h"
#include "sim/world/robot_spec.h"
#include "sim/world/track.h"
#include "sim/world/track_spec.h"
#include "sim/world/world_params.h"

namespace lmsim::experiment {
namespace {

double seconds_in(const twin::TwinResult& r, lm::RunState s) {
  const auto it = r.state_time_s.find(s);
  return it == r.state_time_s.end() ? 0 : it->second;
}

void fill(const TrialSpec& spec, const twin::TwinResult& r, TrialRecord& out) {
  out.completed = r.completed;
  out.end_reason = r.end_reason;
  out.track_length_cm = r.track_length_cm;
  out.progress_cm = r.progress_cm;
  out.run_time_s = r.run_time_s;
  out.sim_time_s = r.sim_time_s;
  out.wall_time_s = r.wall_time_s;
  out.mean_speed_m_s = r.run_time_s > 0 ? r.progress_cm / 100.0 / r.run_time_s : 0;
  out.error_frames = r.tracking.n;
  out.error_mean_cm = r.tracking.mean;
  out.error_sd_cm = r.tracking.stddev;
  out.error_max_cm = r.tracking.max;
  out.error_rmse_cm = r.tracking.rmse_about_zero;
  out.follow_s = seconds_in(r, lm::RunState::Follow) + seconds_in(r, lm::RunState::Detect);
  out.line_lost_events = r.line_lost_events;
  out.collisions = r.collisions;
  out.resets = r.resets;
  out.mode_s = r.modes.s;
  out.avg_current_ma = r.avg_current_ma;
  for (const twin::ObstacleReport& o : r.obstacles) {
    out.obstacle_met = out.obstacle_met || o.met;
    out.obstacle_detected = out.obstacle_detected || o.detected;
    out.obstacle_avoided = out.obstacle_avoided || o.avoided;
  }

  const double go = r.sim_time_s - r.run_time_s;
  const world::Track track = world::Track::from_json_text(spec.track_json, "track_json");
  const FirmwareLog log = parse_firmware_log(r.serial);
  out.obstacle_mm = param_int(log, "obstacle_mm", 0);
  const double threshold_cm = out.obstacle_mm / 10.0;

  const std::vector<PingReading> all = pings(log, go, r.sim_time_s);
  const PingStats run = ping_stats(all, -1, threshold_cm);
  out.run_pings = run.pings;
  out.run_near_pings = run.near;

  if (spec.window_s > 0) {
    for (const twin::Sample& f : r.samples) {
      if (f.t_s < go) continue;
      out.truth_cm = sonar_truth_cm(f, track.obstacles());
      break;
    }
    out.window_pings = ping_stats(pings(log, go, go + spec.window_s), out.truth_cm, threshold_cm);
    if (out.window_pings.first_correct_t_s >= 0) out.window_pings.first_correct_t_s -= go;
    if (out.window_pings.first_near_t_s >= 0) out.window_pings.first_near_t_s -= go;
  }

  out.events = fsm_events(r.states, log, go);
  if (!track.obstacles().empty()) {
    const double cross = first_within_s(r.samples, track.obstacles(), threshold_cm, go);
    out.threshold_cross_s = cross >= 0 ? cross - go : -1;
    if (out.events.avoid_s >= 0) {
      const double to = out.events.reverse_s >= 0 ? out.events.reverse_s : out.events.avoid_s + 1.5;
      out.stop_gap_cm = min_gap_cm(r.samples, track.obstacles(), go + out.events.avoid_s, go + to);
    }
  }
  if (spec.straight_from_cm >= 0) out.straight_speed_m_s = stretch_speed_m_s(r.samples, spec.straight_from_cm,
                                                                             spec.straight_to_cm);
  if (spec.rmse_window_s > 0) out.window_rmse_cm = window_rmse_cm(r.samples, go, go + spec.rmse_window_s);
  if (spec.oscillation_skip_s >= 0) {
    std::vector<double> t, e;
    for (const twin::Sample& f : r.samples) {
      if (f.t_s < go + spec.oscillation_skip_s || !lm::is_following(f.state)) continue;
      t.push_back(f.t_s);
      e.push_back(f.lateral_cm);
    }
    OscillationCriteria c;
    c.max_trend = std::numeric_limits<double>::infinity();  // bounded: the robot stayed on the line or it did not
    out.oscillation = analyze_oscillation(t, e, c);
  }
  if (spec.trace_every_s > 0) {
    out.params = log.params;
    out.trace = decimate(r.samples, spec.trace_every_s);
    for (twin::Sample& f : out.trace) f.t_s -= go;
  }
}

}  // namespace

std::string spec_key(const TrialSpec& s) { return spec_to_json(s).dump(); }

TrialRecord measure(const TrialSpec& s, const twin::TwinResult& r) {
  TrialRecord out;
  fill(s, r, out);
  return out;
}

twin::TwinOptions twin_options(const TrialSpec& s) {
  twin::TwinOptions o;
  o.elf = s.elf;
  o.track_json = s.track_json;
  if (!s.robot_json.empty()) o.robot = world::parse_robot_json(s.robot_json, "robot_json");
  o.config = s.config;
  o.base_pwm = s.base_pwm;
  o.controller = s.controller;
  o.extra_commands = s.commands;
  o.seed = s.seed;
  o.randomize = s.randomize;
  o.start_lateral_cm = s.start_lateral_cm;
  o.start_heading_deg = s.start_heading_deg;
  o.max_time_s = s.max_time_s;
  o.keep_trace = true;
  const TrialVariation v = s.randomize ? draw_variation(s.seed) : TrialVariation{};
  o.ambient_mv = v.ambient_mv;
  const bool held = s.held;
  // A held robot cannot spin over a line: it is calibrated by hand, over white then black.
  if (held) o.procedure = twin::Procedure::Manual;
  o.tweak_world = [v, held](world::WorldParams& w) {
    apply(v, w);
    if (held) w.robot.motor.speed_constant_rpm_per_v = 0;  // the wheels turn nothing
  };
  return o;
}

std::string calibration_key(const TrialSpec& s) {
  // What calibrate_robot() reads (twin.h); everything else set to its default.
  TrialSpec k;
  k.elf = s.elf;
  k.config = s.config;
  k.robot_json = s.robot_json;
  k.seed = s.seed;
  k.randomize = s.randomize;
  k.held = s.held;  // calibrated by hand, wheels blocked
  // The mat is taped like the track.
  k.track_json = world::format_number(world::Track::from_json_text(s.track_json, "track_json").line_width_cm());
  return spec_key(k);
}

twin::Calibrated calibrate_trial(const TrialSpec& s) { return twin::calibrate_robot(twin_options(s)); }

TrialRecord run_trial(const TrialSpec& s, const twin::Calibrated* calibrated) {
  TrialRecord out;
  try {
    twin::TwinOptions o = twin_options(s);
    o.eeprom = calibrated ? calibrated->eeprom : twin::calibrate_robot(o).eeprom;
    out = measure(s, twin::run_twin(o));
  } catch (const std::exception& e) {
    out.ok = false;
    out.error = e.what();
  }
  return out;
}

}  // namespace lmsim::experiment
