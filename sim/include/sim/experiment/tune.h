// The paper's Ziegler-Nichols Type 2 procedure on the twin: Ki = Kd = 0,
// raise Kp step by step (a geometric grid, a few robots each) on a long
// straight, and look at the lateral error after the start transient
// (oscillation.h). K_u is the first Kp whose oscillation is sustained, T_u
// its period. Because the loop here behaves like a relay (the weighted error
// is nearly binary: a 5 mm tape edge under a 3 cm sensor gap), the error
// oscillates at every Kp that keeps the robot on the line, so a second
// reading is reported too: the stability edge, the largest Kp above the
// first sustained one before a Kp at which a robot loses the line (on a 2 cm
// line a growing oscillation ends that way; a robot that stays on the line
// has a bounded one, so the amplitude trend is not used to call it growing). Both give
// classic ZN gains (lm::ziegler_nichols_classic), and every gain set is then
// run on the course like Table IV.
//
//   TuneOptions o = default_tune_options(false);
//   o.elf = elf;
//   Plan sweep = tune_sweep_plan(o);
//   TuneFinding f = find_ultimate(tune_points(sweep, run_plan(sweep, ro)));
//   Plan verify = tune_verify_plan(o, gain_sets(f, firmware_param_dump(elf, "tuned")));
#pragma once
#include <string>
#include <vector>

#include "sim/experiment/protocol.h"
#include "sim/experiment/results.h"
#include "sim/experiment/runner.h"

namespace lmsim::experiment {

struct TuneOptions {
  std::string elf;
  ConfigRef config{"tuned", "tuned"};
  int base_pwm = 150;
  std::vector<double> kp_grid;  // ascending, PWM per unit error
  int seeds = 3;                // robots per Kp
  double straight_cm = 1000;
  double skip_s = 4;            // start transient left out of the analysis
  double start_offset_cm = 1.0; // the kick that starts the oscillation
  int verify_n = 10;
  uint32_t base_seed = 1;
  std::string robot_json;       // "" = the nominal robot
};
TuneOptions default_tune_options(bool quick);

struct TuneFinding {
  std::vector<TunePoint> points;
  bool found = false;      // some Kp gave a sustained oscillation
  double ku_first = 0, tu_first_s = 0;
  bool edge_found = false; // a Kp above it lost the line, within the grid
  double ku_edge = 0, tu_edge_s = 0;
  std::string edge_reason; // what the next Kp did
};

struct GainSet {
  std::string name;
  double kp, ki, kd;  // PWM per unit error, per unit error-second, PWM-second per unit error
  std::string source;
};

Plan tune_sweep_plan(const TuneOptions& o);
std::vector<TunePoint> tune_points(const Plan& sweep, const Results& res);
TuneFinding find_ultimate(const std::vector<TunePoint>& points);
// ZN from the finding, the paper's two sets, and the shipped gains: those
// the firmware under test printed in its `tuned` parameter dump.
std::vector<GainSet> gain_sets(const TuneFinding& f, const ParamDump& shipped);
Plan tune_verify_plan(const TuneOptions& o, const std::vector<GainSet>& sets);
// The results' tune section (TunePoint is in results.h).
Tune tune_result(const TuneOptions& o, const TuneFinding& f, const std::vector<GainSet>& sets, const Plan& verify,
                 const Results& res);

}  // namespace lmsim::experiment
