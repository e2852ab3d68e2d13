#include "sim/experiment/trial_variation.h"

#include <gtest/gtest.h>

#include "sim/world/world_params.h"

namespace {

using namespace lmsim::experiment;

TEST(ExperimentTrialVariation, DeterministicAndWithinRanges) {
  double lo_amb = 1e9, hi_amb = -1, lo_ir = 1e9, hi_ir = -1, lo_so = 1e9, hi_so = -1;
  for (uint32_t seed = 1000; seed < 3000; ++seed) {
    const TrialVariation v = draw_variation(seed), again = draw_variation(seed);
    EXPECT_EQ(v.ambient_mv, again.ambient_mv);
    EXPECT_EQ(v.ir_noise_mv, again.ir_noise_mv);
    lo_amb = std::min(lo_amb, v.ambient_mv);
    hi_amb = std::max(hi_amb, v.ambient_mv);
    lo_ir = std::min(lo_ir, v.ir_noise_mv);
    hi_ir = std::max(hi_ir, v.ir_noise_mv);
    lo_so = std::min(lo_so, v.sonar_noise_cm);
    hi_so = std::max(hi_so, v.sonar_noise_cm);
  }
  EXPECT_GE(lo_amb, 0);
  EXPECT_LE(hi_amb, kAmbientMaxMv);
  EXPECT_GT(hi_amb, 0.98 * kAmbientMaxMv);
  EXPECT_GE(lo_ir, kIrNoiseMinMv);
  EXPECT_LE(hi_ir, kIrNoiseMaxMv);
  EXPECT_GE(lo_so, kSonarNoiseMinCm);
  EXPECT_LE(hi_so, kSonarNoiseMaxCm);
  EXPECT_NE(draw_variation(1000).ambient_mv, draw_variation(1001).ambient_mv);
}

TEST(ExperimentTrialVariation, AppliesTheNoiseLevels) {
  lmsim::world::WorldParams w;
  const TrialVariation v = draw_variation(7);
  apply(v, w);
  EXPECT_EQ(w.ir.noise_sigma_mv, v.ir_noise_mv);
  EXPECT_EQ(w.sonar.noise_sigma_cm, v.sonar_noise_cm);
  EXPECT_EQ(w.ir_sensor(0).noise_sigma_mv, v.ir_noise_mv);
}

}  // namespace
