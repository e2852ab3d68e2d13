#include "sim/world/builtin_tracks.h"

#include "sim/error.h"

namespace lmsim::world {

namespace {

SegmentSpec straight(double length_cm) { return SegmentSpec::straight(length_cm); }
SegmentSpec left(double radius_cm, double angle_deg) { return SegmentSpec::arc(radius_cm, angle_deg); }
SegmentSpec right(double radius_cm, double angle_deg) { return SegmentSpec::arc(radius_cm, -angle_deg); }

// The paper's test set-up in its 5 x 5 m area (x, y in 0..500 cm). The 5 m
// straight runs corner to corner (a 5 m straight along an edge would leave no
// room to turn); the obstacle sits half-way along it, 250 cm of straight on
// either side. Everything before the diagonal lies below it, everything after
// above it, so parts of the line more than 1 m apart along it stay 53 cm apart.
TrackSpec paper() {
  TrackSpec t;
  t.name = "paper";
  t.start = {90, 35, 0};
  t.segments = {
      straight(100),   // along the bottom edge
      left(25, 90),    // S-turn, first half
      right(25, 90),   // S-turn, second half
      straight(180),   //
      left(50, 90),    // up the right edge
      straight(300),   //
      left(35, 135),   // into the diagonal
      straight(500),   // the 5 m straight, obstacle half-way
      right(15, 135),  // tightest curve, up the left edge
      straight(213),   //
      right(25, 90),   // along the top-left
      straight(100),   //
      left(15, 90),    // and up to the end
      straight(80),
  };
  t.obstacles = {{1070, 0, 10, 10}};  // the diagonal starts at s = 819.5
  return t;
}

TrackSpec curves15() {
  TrackSpec t;
  t.name = "curves15";
  t.start = {50, 50, 0};
  t.segments = {
      straight(100), left(15, 90),  straight(80),  right(15, 90), straight(80),
      left(15, 90),  right(15, 90),  // S-turn of two opposite 15 cm arcs
      straight(100), right(15, 90), straight(100),
  };
  return t;
}

TrackSpec straight_track() {
  TrackSpec t;
  t.name = "straight";
  t.segments = {straight(500)};
  return t;
}

TrackSpec obstacle() {
  TrackSpec t;
  t.name = "obstacle";
  t.segments = {straight(400)};
  t.obstacles = {{200, 0, 10, 10}};
  return t;
}

// A closed loop for long runs (lmsim soak, --laps): two 2 m straights joined
// by 180-degree arcs of 40 cm; it ends where it starts, heading the same way.
TrackSpec oval() {
  TrackSpec t;
  t.name = "oval";
  t.start = {100, 60, 0};
  t.segments = {straight(200), left(40, 180), straight(200), left(40, 180)};
  return t;
}

}  // namespace

std::vector<std::string> builtin_track_names() { return {"paper", "curves15", "straight", "obstacle", "oval"}; }

TrackSpec builtin_track_spec(const std::string& name) {
  if (name == "paper") return paper();
  if (name == "curves15") return curves15();
  if (name == "straight") return straight_track();
  if (name == "obstacle") return obstacle();
  if (name == "oval") return oval();
  std::string list;
  for (const std::string& n : builtin_track_names()) list += (list.empty() ? "" : ", ") + n;
  throw SimError("unknown built-in track \"" + name + "\"; built-in tracks: " + list);
}

}  // namespace lmsim::world
