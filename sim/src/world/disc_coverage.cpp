#include "sim/world/disc_coverage.h"

#include <cmath>

#include "sim/world/geometry.h"

namespace lmsim::world {

double disc_fraction_below(double a_cm, double radius_cm) {
  if (a_cm <= -radius_cm) return 0.0;
  if (a_cm >= radius_cm) return 1.0;
  // Area of the disc with u <= a, r^2 (acos(-t) + t sqrt(1 - t^2)), over pi r^2.
  const double t = a_cm / radius_cm;
  return (std::acos(-t) + t * std::sqrt(1.0 - t * t)) / kPi;
}

double disc_fraction_in_strip(double offset_cm, double half_width_cm, double radius_cm) {
  const double d = std::fabs(offset_cm);
  if (radius_cm <= 0) return d <= half_width_cm ? 1.0 : 0.0;
  return disc_fraction_below(half_width_cm - d, radius_cm) - disc_fraction_below(-half_width_cm - d, radius_cm);
}

}  // namespace lmsim::world
