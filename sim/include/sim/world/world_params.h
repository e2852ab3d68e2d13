// Every parameter of the world model in one place, with the per-trial
// variations experiments draw by seed: each IR sensor's white and black level
// and each motor's gain, uniform within +- the spreads below. randomize()
// always starts from the nominal values, so the same seed gives the same trial.
//
//   lmsim::world::WorldParams w;             // nominal robot, sensors, sonar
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
  RobotParams robot;  // robot.motor_gain is drawn by randomize()
  TcrtParams ir;      // nominal sensor; ir_sensor(side) adds the drawn offsets
  SonarParams sonar;

  // Per-trial spreads (uniform, +-).
  double ir_white_spread_mv = 60;
  double ir_black_spread_mv = 150;
  double motor_gain_spread = 0.03;

  // Drawn by randomize(); 0 = nominal.
  std::array<double, 2> ir_white_offset_mv{0, 0};
  std::array<double, 2> ir_black_offset_mv{0, 0};

  void randomize(std::mt19937& rng);
  TcrtParams ir_sensor(int side) const;  // 0 = left, 1 = right
};

}  // namespace lmsim::world
