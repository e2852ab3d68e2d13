// What a robot file says: one LineMaster build as the twin models it, every
// key optional and defaulting to the nominal robot (sim/robots/nominal.json,
// docs/twin.md "Describe your robot"):
//
//   {"name": "my-robot", "wheel_track_cm": 14.0, "wheel_diameter_cm": 6.5,
//    "sensor_ahead_cm": 8.0, "sensor_spacing_cm": 3.0,
//    "motor_gain": {"left": 1.0, "right": 1.0}, "battery_v": 7.4,
//    "ir_white_mv": {"left": 680, "right": 720}, "ir_black_mv": 3900, ...}
//
// Per-sensor keys (ir_white_mv, ir_black_mv) and motor_gain take a number for
// both sides or {"left": .., "right": ..}. "description" and "note" are free
// text; any other key is an error, so a typo cannot pass silently. Errors are
// SimError and read like the track schema's:
//   robots/x.json: motor_gain.left: expected a number in (0, 5], got -1
//   robots/x.json: unknown key 'wheelbase_cm' (expected one of name, wheel_track_cm, ...)
//
//   using namespace lmsim::world;
//   RobotSpec r = load_robot_file("sim/robots/nominal.json");
//   r.motor_gain[0] = 0.85;                       // a weak left motor
//   validate(r, "mine");                          // throws on nonsense
//   WorldParams w;
//   apply(r, w);                                  // the world model of this robot
//   std::string again = robot_json_text(r);       // parse_robot_json(again, ..) == r
#pragma once
#include <array>
#include <string>
#include <vector>

namespace lmsim::world {

// The two keys of a per-side value (motor_gain, ir_white_mv, ...), left first.
inline constexpr const char* kSideName[2] = {"left", "right"};

struct WorldParams;

struct RobotSpec {
  std::string name = "nominal";
  std::string description, note;  // free text, kept on the round trip
  // chassis (cm)
  double wheel_track_cm = 14.0;      // wheel centre to wheel centre
  double wheel_diameter_cm = 6.5;
  double chassis_length_cm = 20.0;
  double chassis_width_cm = 15.0;
  double axle_from_front_cm = 14.0;  // front edge to the axle
  double sensor_ahead_cm = 8.0;      // IR pair ahead of the axle
  double sensor_spacing_cm = 3.0;
  double sonar_ahead_cm = 14.0;      // HC-SR04 ahead of the axle (nominal: on the front edge)
  double sonar_offset_cm = 0.0;      // + left of the centreline
  // drive
  std::array<double, 2> motor_gain{1.0, 1.0};  // left, right: wheel speed relative to the fit
  double battery_v = 7.4;
  double bridge_drop_v = 2.0;        // L298N
  double dead_band_v = 0.367;        // motor volts that do not turn the wheel
  double motor_lag_s = 0.08;         // first-order lag while driven
  // sensors
  std::array<double, 2> ir_white_mv{700, 700};    // left, right, over the white floor
  std::array<double, 2> ir_black_mv{3900, 3900};  // over the tape
  double ir_noise_mv = 10;
  double sonar_noise_cm = 0.3;

  bool operator==(const RobotSpec& o) const;
  bool operator!=(const RobotSpec& o) const { return !(*this == o); }
};

// Checks each value against what the model can run (wider than the realistic
// ranges of robot_envelope.h); throws SimError naming source and key.
void validate(const RobotSpec& r, const std::string& source);

// Sets the robot's geometry, motors and sensor levels in w (the spreads and
// the per-trial draw stay as they are: randomize() draws around these).
void apply(const RobotSpec& r, WorldParams& w);

// JSON in and out. parse_robot_json names the robot default_name when the
// text has no "name"; it throws only SimError.
RobotSpec parse_robot_json(const std::string& text, const std::string& source,
                           const std::string& default_name = "robot");
std::string robot_json_text(const RobotSpec& r);
// A file; its stem names the robot when it has no "name".
RobotSpec load_robot_file(const std::string& path);

// The keys a robot file may have, in the order robot_json_text writes them.
const std::vector<std::string>& robot_keys();

}  // namespace lmsim::world
