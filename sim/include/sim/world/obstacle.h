// A box on the floor, seen from above: a width_cm x depth_cm rectangle whose
// depth runs along the line's direction at its centre. Tracks place them by arc
// length (at_cm) and lateral offset (+ left); tests may place them freely.
//
//   using namespace lmsim::world;
//   Obstacle box = make_obstacle(Pose{250, 0, 0}, 10, 10);   // 10 x 10 cm at x = 250
//   bool hit = box.contains({246, 2});                        // true
#pragma once
#include "sim/world/geometry.h"

namespace lmsim::world {

struct Obstacle {
  double at_cm = 0;      // arc length of the centre along the track (0 if free-standing)
  double offset_cm = 0;  // lateral offset from the line, + left
  double width_cm = 10;  // across the line
  double depth_cm = 10;  // along the line
  Vec2 centre;
  double heading_rad = 0;  // the line's direction at the centre
  Quad corners{};          // counter-clockwise from rear-right

  bool contains(Vec2 p) const { return world::contains(corners, p); }
};

// An obstacle centred on `centre` with its depth along centre.heading_rad.
Obstacle make_obstacle(Pose centre, double width_cm, double depth_cm);

}  // namespace lmsim::world
