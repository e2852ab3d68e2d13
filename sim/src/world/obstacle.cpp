#include "sim/world/obstacle.h"

namespace lmsim::world {

Obstacle make_obstacle(Pose centre, double width_cm, double depth_cm) {
  Obstacle o;
  o.width_cm = width_cm;
  o.depth_cm = depth_cm;
  o.centre = centre.position();
  o.heading_rad = centre.heading_rad;
  const double a = depth_cm / 2, l = width_cm / 2;
  o.corners = {centre.at(-a, -l), centre.at(a, -l), centre.at(a, l), centre.at(-a, l)};
  return o;
}

}  // namespace lmsim::world
