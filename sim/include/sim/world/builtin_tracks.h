// Tracks defined in code, each also shipped as sim/tracks/<name>.json (a test
// keeps the copies identical):
//   paper     the paper's set-up in a 5 x 5 m area: a 5 m diagonal straight with
//             one 10 x 10 cm obstacle half-way, curves of radius 15, 25, 35 and
//             50 cm both ways, an S-turn; 18.1 m (docs/twin.md has the layout)
//   curves15  15 cm curves left and right and an S-turn of two 15 cm arcs; 5.8 m
//   straight  5 m straight
//   obstacle  4 m straight, obstacle at 2 m
//
//   lmsim::world::TrackSpec spec = lmsim::world::builtin_track_spec("paper");
#pragma once
#include <string>
#include <vector>

#include "sim/world/track_spec.h"

namespace lmsim::world {

std::vector<std::string> builtin_track_names();
// Throws SimError listing the built-in names when `name` is not one.
TrackSpec builtin_track_spec(const std::string& name);

}  // namespace lmsim::world
