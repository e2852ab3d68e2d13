// What differs from one trial to the next beyond the twin's own draw
// (TwinOptions::randomize: each IR sensor's white/black level, each motor's
// gain, the start pose within 1.5 cm and 5 degrees of the line): the room's
// ambient infrared and the IR and sonar noise. Drawn from the trial's seed
// alone, so a trial is the same whichever process runs it, in whatever order.
// (Not drawn: the phase of `go` within the firmware's 50 ms tick. The twin
// sends `go` right after the calibration, which ends on a tick, so every run
// starts at the same phase; commands typed before `go` come before the
// calibration and cannot shift it.)
//
//   lmsim::experiment::TrialVariation v = lmsim::experiment::draw_variation(seed);
//   opt.ambient_mv = v.ambient_mv;
//   opt.tweak_world = [v](lmsim::world::WorldParams& w) { lmsim::experiment::apply(v, w); };
#pragma once
#include <stdint.h>

namespace lmsim::world {
struct WorldParams;
}

namespace lmsim::experiment {

// Uniform ranges (nominal in the middle, see docs/twin.md). The noise ranges
// are for the nominal robot; a robot file's noise scales them (apply()).
constexpr double kAmbientMaxMv = 300;              // 0..300 mV: indoor daylight, lamps; calibration follows it
constexpr double kIrNoiseMinMv = 6, kIrNoiseMaxMv = 14, kIrNoiseNominalMv = 10;  // ~2 LSB
constexpr double kSonarNoiseMinCm = 0.2, kSonarNoiseMaxCm = 0.4, kSonarNoiseNominalCm = 0.3;

struct TrialVariation {
  double ambient_mv = 0;
  double ir_noise_mv = 10;
  double sonar_noise_cm = 0.3;
};

TrialVariation draw_variation(uint32_t seed);

// Sets the noise levels in w, scaled by the robot's own (the ambient light goes
// through TwinOptions::ambient_mv).
void apply(const TrialVariation& v, world::WorldParams& w);

}  // namespace lmsim::experiment
