// HC-SR04 as a geometric range finder: the distance from the sonar to the
// nearest obstacle point inside its cone (15 degrees full angle), computed
// exactly against the obstacle rectangles (the first echo is the nearest
// reflector). Nothing nearer than 2 cm or beyond 400 cm is seen.
// measure_cm() then adds what the module does to it, in this order:
//   dropout      with p_dropout: no echo (nullopt)
//   false echo   with p_false_echo: a uniform 2..400 cm reading, or the true
//                distance when that is nearer (a late spurious echo is not heard)
//   noise        N(0, noise_sigma_cm), then quantized to resolution_cm (3 mm)
//
//   using namespace lmsim::world;
//   SonarModel sonar;                                            // SonarParams defaults
//   std::optional<double> d = sonar.measure_cm(robot.sonar_pose(), track.obstacles(), rng);
#pragma once
#include <optional>
#include <random>
#include <vector>

#include "sim/world/geometry.h"
#include "sim/world/obstacle.h"

namespace lmsim::world {

struct SonarParams {
  double cone_full_angle_rad = deg_to_rad(15);  // datasheet: 15 degrees
  double min_cm = 2;
  double max_cm = 400;
  double resolution_cm = 0.3;  // datasheet: 3 mm
  double noise_sigma_cm = 0.3;
  double p_dropout = 0.005;
  double p_false_echo = 0.003;
};

class SonarModel {
 public:
  explicit SonarModel(const SonarParams& p = {}) : p_(p) {}
  const SonarParams& params() const { return p_; }

  // Nearest obstacle point in the cone, cm, unquantized; nullopt outside 2..400 cm.
  std::optional<double> true_distance_cm(Pose sonar, const std::vector<Obstacle>& obstacles) const;
  std::optional<double> measure_cm(Pose sonar, const std::vector<Obstacle>& obstacles, std::mt19937& rng) const;

 private:
  double quantize(double cm) const;
  SonarParams p_;
};

}  // namespace lmsim::world
