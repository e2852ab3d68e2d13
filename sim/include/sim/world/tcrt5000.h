// One TCRT5000 module as its analog output sees the floor (paper wiring:
// phototransistor with a pull-up, so more reflected IR = lower voltage; white
// ~0.7 V, black tape ~3.9 V). The sensor integrates over a spot of
// spot_radius_cm under it:
//
//   level  = white_mv + (black_mv - white_mv) * f       f = Track::black_fraction(spot)
//   lit    = max(saturation_mv, level - ambient_mv)     extra IR photocurrent pulls
//                                                       the output down until saturation
//   out_mv = clamp(lit + N(0, noise_sigma_mv), 0, 5000)
//
// Indoors ambient_mv = 0. Strong ambient IR (direct sunlight) lowers both
// levels by the same amount, which a threshold fixed at calibration does not
// follow; once white reaches the saturation floor the contrast shrinks too.
//
//   using namespace lmsim::world;
//   Tcrt5000 ir;                                   // TcrtParams defaults
//   uint16_t mv = ir.read_mv(track, robot.ir_sensor_position(0), rng);
#pragma once
#include <stdint.h>

#include <random>

#include "sim/world/geometry.h"
#include "sim/world/track.h"

namespace lmsim::world {

struct TcrtParams {
  double spot_radius_cm = 0.25;  // area seen at 2.5 mm height (docs/twin.md)
  double white_mv = 700;         // matte white floor
  double black_mv = 3900;        // black electrical tape
  double noise_sigma_mv = 10;    // ~2 LSB at 4.9 mV/LSB
  double ambient_mv = 0;         // drop caused by ambient IR; 0 indoors
  double saturation_mv = 150;    // phototransistor fully on: the output's floor
};

class Tcrt5000 {
 public:
  explicit Tcrt5000(const TcrtParams& p = {}) : p_(p) {}
  const TcrtParams& params() const { return p_; }
  TcrtParams& params() { return p_; }  // e.g. ambient light changing during a run

  // Noiseless output for a black fraction 0..1.
  double level_mv(double black_fraction) const;
  // Noiseless output with the spot centred at `position`.
  double expected_mv(const Track& track, Vec2 position) const;
  uint16_t read_mv(const Track& track, Vec2 position, std::mt19937& rng) const;

 private:
  TcrtParams p_;
};

}  // namespace lmsim::world
