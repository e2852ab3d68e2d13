#include "sim/experiment/protocol.h"

#include <sys/stat.h>

#include <random>

#include "sim/error.h"
#include "sim/experiment/paper_values.h"
#include "sim/experiment/robustness.h"
#include "sim/experiment/tracks.h"
#include "sim/twin/run_config.h"
#include "sim/world/robot_spec.h"

#ifndef LM_SOURCE_DIR
#error "LM_SOURCE_DIR must name the source tree (for sim/configs)"
#endif

namespace lmsim::experiment {
namespace {

constexpr double kTraceEveryS = 1.0 / 60;  // picture frames: 60 per second
constexpr double kEncounterMaxS = 40;       // the tuned default needs ~20 s for the 4 m encounter

bool file_exists(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string stem(const std::string& path) {
  std::string s = path.substr(path.find_last_of('/') + 1);
  const size_t dot = s.rfind(".json");
  return dot != std::string::npos && dot + 5 == s.size() ? s.substr(0, dot) : s;
}

struct Builder {
  const Protocol& p;
  const std::string& elf;
  uint32_t base_seed;
  const std::string& robot_json;
  Plan plan;

  TrialSpec base(const ConfigRef& c, const std::string& track_json) const {
    TrialSpec s;
    s.elf = elf;
    s.config = c.path;
    s.track_json = track_json;
    s.robot_json = robot_json;
    return s;
  }
  // n trials of spec, seeds trial_seed(base_seed, 0..n-1); adjust(i, spec) per trial.
  template <class Adjust>
  void add(const std::string& experiment, const ConfigRef& c, const std::string& variant, const TrialSpec& spec,
           int n, Adjust adjust) {
    Group g;
    g.experiment = experiment;
    g.config = c.label;
    g.variant = variant;
    g.name = experiment + "/" + c.label + "/" + variant;
    for (int i = 0; i < n; ++i) {
      TrialSpec s = spec;
      s.seed = trial_seed(base_seed, static_cast<size_t>(i));
      adjust(i, s);
      g.trials.push_back(s);
    }
    plan.groups.push_back(std::move(g));
  }
  void add(const std::string& experiment, const ConfigRef& c, const std::string& variant, const TrialSpec& spec,
           int n) {
    add(experiment, c, variant, spec, n, [](int, TrialSpec&) {});
  }

  double sonar_ahead_cm() const {
    return robot_json.empty() ? world::RobotSpec{}.sonar_ahead_cm
                              : world::parse_robot_json(robot_json, "robot").sonar_ahead_cm;
  }

  TrialSpec course(const ConfigRef& c, int pwm, const std::string& controller) const {
    TrialSpec s = base(c, course_track_json());
    s.base_pwm = pwm;
    s.controller = controller;
    s.straight_from_cm = kCourseStraightFromCm;
    s.straight_to_cm = kCourseStraightToCm;
    return s;
  }

  void tracking(const ConfigRef& c) {
    add("tracking", c, "pid", course(c, paper::kTrackingPwm, "pid"), p.tracking_n);
    add("tracking", c, "onoff", course(c, paper::kTrackingPwm, "onoff"), p.tracking_n);
    for (const char* ctl : {"pid", "onoff"}) {
      TrialSpec s = base(c, figure_track_json());
      s.controller = ctl;
      s.rmse_window_s = p.figure_window_s;
      add("tracking", c, std::string("fig-") + ctl, s, p.figure_n, [](int i, TrialSpec& t) {
        if (i == 0) t.trace_every_s = kTraceEveryS;
      });
    }
  }

  void speed(const ConfigRef& c) {
    for (int pwm : p.speed_pwms) add("speed", c, "pwm" + std::to_string(pwm), course(c, pwm, "pid"), p.speed_n);
  }

  void obstacle(const ConfigRef& c) {
    for (double d : p.bench_distances_cm) {
      TrialSpec s = base(c, bench_track_json(d, sonar_ahead_cm()));
      s.held = true;
      s.window_s = p.bench_window_s;
      s.max_time_s = p.bench_window_s + 0.2;
      add("obstacle", c, "d" + std::to_string(static_cast<int>(d)), s, p.bench_n);
    }
    add("obstacle", c, "clear", course(c, paper::kTrackingPwm, "pid"), p.clear_n);
  }

  TrialSpec encounter(const ConfigRef& c) const {
    TrialSpec s = base(c, encounter_track_json());
    s.max_time_s = kEncounterMaxS;
    return s;
  }

  // The hairpin's angle and side come from the trial's seed: every
  // configuration meets the same corners.
  void lineloss(const std::string& experiment, const ConfigRef& c, const std::string& variant, int n, double min_deg,
                double max_deg) {
    TrialSpec s = base(c, "");
    s.max_time_s = kEncounterMaxS;
    add(experiment, c, variant, s, n, [min_deg, max_deg](int, TrialSpec& t) {
      std::mt19937 rng(t.seed ^ 0x68e31da4u);
      const double angle = std::uniform_real_distribution<double>(min_deg, max_deg)(rng);
      const bool left = std::bernoulli_distribution(0.5)(rng);
      t.track_json = hairpin_track_json(left ? angle : -angle);
    });
  }

  void fsm(const ConfigRef& c) {
    add("fsm", c, "encounter", encounter(c), p.encounter_n);
    lineloss("fsm", c, "lineloss", p.lineloss_n, p.hairpin_min_deg, p.hairpin_max_deg);
  }

  void power(const ConfigRef& c) {
    TrialSpec s = base(c, paper_track_json());
    add("power", c, "paper-track", s, p.power_n);
  }

  void ablation() {
    const ConfigRef tuned = resolve_config("tuned");
    add("ablation", tuned, "tracking", course(tuned, paper::kTrackingPwm, "pid"), p.ablation_n);
    add("ablation", tuned, "encounter", encounter(tuned), p.encounter_n);  // = fsm/tuned/encounter
    lineloss("ablation", tuned, "lineloss-unrecoverable", p.ablation_n, p.hairpin_lost_deg, p.hairpin_lost_deg);
    for (const Ablation& a : ablations()) {
      const ConfigRef c = resolve_config(a.config);
      if (a.protocol == "tracking") add("ablation", c, a.protocol, course(c, paper::kTrackingPwm, "pid"), p.ablation_n);
      else if (a.protocol == "encounter") add("ablation", c, a.protocol, encounter(c), p.encounter_n);
      else lineloss("ablation", c, a.protocol, p.ablation_n, p.hairpin_lost_deg, p.hairpin_lost_deg);
    }
  }

  void pictures(const ConfigRef& c) {
    TrialSpec s = base(c, paper_track_json());
    s.trace_every_s = kTraceEveryS;
    add("pictures", c, "paper-track", s, 1);
    TrialSpec e = encounter(c);
    e.trace_every_s = kTraceEveryS;
    add("pictures", c, "encounter", e, 1);
    TrialSpec l = base(c, hairpin_track_json(120));
    l.max_time_s = kEncounterMaxS;
    l.trace_every_s = kTraceEveryS;
    add("pictures", c, "lineloss", l, 1);
  }
};

}  // namespace

Protocol Protocol::full() { return Protocol{}; }

Protocol Protocol::quick_protocol() {
  Protocol p;
  p.quick = true;
  p.tracking_n = 4;
  p.figure_n = 1;
  p.speed_n = 2;
  p.bench_n = 3;
  p.clear_n = 2;
  p.encounter_n = 3;
  p.lineloss_n = 3;
  p.power_n = 1;
  p.ablation_n = 1;
  p.robustness_nominal_n = 1;
  p.robustness_sweep_n = 1;
  p.robustness_joint_n = 2;
  p.robustness_sweep_points = 2;
  p.robustness_sweep_keys = {"motor_gain.left"};
  p.robustness_pwms = {200};  // the quickest laps
  return p;
}

std::string configs_dir() { return std::string(LM_SOURCE_DIR) + "/sim/configs"; }

ConfigRef resolve_config(const std::string& name) {
  if (name == "tuned" || name == "paper") return ConfigRef{name, name};
  if (name.find('/') != std::string::npos || (name.size() > 5 && name.substr(name.size() - 5) == ".json")) {
    if (!file_exists(name)) throw SimError("--config: no such file '" + name + "'");
    twin::load_run_config(name);  // a broken file is one error now, not one per trial
    return ConfigRef{stem(name), name};
  }
  const std::string path = configs_dir() + "/" + name + ".json";
  if (!file_exists(path))
    throw SimError("--config: '" + name + "' is neither a preset (tuned, paper), a file in " + configs_dir() +
                   ", nor a JSON file");
  twin::load_run_config(path);
  return ConfigRef{name, path};
}

const Group* Plan::find(const std::string& name) const {
  for (const Group& g : groups)
    if (g.name == name) return &g;
  return nullptr;
}

uint32_t trial_seed(uint32_t base_seed, size_t i) { return base_seed * 1000u + static_cast<uint32_t>(i); }

const std::vector<std::string>& experiment_names() {
  static const std::vector<std::string> names = {"tracking", "speed",    "obstacle",   "fsm", "power",
                                                 "ablation", "pictures", "robustness", "all"};
  return names;
}

namespace {

using Changes = std::function<std::string(const ParamDump&, const ParamDump&)>;

// A description that names no setting.
Changes words(const std::string& text) {
  return [text](const ParamDump&, const ParamDump&) { return text; };
}

// "100, 10, 10": Kp, Ki, Kd
std::string gains(const ParamDump& d) {
  return param_value(d, "kp") + ", " + param_value(d, "ki") + ", " + param_value(d, "kd");
}

}  // namespace

const std::vector<Ablation>& ablations() {
  using D = const ParamDump&;
  static const std::vector<Ablation> list = {
      {"paper-steer", "tracking", words("paper + the sign fixed")},
      {"paper-steer-median", "tracking",
       [](D a, D) { return "paper + sign + " + param_value(a, "samples") + " samples per tick"; }},
      {"paper-steer-median-weighted", "tracking",
       [](D a, D) { return "paper + sign + " + param_value(a, "samples") + " samples + weighted line position"; }},
      {"paper-steer-median-weighted-gains", "tracking",
       [](D a, D) { return "paper + sign + " + param_value(a, "samples") + " samples + weighted + tuned gains"; }},
      {"tuned-samples-1", "tracking",
       [](D a, D t) { return "samples " + param_value(a, "samples") + " (paper) instead of " + param_value(t, "samples"); }},
      {"tuned-binary", "tracking",
       [](D a, D t) {
         return param_text(a, "line_mode") + " sensors (paper) instead of " + param_text(t, "line_mode");
       }},
      {"tuned-steer-away", "tracking", words("the printed sign (paper)")},
      {"tuned-paper-gains", "tracking",
       [](D a, D t) {
         return "Kp " + param_value(a, "kp") + ", Ki " + param_value(a, "ki") + ", Kd " + param_value(a, "kd") +
                " (paper) instead of " + gains(t);
       }},
      {"tuned-no-cond-int", "tracking", words("no conditional integration (paper)")},
      {"tuned-no-turn-slow", "tracking", words("no turn slow-down (paper)")},
      {"tuned-obstacle-200", "encounter",
       [](D a, D t) {
         return "obstacle threshold " + param_cm(a, "obstacle_mm") + " (paper) instead of " + param_cm(t, "obstacle_mm");
       }},
      {"tuned-no-forgive", "encounter", words("a missing echo breaks the debounce (paper)")},
      {"tuned-paper-avoid", "encounter",
       [](D a, D) { return "the printed manoeuvre: reverse " + param_cm(a, "reverse_mm") + ", turn left " + param_value(a, "turn_deg") +
                " deg, forward " + param_cm(a, "aside_mm") + ", no turn back, no pass"; }},
      {"tuned-paper-spiral", "encounter",
       [](D a, D t) {
         return "recovery spiral " + param_cm_range(a, "spiral0_mm", "spiral_mm") + " (paper) instead of " +
                param_cm_range(t, "spiral0_mm", "spiral_mm");
       }},
      {"tuned-paper-fsm", "encounter", words("every obstacle/avoid/recover/search value as printed")},
      {"tuned-no-search-timeout", "lineloss-unrecoverable", words("search spins forever (paper)")},
  };
  return list;
}

Plan plan_experiment(const std::string& experiment, const Protocol& p, const std::vector<ConfigRef>& configs,
                     const std::string& elf, uint32_t base_seed, const std::string& robot_json) {
  bool known = false;
  for (const std::string& n : experiment_names()) known = known || n == experiment;
  if (!known) {
    std::string list;
    for (const std::string& n : experiment_names()) list += (list.empty() ? "" : ", ") + n;
    throw SimError("unknown experiment '" + experiment + "' (expected one of " + list + ")");
  }
  Builder b{p, elf, base_seed, robot_json, {}};
  const bool all = experiment == "all";
  for (const ConfigRef& c : configs) {
    if (all || experiment == "tracking") b.tracking(c);
    if (all || experiment == "speed") b.speed(c);
    if (all || experiment == "obstacle") b.obstacle(c);
    if (all || experiment == "fsm") b.fsm(c);
    if (all || experiment == "power") b.power(c);
    if (all || experiment == "pictures") b.pictures(c);
  }
  if (all || experiment == "fsm") {  // Table VII once more with the paper's manoeuvre on working line following
    const ConfigRef f = resolve_config("tuned-paper-fsm");
    b.add("fsm", f, "encounter", b.encounter(f), p.encounter_n);
  }
  if (all || experiment == "ablation") b.ablation();
  if (all || experiment == "robustness") {
    for (const ConfigRef& c : configs)
      if (c.label != "paper" || configs.size() == 1) add_robustness(b.plan, p, c, elf, base_seed);
  }
  if (all || experiment == "pictures") {
    const ConfigRef f = resolve_config("tuned-paper-fsm");
    TrialSpec e = b.encounter(f);
    e.trace_every_s = kTraceEveryS;
    b.add("pictures", f, "encounter", e, 1);
  }
  return b.plan;
}

}  // namespace lmsim::experiment
