// The envelope: how far real LineMaster builds stray from the nominal robot,
// one range per parameter with where the range comes from (the table in
// docs/twin.md "The envelope" is this list). A Build is a robot and the tape
// it follows: the tape's width is the track's line_width_cm, not a robot key,
// but it differs from build to build as much as the robot does.
//
//   using namespace lmsim::world;
//   for (const EnvelopeParam& p : envelope()) {
//     Build b;                                   // nominal
//     p.set(b, p.hi);                            // one parameter at its top
//   }
//   std::mt19937 rng(7);
//   Build any = draw_build(rng);                 // every parameter uniform in its range
#pragma once
#include <random>
#include <string>
#include <vector>

#include "sim/world/robot_spec.h"

namespace lmsim::world {

struct Build {
  RobotSpec robot;
  double line_width_cm = 2.0;  // the tape (paper: 2 cm)
};

struct EnvelopeParam {
  std::string key;   // the robot file's key ("motor_gain.left"), or "line_width_cm" (the track's)
  std::string unit;  // "cm", "V", "" (a ratio) ...
  double nominal, lo, hi;
  std::string why;   // where the range comes from
  void (*set)(Build&, double);
  double (*get)(const Build&);
};

// In docs/twin.md's order. Every range contains its nominal value.
const std::vector<EnvelopeParam>& envelope();
const EnvelopeParam* envelope_param(const std::string& key);  // null if none

// Every parameter drawn uniformly in its range, independently; named `name`.
Build draw_build(std::mt19937& rng, const std::string& name = "drawn");

}  // namespace lmsim::world
