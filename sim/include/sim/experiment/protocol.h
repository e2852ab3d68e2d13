// The paper's evaluation as groups of trials. plan() turns an experiment name
// into groups named "<experiment>/<configuration>/<variant>", each a list of
// TrialSpecs; trial i of every group has seed base_seed * 1000 + i, so the
// same 50 robots (sensor and motor draw, start pose, noise) meet every
// controller, configuration and speed.
//
//   experiment  group variant           what one trial is
//   tracking    pid, onoff              the course (tracks.h) at PWM 150     Table IV
//               fig-pid, fig-onoff      the two-curves track, RMSE of 10 s   Fig.
//   speed       pwm100 .. pwm200        the course at that base PWM          Table V
//   obstacle    d10 .. d40              held robot, box d cm ahead, 2 s      Table VI
//               clear                   the course: near readings = false positives
//   fsm         encounter               4 m line, box at 2 m, PWM 150        Table VII
//               lineloss                hairpin of 100..125 degrees, PWM 150
//               (and tuned-paper-fsm/encounter: the printed manoeuvre on working line following)
//   power       paper-track             the built-in paper track with its box   Table VIII
//   ablation    the tracking or line-loss protocol (ablation_n trials) or the
//               encounter protocol (encounter_n) for each sim/configs/*.json
//   robustness  nominal/.., <key>=<value>/.., joint/.. robots on the paper track and
//               curves15 at base PWMs (robustness.h); every configuration but
//               `paper` (it follows no line), which runs only when it is the only one
//   pictures    one traced run each, for the path pictures
//
//   Protocol p = Protocol::full();                 // or quick()
//   Plan plan = plan_experiment("tracking", p, {resolve_config("paper"), resolve_config("tuned")}, elf, 1);
#pragma once
#include <stdint.h>

#include <functional>
#include <string>
#include <vector>

#include "sim/experiment/results_firmware.h"
#include "sim/experiment/trial.h"

namespace lmsim::experiment {

struct Protocol {
  bool quick = false;
  int tracking_n = 50, figure_n = 10, speed_n = 40, bench_n = 25, clear_n = 10;
  int encounter_n = 50, lineloss_n = 50, power_n = 10, ablation_n = 10;
  std::vector<int> speed_pwms = {100, 125, 150, 175, 200};
  std::vector<double> bench_distances_cm = {10, 20, 30, 40};
  double bench_window_s = 2.0;  // 40 pings at 20 Hz
  double figure_window_s = 10;  // the paper's Fig. spans 10 s
  // Line loss: a hairpin corner, angle uniform in [min, max], left or right.
  double hairpin_min_deg = 100, hairpin_max_deg = 125;
  double hairpin_lost_deg = 145;  // beyond the spin's reach: the search cannot succeed
  // Robustness (robustness.h): robots across the envelope, on the paper track and curves15.
  // Each robot runs 8 laps (~300 s simulated): joint_n = 20 keeps the whole protocol
  // (57 robots) near ten minutes on two cores; --trials N sets nominal_n and joint_n
  // (issue 13 asks for 200 joint robots: `--trials 200`, sharded over machines).
  int robustness_nominal_n = 5, robustness_sweep_n = 1, robustness_joint_n = 20;
  int robustness_sweep_points = 2;               // per parameter, lo to hi (the nominal value left out): the ends
  std::vector<std::string> robustness_sweep_keys;  // empty: every parameter of the envelope
  std::vector<int> robustness_pwms = {100, 150, 200, 255};

  static Protocol full();
  static Protocol quick_protocol();
};

struct ConfigRef {
  std::string label;  // "paper", "tuned", "paper-steer", ...
  std::string path;   // a preset name or a JSON file
};

// A preset, a name in sim/configs/ (without .json), or a JSON file path.
// Throws SimError if it is none of them.
ConfigRef resolve_config(const std::string& name_or_path);
std::string configs_dir();  // <source>/sim/configs

struct Group {
  std::string name;  // experiment/config/variant
  std::string experiment, config, variant;
  std::vector<TrialSpec> trials;
};

struct Plan {
  std::vector<Group> groups;
  const Group* find(const std::string& name) const;
};

// The experiments: tracking, speed, obstacle, fsm, power, ablation, pictures,
// all (every one of them). Throws SimError for an unknown name.
const std::vector<std::string>& experiment_names();
// robot_json: "" for the nominal robot, else every trial's robot (robot_spec.h).
Plan plan_experiment(const std::string& experiment, const Protocol& p, const std::vector<ConfigRef>& configs,
                     const std::string& elf, uint32_t base_seed, const std::string& robot_json = "");

// The ablations and what each measures (the protocol and the figure it changes).
struct Ablation {
  std::string config;    // file stem in sim/configs
  std::string protocol;  // "tracking", "encounter", "lineloss-unrecoverable"
  // What differs from the tuned default, in words; a setting it names is
  // quoted from the parameter dumps of this configuration and of `tuned`.
  std::function<std::string(const ParamDump& self, const ParamDump& tuned)> changes;
};
const std::vector<Ablation>& ablations();

// The seed of trial i.
uint32_t trial_seed(uint32_t base_seed, size_t i);

}  // namespace lmsim::experiment
