#include "sim/experiment/trial_variation.h"

#include <random>

#include "sim/world/world_params.h"

namespace lmsim::experiment {

TrialVariation draw_variation(uint32_t seed) {
  // A stream of its own: the twin seeds its generators with seed, 4 seed + 1..3.
  std::mt19937 rng(seed ^ 0x5bd1e995u);
  auto uniform = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  TrialVariation v;
  v.ambient_mv = uniform(0, kAmbientMaxMv);
  v.ir_noise_mv = uniform(kIrNoiseMinMv, kIrNoiseMaxMv);
  v.sonar_noise_cm = uniform(kSonarNoiseMinCm, kSonarNoiseMaxCm);
  return v;
}

void apply(const TrialVariation& v, world::WorldParams& w) {
  // Around the robot's own noise (its robot file's; the ranges are for the nominal one).
  w.ir.noise_sigma_mv = v.ir_noise_mv * (w.ir.noise_sigma_mv / kIrNoiseNominalMv);
  w.sonar.noise_sigma_cm = v.sonar_noise_cm * (w.sonar.noise_sigma_cm / kSonarNoiseNominalCm);
}

}  // namespace lmsim::experiment
