// RobotSpec: the checks, and what it sets in the world model (robot_spec.h).
// JSON in and out is robot_json.cpp.
#include "sim/world/robot_spec.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "sim/error.h"
#include "sim/world/track_spec.h"
#include "sim/world/world_params.h"

namespace lmsim::world {
namespace {


// A closed or open end of a range, for the message: "(0, 50]".
struct Range {
  double lo, hi;
  bool lo_open, hi_open;
  bool holds(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const {
    return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + (hi_open ? ")" : "]");
  }
};

constexpr Range positive(double hi) { return {0, hi, true, false}; }
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }

void check(const std::string& source, const std::string& key, double v, Range r) {
  if (!r.holds(v)) throw SimError(source + ": " + key + ": expected a number in " + r.text() + ", got " + format_number(v));
}

}  // namespace

bool RobotSpec::operator==(const RobotSpec& o) const {
  return name == o.name && description == o.description && note == o.note && wheel_track_cm == o.wheel_track_cm &&
         wheel_diameter_cm == o.wheel_diameter_cm && chassis_length_cm == o.chassis_length_cm &&
         chassis_width_cm == o.chassis_width_cm && axle_from_front_cm == o.axle_from_front_cm &&
         sensor_ahead_cm == o.sensor_ahead_cm && sensor_spacing_cm == o.sensor_spacing_cm &&
         sonar_ahead_cm == o.sonar_ahead_cm && sonar_offset_cm == o.sonar_offset_cm && motor_gain == o.motor_gain &&
         battery_v == o.battery_v && bridge_drop_v == o.bridge_drop_v && dead_band_v == o.dead_band_v &&
         motor_lag_s == o.motor_lag_s && ir_white_mv == o.ir_white_mv && ir_black_mv == o.ir_black_mv &&
         ir_noise_mv == o.ir_noise_mv && sonar_noise_cm == o.sonar_noise_cm;
}

void validate(const RobotSpec& r, const std::string& source) {
  check(source, "wheel_track_cm", r.wheel_track_cm, positive(50));
  check(source, "wheel_diameter_cm", r.wheel_diameter_cm, positive(30));
  check(source, "chassis_length_cm", r.chassis_length_cm, positive(100));
  check(source, "chassis_width_cm", r.chassis_width_cm, positive(100));
  check(source, "axle_from_front_cm", r.axle_from_front_cm, closed(0, r.chassis_length_cm));
  check(source, "sensor_ahead_cm", r.sensor_ahead_cm, positive(50));
  check(source, "sensor_spacing_cm", r.sensor_spacing_cm, positive(20));
  check(source, "sonar_ahead_cm", r.sonar_ahead_cm, closed(0, 50));
  check(source, "sonar_offset_cm", r.sonar_offset_cm, closed(-25, 25));
  for (int s = 0; s < 2; ++s) check(source, std::string("motor_gain.") + kSideName[s], r.motor_gain[s], positive(5));
  check(source, "bridge_drop_v", r.bridge_drop_v, closed(0, 10));
  check(source, "dead_band_v", r.dead_band_v, closed(0, 10));
  check(source, "battery_v", r.battery_v, positive(30));
  if (!(r.battery_v > r.bridge_drop_v + r.dead_band_v))
    throw SimError(source + ": battery_v: " + format_number(r.battery_v) +
                   " V leaves the motors nothing: expected more than bridge_drop_v + dead_band_v (" +
                   format_number(r.bridge_drop_v + r.dead_band_v) + " V)");
  check(source, "motor_lag_s", r.motor_lag_s, positive(2));
  for (int s = 0; s < 2; ++s) {
    check(source, std::string("ir_white_mv.") + kSideName[s], r.ir_white_mv[s], closed(0, 5000));
    check(source, std::string("ir_black_mv.") + kSideName[s], r.ir_black_mv[s], closed(0, 5000));
    // The paper's polarity: the output is higher over the tape (S = 1 when V > V_th).
    if (!(r.ir_black_mv[s] > r.ir_white_mv[s]))
      throw SimError(source + ": ir_black_mv." + kSideName[s] + ": expected a number above ir_white_mv." + kSideName[s] +
                     " (" + format_number(r.ir_white_mv[s]) + "; black tape reads higher), got " +
                     format_number(r.ir_black_mv[s]));
  }
  check(source, "ir_noise_mv", r.ir_noise_mv, closed(0, 500));
  check(source, "sonar_noise_cm", r.sonar_noise_cm, closed(0, 50));
}

void apply(const RobotSpec& r, WorldParams& w) {
  RobotParams& p = w.robot;
  p.wheel_track_cm = r.wheel_track_cm;
  p.wheel_diameter_cm = r.wheel_diameter_cm;
  p.chassis_length_cm = r.chassis_length_cm;
  p.chassis_width_cm = r.chassis_width_cm;
  p.axle_from_front_cm = r.axle_from_front_cm;
  p.sensor_ahead_cm = r.sensor_ahead_cm;
  p.sensor_spacing_cm = r.sensor_spacing_cm;
  p.sonar_ahead_cm = r.sonar_ahead_cm;
  p.sonar_offset_cm = r.sonar_offset_cm;
  p.motor.supply_v = r.battery_v;
  p.motor.bridge_drop_v = r.bridge_drop_v;
  p.motor.static_friction_v = r.dead_band_v;
  p.motor.tau_drive_s = r.motor_lag_s;
  w.motor_gain_nominal = r.motor_gain;
  p.motor_gain = r.motor_gain;
  // Both sensors' mean level in `ir`, each one's difference from it per side.
  w.ir.white_mv = (r.ir_white_mv[0] + r.ir_white_mv[1]) / 2;
  w.ir.black_mv = (r.ir_black_mv[0] + r.ir_black_mv[1]) / 2;
  for (int s = 0; s < 2; ++s) {
    w.ir_white_side_mv[s] = r.ir_white_mv[s] - w.ir.white_mv;
    w.ir_black_side_mv[s] = r.ir_black_mv[s] - w.ir.black_mv;
  }
  w.ir.noise_sigma_mv = r.ir_noise_mv;
  w.sonar.noise_sigma_cm = r.sonar_noise_cm;
}

RobotSpec load_robot_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw SimError(path + ": cannot read the robot file");
  std::stringstream ss;
  ss << f.rdbuf();
  std::string stem = path.substr(path.find_last_of('/') + 1);
  if (stem.size() > 5 && stem.compare(stem.size() - 5, 5, ".json") == 0) stem.resize(stem.size() - 5);
  return parse_robot_json(ss.str(), path, stem);
}

}  // namespace lmsim::world
