// `lmsim experiment robustness` (issue 13): does the firmware hold the line
// and pass the box on robots other than the nominal one? Every robot runs the
// README's procedure (cal auto on the mat, saved once per robot, then `set
// base_pwm`, `go`) on the paper track with its box and on curves15, at each
// base PWM of the protocol. Three kinds of robot (robot_envelope.h):
//
//   group variant                         robots
//   nominal/<track>/pwm<P>                the nominal robot, robustness_nominal_n seeds
//   <key>=<value>/<track>/pwm<P>          one envelope parameter at a sweep point, the rest
//                                         nominal, robustness_sweep_n seeds (the nominal's first ones)
//   joint/<track>/pwm<P>                  robustness_joint_n robots, every parameter drawn
//                                         from its range (trial i's robot from its seed)
//
// Each trial also gets the usual per-trial draw (sensor spread, motor spread,
// start pose, noise, ambient light) around its robot.
//
//   add_robustness(plan, protocol, config, elf, base_seed);
//   Robustness r = analyze_robustness(protocol, config, results);
#pragma once
#include <stdint.h>

#include <string>
#include <vector>

#include "sim/experiment/protocol.h"
#include "sim/experiment/results.h"
#include "sim/experiment/runner.h"
#include "sim/world/robot_envelope.h"

namespace lmsim::experiment {

// The tracks, by name: "paper" (the built-in track with its box) and "curves15".
const std::vector<std::string>& robustness_tracks();
std::string robustness_track_json(const std::string& track, double line_width_cm);
// The sweep points of one parameter: `points` evenly from lo to hi, the nominal value left out.
std::vector<double> sweep_values(const world::EnvelopeParam& p, int points);
// Trial i's robot in the joint draw (from its seed alone).
world::Build joint_build(uint32_t seed);
// "battery_v=6.5": a sweep robot's name and group part.
std::string sweep_robot_name(const world::EnvelopeParam& p, double value);

void add_robustness(Plan& plan, const Protocol& p, const ConfigRef& config, const std::string& elf, uint32_t base_seed);
Robustness analyze_robustness(const Protocol& p, const std::string& config, const Results& res);
RobustnessCell analyze_robustness_cell(const std::string& track, int pwm, const std::vector<TrialRecord>& r);

}  // namespace lmsim::experiment
