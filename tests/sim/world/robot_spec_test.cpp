// RobotSpec (robot_spec.h): what apply() sets in the world model, and that a
// robot file's levels survive the per-trial draw as the centre it draws around.
#include <gtest/gtest.h>

#include <random>

#include "sim/error.h"
#include "sim/world/robot_spec.h"
#include "sim/world/world_params.h"

namespace {

using namespace lmsim::world;

TEST(WorldRobotSpec, NominalSpecIsTheModelsDefaults) {
  WorldParams w, defaults;
  apply(RobotSpec{}, w);
  const RobotParams& p = w.robot;
  const RobotParams& d = defaults.robot;
  EXPECT_EQ(p.wheel_track_cm, d.wheel_track_cm);
  EXPECT_EQ(p.wheel_diameter_cm, d.wheel_diameter_cm);
  EXPECT_EQ(p.chassis_length_cm, d.chassis_length_cm);
  EXPECT_EQ(p.chassis_width_cm, d.chassis_width_cm);
  EXPECT_EQ(p.axle_from_front_cm, d.axle_from_front_cm);
  EXPECT_EQ(p.sensor_ahead_cm, d.sensor_ahead_cm);
  EXPECT_EQ(p.sensor_spacing_cm, d.sensor_spacing_cm);
  EXPECT_EQ(p.sonar_ahead_cm, d.sonar_ahead_cm);
  EXPECT_EQ(p.sonar_offset_cm, d.sonar_offset_cm);
  EXPECT_EQ(p.motor.supply_v, d.motor.supply_v);
  EXPECT_EQ(p.motor.bridge_drop_v, d.motor.bridge_drop_v);
  EXPECT_EQ(p.motor.static_friction_v, d.motor.static_friction_v);
  EXPECT_EQ(p.motor.tau_drive_s, d.motor.tau_drive_s);
  EXPECT_EQ(p.motor_gain, d.motor_gain);
  for (int s = 0; s < 2; ++s) {
    EXPECT_EQ(w.ir_sensor(s).white_mv, defaults.ir_sensor(s).white_mv);
    EXPECT_EQ(w.ir_sensor(s).black_mv, defaults.ir_sensor(s).black_mv);
  }
  EXPECT_EQ(w.ir.noise_sigma_mv, defaults.ir.noise_sigma_mv);
  EXPECT_EQ(w.sonar.noise_sigma_cm, defaults.sonar.noise_sigma_cm);
}

TEST(WorldRobotSpec, AppliesEachSidesLevelsAndGains) {
  RobotSpec r;
  r.motor_gain = {0.85, 1.1};
  r.ir_white_mv = {600, 800};
  r.ir_black_mv = {3400, 4200};
  r.battery_v = 8.4;
  r.sonar_ahead_cm = 12;
  WorldParams w;
  apply(r, w);
  EXPECT_EQ(w.robot.motor_gain[0], 0.85);
  EXPECT_EQ(w.robot.motor_gain[1], 1.1);
  EXPECT_EQ(w.robot.motor.supply_v, 8.4);
  EXPECT_EQ(w.robot.sonar_ahead_cm, 12);
  EXPECT_EQ(w.ir_sensor(0).white_mv, 600);
  EXPECT_EQ(w.ir_sensor(1).white_mv, 800);
  EXPECT_EQ(w.ir_sensor(0).black_mv, 3400);
  EXPECT_EQ(w.ir_sensor(1).black_mv, 4200);
}

TEST(WorldRobotSpec, RandomizeDrawsAroundTheRobotsOwnValues) {
  RobotSpec r;
  r.motor_gain = {0.8, 1.2};
  r.ir_white_mv = {500, 1000};
  WorldParams w;
  apply(r, w);
  std::mt19937 rng(3);
  w.randomize(rng);
  EXPECT_NEAR(w.robot.motor_gain[0], 0.8, 0.8 * w.motor_gain_spread);
  EXPECT_NEAR(w.robot.motor_gain[1], 1.2, 1.2 * w.motor_gain_spread);
  EXPECT_NEAR(w.ir_sensor(0).white_mv, 500, w.ir_white_spread_mv);
  EXPECT_NEAR(w.ir_sensor(1).white_mv, 1000, w.ir_white_spread_mv);
}

TEST(WorldRobotSpec, ValidateNamesSourceAndKey) {
  RobotSpec r;
  r.sensor_spacing_cm = 25;
  try {
    validate(r, "mine");
    FAIL() << "no error";
  } catch (const lmsim::SimError& e) {
    EXPECT_EQ(std::string(e.what()), "mine: sensor_spacing_cm: expected a number in (0, 20], got 25");
  }
  r = RobotSpec{};
  r.wheel_track_cm = NAN;
  EXPECT_THROW(validate(r, "mine"), lmsim::SimError);
  EXPECT_NO_THROW(validate(RobotSpec{}, "mine"));
}

}  // namespace
