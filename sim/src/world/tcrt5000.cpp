#include "sim/world/tcrt5000.h"

#include <algorithm>
#include <cmath>

namespace lmsim::world {

double Tcrt5000::level_mv(double black_fraction) const {
  const double f = std::clamp(black_fraction, 0.0, 1.0);
  const double level = p_.white_mv + (p_.black_mv - p_.white_mv) * f;
  return std::max(p_.saturation_mv, level - p_.ambient_mv);
}

double Tcrt5000::expected_mv(const Track& track, Vec2 position) const {
  return level_mv(track.black_fraction(position, p_.spot_radius_cm));
}

uint16_t Tcrt5000::read_mv(const Track& track, Vec2 position, std::mt19937& rng) const {
  double mv = expected_mv(track, position);
  if (p_.noise_sigma_mv > 0) mv += std::normal_distribution<double>(0.0, p_.noise_sigma_mv)(rng);
  return static_cast<uint16_t>(std::lround(std::clamp(mv, 0.0, 5000.0)));
}

}  // namespace lmsim::world
