#include "sim/world/sonar_model.h"

#include <algorithm>
#include <cmath>

namespace lmsim::world {

std::optional<double> SonarModel::true_distance_cm(Pose sonar, const std::vector<Obstacle>& obstacles) const {
  std::optional<double> nearest;
  for (const Obstacle& o : obstacles) {
    const auto d = nearest_in_wedge_cm(o.corners, sonar.position(), sonar.heading_rad, p_.cone_full_angle_rad / 2);
    if (d && (!nearest || *d < *nearest)) nearest = d;
  }
  if (!nearest || *nearest < p_.min_cm || *nearest > p_.max_cm) return std::nullopt;
  return nearest;
}

double SonarModel::quantize(double cm) const {
  return p_.resolution_cm > 0 ? std::round(cm / p_.resolution_cm) * p_.resolution_cm : cm;
}

std::optional<double> SonarModel::measure_cm(Pose sonar, const std::vector<Obstacle>& obstacles,
                                             std::mt19937& rng) const {
  std::optional<double> d = true_distance_cm(sonar, obstacles);
  const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  if (u < p_.p_dropout) return std::nullopt;
  if (u < p_.p_dropout + p_.p_false_echo) {
    const double spurious = std::uniform_real_distribution<double>(p_.min_cm, p_.max_cm)(rng);
    d = d ? std::min(*d, spurious) : spurious;
  }
  if (!d) return std::nullopt;
  double cm = *d;
  if (p_.noise_sigma_cm > 0) cm += std::normal_distribution<double>(0.0, p_.noise_sigma_cm)(rng);
  cm = quantize(cm);
  if (cm < p_.min_cm || cm > p_.max_cm) return std::nullopt;
  return cm;
}

}  // namespace lmsim::world
