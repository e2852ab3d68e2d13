#include "sim/world/world_params.h"

#include <gtest/gtest.h>

namespace {

using namespace lmsim::world;

TEST(WorldParams, NominalUntilRandomized) {
  const WorldParams w;
  for (int side = 0; side < 2; ++side) {
    EXPECT_EQ(w.ir_sensor(side).white_mv, 700);
    EXPECT_EQ(w.ir_sensor(side).black_mv, 3900);
    EXPECT_EQ(w.robot.motor_gain[side], 1.0);
  }
}

TEST(WorldParams, RandomizeDrawsWithinTheSpreadsFromNominal) {
  WorldParams w;
  std::mt19937 rng(1);
  double max_white = 0, max_black = 0, max_gain = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    w.randomize(rng);  // repeated draws do not accumulate
    for (int side = 0; side < 2; ++side) {
      max_white = std::max(max_white, std::fabs(w.ir_sensor(side).white_mv - 700));
      max_black = std::max(max_black, std::fabs(w.ir_sensor(side).black_mv - 3900));
      max_gain = std::max(max_gain, std::fabs(w.robot.motor_gain[side] - 1));
    }
  }
  EXPECT_LE(max_white, 60);
  EXPECT_GT(max_white, 55);
  EXPECT_LE(max_black, 150);
  EXPECT_GT(max_black, 140);
  EXPECT_LE(max_gain, 0.03);
  EXPECT_GT(max_gain, 0.028);
}

TEST(WorldParams, SameSeedSameTrial) {
  WorldParams a, b, c;
  std::mt19937 ra(11), rb(11), rc(12);
  a.randomize(ra);
  b.randomize(rb);
  c.randomize(rc);
  EXPECT_EQ(a.ir_white_offset_mv, b.ir_white_offset_mv);
  EXPECT_EQ(a.robot.motor_gain, b.robot.motor_gain);
  EXPECT_NE(a.robot.motor_gain, c.robot.motor_gain);
  // The left and right sensors differ within a trial.
  EXPECT_NE(a.ir_sensor(0).black_mv, a.ir_sensor(1).black_mv);
}

TEST(WorldParams, SpreadReachesTheModels) {
  WorldParams w;
  w.robot.motor_gain = {1.02, 0.98};
  const Robot r(w.robot);
  EXPECT_NEAR(r.motor(0).steady_speed_m_s(150) / r.motor(1).steady_speed_m_s(150), 1.02 / 0.98, 1e-12);
}

}  // namespace
