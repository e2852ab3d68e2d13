#include "sim/world/world_params.h"

namespace lmsim::world {

namespace {

double spread(std::mt19937& rng, double half_width) {
  return half_width > 0 ? std::uniform_real_distribution<double>(-half_width, half_width)(rng) : 0.0;
}

}  // namespace

void WorldParams::randomize(std::mt19937& rng) {
  for (int side = 0; side < 2; ++side) {
    ir_white_offset_mv[side] = spread(rng, ir_white_spread_mv);
    ir_black_offset_mv[side] = spread(rng, ir_black_spread_mv);
    robot.motor_gain[side] = motor_gain_nominal[side] * (1.0 + spread(rng, motor_gain_spread));
  }
}

TcrtParams WorldParams::ir_sensor(int side) const {
  const int s = side == 0 ? 0 : 1;
  TcrtParams p = ir;
  p.white_mv += ir_white_side_mv[s] + ir_white_offset_mv[s];
  p.black_mv += ir_black_side_mv[s] + ir_black_offset_mv[s];
  return p;
}

}  // namespace lmsim::world
