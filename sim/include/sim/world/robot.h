// The robot seen from above: a differential drive with two MotorModels, the
// chassis rectangle, and where its sensors sit. The pose is the midpoint of
// the drive axle; heading 0 = +x, counter-clockwise positive.
//
//           front (sonar at the centre, facing forward: sonar_ahead_cm)
//      +-----------+   ^ heading
//      |   L . R   |   |  IR pair: sensor_ahead_cm ahead of the axle,
//      |           |   |  sensor_spacing_cm apart (L = left, side 0)
//      |  (caster) |
//   [W]|-----+-----|[W]   axle: axle_from_front_cm behind the front edge,
//      +-----------+      wheel centres wheel_track_cm apart
//
//   using namespace lmsim::world;
//   Robot robot;                                        // RobotParams defaults
//   robot.set_pose(track.start());
//   robot.set_obstacles(&track.obstacles());
//   robot.step(0.001, lmsim::WheelCommand{150, 150, false, false}, rng);
//   Vec2 left_ir = robot.ir_sensor_position(0);
#pragma once
#include <array>
#include <random>
#include <vector>

#include "sim/wheel_command.h"
#include "sim/world/geometry.h"
#include "sim/world/motor_model.h"
#include "sim/world/obstacle.h"

namespace lmsim::world {

struct RobotParams {
  double wheel_diameter_cm = 6.5;   // paper: 65 mm wheels
  double wheel_track_cm = 14.0;     // wheel centre to centre; tyres tucked under the 15 cm plate
  double chassis_length_cm = 20.0;  // paper: 15 x 20 cm acrylic
  double chassis_width_cm = 15.0;
  double axle_from_front_cm = 14.0;  // axle 6 cm from the rear edge, caster at the front
  double sensor_ahead_cm = 8.0;      // IR pair ahead of the axle (must be > 0 to steer stably)
  double sensor_spacing_cm = 3.0;    // paper: 3 cm apart, centred
  double sonar_ahead_cm = 14.0;      // HC-SR04 ahead of the axle: on the front edge
  double sonar_offset_cm = 0.0;      // + left of the centreline
  MotorParams motor;                 // nominal motor (both sides)
  std::array<double, 2> motor_gain{1.0, 1.0};  // per-trial spread, left and right
};

class Robot {
 public:
  explicit Robot(const RobotParams& p = {});

  const RobotParams& params() const { return p_; }
  Pose pose() const { return pose_; }
  void set_pose(Pose p) { pose_ = p; }
  // Pose and wheels at rest, contact cleared.
  void reset(Pose p);

  // Advance dt: motors first, then the pose along the arc of the step's mean
  // wheel speeds (exact for constant speeds). A step that would make the
  // chassis overlap an obstacle leaves the pose unchanged; the wheels keep
  // their speed (they spin against the box).
  void step(double dt_s, const WheelCommand& cmd, std::mt19937& rng);

  double speed_m_s() const;                 // centre (axle midpoint) speed
  double yaw_rate_rad_s() const;            // + counter-clockwise
  double wheel_speed_m_s(int side) const;   // ground speed, 0 = left, 1 = right
  const MotorModel& motor(int side) const { return motors_[side == 0 ? 0 : 1]; }

  Vec2 ir_sensor_position(int side) const;  // 0 = left, 1 = right
  Pose sonar_pose() const;                  // sonar_ahead_cm ahead (front centre), facing forward
  Quad footprint() const { return footprint_at(pose_); }
  Quad footprint_at(Pose p) const;          // chassis rectangle, counter-clockwise

  // Obstacles to collide with (not owned; nullptr = none).
  void set_obstacles(const std::vector<Obstacle>* obstacles) { obstacles_ = obstacles; }
  bool touching() const { return touching_; }     // the last step was blocked
  // Contacts: a blocked step counts as a new one after the robot has moved
  // kNewContactCm freely since the last blocked step (not when it only creeps
  // back into the box it is pushing against).
  int collisions() const { return collisions_; }
  long blocked_steps() const { return blocked_steps_; }
  static constexpr double kNewContactCm = 1.0;

 private:
  bool hits_obstacle(Pose p) const;

  RobotParams p_;
  std::array<MotorModel, 2> motors_;
  Pose pose_;
  const std::vector<Obstacle>* obstacles_ = nullptr;
  bool touching_ = false;
  int collisions_ = 0;
  long blocked_steps_ = 0;
  double free_travel_cm_ = kNewContactCm;  // path since the last blocked step
};

}  // namespace lmsim::world
