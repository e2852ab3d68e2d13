#include "sim/experiment/robustness.h"

#include <cmath>

#include "sim/experiment/tracks.h"
#include "sim/world/track.h"
#include "sim/world/track_spec.h"

namespace lmsim::experiment {
namespace {

std::string group_variant(const std::string& robot, const std::string& track, int pwm) {
  return robot + "/" + track + "/pwm" + std::to_string(pwm);
}

// Robots (one per trial) on every track and PWM of the protocol; robot_of(i)
// gives trial i's build (seeds trial_seed(base_seed, i)).
template <class RobotOf>
void add_robot_groups(Plan& plan, const Protocol& p, const ConfigRef& c, const std::string& elf, uint32_t base_seed,
                      const std::string& robot, int n, RobotOf robot_of) {
  for (const std::string& track : robustness_tracks()) {
    for (int pwm : p.robustness_pwms) {
      Group g;
      g.experiment = "robustness";
      g.config = c.label;
      g.variant = group_variant(robot, track, pwm);
      g.name = g.experiment + "/" + g.config + "/" + g.variant;
      for (int i = 0; i < n; ++i) {
        TrialSpec s;
        s.elf = elf;
        s.config = c.path;
        s.seed = trial_seed(base_seed, static_cast<size_t>(i));
        s.base_pwm = pwm;
        const world::Build b = robot_of(s.seed);
        s.robot_json = world::robot_json_text(b.robot);
        s.track_json = robustness_track_json(track, b.line_width_cm);
        g.trials.push_back(s);
      }
      plan.groups.push_back(std::move(g));
    }
  }
}

const std::vector<TrialRecord>& group_of(const Results& res, const std::string& name) {
  static const std::vector<TrialRecord> none;
  const auto it = res.find(name);
  return it == res.end() ? none : it->second;
}

std::vector<RobustnessCell> cells(const Protocol& p, const std::string& config, const std::string& robot,
                                  const Results& res) {
  std::vector<RobustnessCell> out;
  for (const std::string& track : robustness_tracks())
    for (int pwm : p.robustness_pwms)
      out.push_back(analyze_robustness_cell(
          track, pwm, group_of(res, "robustness/" + config + "/" + group_variant(robot, track, pwm))));
  return out;
}

// "stuck (no progress for 30 s, state SEARCH)" -> "stuck": the kind of ending.
std::string end_kind(const std::string& reason) {
  const size_t cut = reason.find(" (");
  return cut == std::string::npos ? reason : reason.substr(0, cut);
}

std::vector<const world::EnvelopeParam*> swept(const Protocol& p) {
  std::vector<const world::EnvelopeParam*> out;
  for (const world::EnvelopeParam& e : world::envelope()) {
    bool in = p.robustness_sweep_keys.empty();
    for (const std::string& k : p.robustness_sweep_keys) in = in || k == e.key;
    if (in) out.push_back(&e);
  }
  return out;
}

}  // namespace

const std::vector<std::string>& robustness_tracks() {
  static const std::vector<std::string> tracks = {"paper", "curves15"};
  return tracks;
}

std::string robustness_track_json(const std::string& track, double line_width_cm) {
  world::TrackSpec t = world::Track::builtin(track).spec();
  t.line_width_cm = line_width_cm;
  return world::track_json_text(t);
}

std::vector<double> sweep_values(const world::EnvelopeParam& p, int points) {
  std::vector<double> out;
  for (int k = 0; k < points; ++k) {
    const double v = points == 1 ? p.lo : p.lo + (p.hi - p.lo) * k / (points - 1);
    const double clean = std::round(v * 1e6) / 1e6;  // 0.925, not 0.92500000000000004
    if (std::fabs(clean - p.nominal) > 1e-9) out.push_back(clean);
  }
  return out;
}

world::Build joint_build(uint32_t seed) {
  std::mt19937 rng(seed ^ 0x2c1b3c6du);  // a stream of its own (the twin's are seed, 4 seed + 1..3)
  return world::draw_build(rng, "joint-" + std::to_string(seed));
}

std::string sweep_robot_name(const world::EnvelopeParam& p, double value) {
  return p.key + "=" + world::format_number(value);
}

void add_robustness(Plan& plan, const Protocol& p, const ConfigRef& c, const std::string& elf, uint32_t base_seed) {
  add_robot_groups(plan, p, c, elf, base_seed, "nominal", p.robustness_nominal_n, [](uint32_t) {
    world::Build b;
    b.robot.name = "nominal";
    return b;
  });
  for (const world::EnvelopeParam* e : swept(p)) {
    for (double v : sweep_values(*e, p.robustness_sweep_points)) {
      const std::string name = sweep_robot_name(*e, v);
      add_robot_groups(plan, p, c, elf, base_seed, name, p.robustness_sweep_n, [e, v, &name](uint32_t) {
        world::Build b;
        b.robot.name = name;
        e->set(b, v);
        return b;
      });
    }
  }
  add_robot_groups(plan, p, c, elf, base_seed, "joint", p.robustness_joint_n, joint_build);
}

RobustnessCell analyze_robustness_cell(const std::string& track, int pwm, const std::vector<TrialRecord>& r) {
  RobustnessCell c;
  c.track = track;
  c.pwm = pwm;
  c.trials = static_cast<int>(r.size());
  std::vector<double> error, lap;
  double progress = 0;
  for (const TrialRecord& t : r) {
    if (!t.ok) continue;
    ++c.ran;
    c.completed += t.completed;
    c.met_box += t.obstacle_met;
    c.passed_box += t.obstacle_avoided;
    if (t.error_frames > 0) error.push_back(t.error_mean_cm);
    if (t.completed) lap.push_back(t.run_time_s);
    else ++c.end_reasons[end_kind(t.end_reason)];
    progress += t.progress_cm / 100;
  }
  c.error_cm = stats::summarize(error);
  c.lap_s = stats::summarize(lap);
  c.progress_m_mean = c.ran ? progress / c.ran : 0;
  return c;
}

Robustness analyze_robustness(const Protocol& p, const std::string& config, const Results& res) {
  Robustness r;
  r.pwms = p.robustness_pwms;
  r.tracks = robustness_tracks();
  r.nominal_n = p.robustness_nominal_n;
  r.sweep_n = p.robustness_sweep_n;
  r.joint_n = p.robustness_joint_n;
  r.nominal = cells(p, config, "nominal", res);
  r.joint = cells(p, config, "joint", res);
  for (const world::EnvelopeParam* e : swept(p))
    for (double v : sweep_values(*e, p.robustness_sweep_points))
      r.sweep.push_back(RobustnessRobot{e->key, v, cells(p, config, sweep_robot_name(*e, v), res)});
  return r;
}

}  // namespace lmsim::experiment
