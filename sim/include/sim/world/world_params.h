// Every parameter of the world model in one place, with the per-trial
// variations experiments draw by seed: each IR sensor's white and black level
// and each motor's gain, uniform within +- the spreads below. randomize()
// always starts from the robot's own values (the nominal robot, or what
// robot_spec.h's apply() set from a robot file), so the same seed gives the
// same trial.
//
//   lmsim::world::WorldParams w;             // nominal robot, sensors, sonar
//   lmsim::world::apply(load_robot_file("sim/robots/mine.json"), w);  // or a robot of your own
//   std::mt19937 rng(seed);
//   w.randomize(rng);                        // this trial's sensor and motor spread
//   lmsim::world::Robot robot(w.robot);
//   lmsim::world::Tcrt5000 left(w.ir_sensor(0)), right(w.ir_sensor(1));
//   lmsim::world::SonarModel sonar(w.sonar);
#pragma once
#include <array>
#include <random>

#include "sim/world/robot.h"
#include "sim/world/sonar_model.h"
#include "sim/world/tcrt5000.h"

namespace lmsim::world {

struct WorldParams {
  RobotParams robot;  // robot.motor_gain is drawn by randomize() around motor_gain_nominal
  TcrtParams ir;      // both sensors' mean; ir_sensor(side) adds that side's offsets
  SonarParams sonar;

  // The robot's own values around which randomize() draws (a robot file's).
  std::array<double, 2> motor_gain_nominal{1.0, 1.0};
  std::array<double, 2> ir_white_side_mv{0, 0};  // each sensor's level minus ir.white_mv
  std::array<double, 2> ir_black_side_mv{0, 0};

  // Per-trial spreads (uniform, +-; the motors' relative to their nominal gain).
  double ir_white_spread_mv = 60;
  double ir_black_spread_mv = 150;
  double motor_gain_spread = 0.03;

  // Drawn by randomize(); 0 = the robot's own level.
  std::array<double, 2> ir_white_offset_mv{0, 0};
  std::array<double, 2> ir_black_offset_mv{0, 0};

  void randomize(std::mt19937& rng);
  TcrtParams ir_sensor(int side) const;  // 0 = left, 1 = right
};

}  // namespace lmsim::world
