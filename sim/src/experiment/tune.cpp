#include "sim/experiment/tune.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "core/ziegler_nichols.h"
#include "sim/experiment/analysis.h"
#include "sim/experiment/paper_values.h"
#include "sim/experiment/tracks.h"

namespace lmsim::experiment {
namespace {

constexpr const char* kLost = "lost the line";

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  std::string s = b;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

// tune/<config>/<variant>: kp<Kp> for the sweep, the gain set's name for the check on the course.
std::string group_name(const TuneOptions& o, const std::string& variant) { return "tune/" + o.config.label + "/" + variant; }

// The firmware's ranges (firmware/params.cpp): kp, ki 0..1000, kd 0..100.
double clamp_gain(double v, double hi) { return std::min(std::max(v, 0.0), hi); }

}  // namespace

TuneOptions default_tune_options(bool quick) {
  TuneOptions o;
  const double ratio = quick ? 2.0 : std::pow(2.0, 0.25);
  for (double kp = 2; kp < 400; kp *= ratio) o.kp_grid.push_back(std::round(kp * 10) / 10);
  o.seeds = quick ? 1 : 3;
  o.verify_n = quick ? 1 : 10;
  return o;
}

namespace {

// A trial of the tune configuration with the PID at the tune's base PWM.
TrialSpec tune_spec(const TuneOptions& o, const std::string& track_json, std::vector<std::string> commands) {
  TrialSpec s;
  s.elf = o.elf;
  s.config = o.config.path;
  s.controller = "pid";
  s.base_pwm = o.base_pwm;
  s.track_json = track_json;
  s.robot_json = o.robot_json;
  s.commands = std::move(commands);
  return s;
}

// n robots (seeds trial_seed(base_seed, 0..n-1)) running spec, as group tune/<config>/<variant>.
Group tune_group(const TuneOptions& o, const std::string& variant, const TrialSpec& spec, int n) {
  Group g;
  g.experiment = "tune";
  g.config = o.config.label;
  g.variant = variant;
  g.name = group_name(o, variant);
  for (int i = 0; i < n; ++i) {
    TrialSpec s = spec;
    s.seed = trial_seed(o.base_seed, static_cast<size_t>(i));
    g.trials.push_back(s);
  }
  return g;
}

}  // namespace

Plan tune_sweep_plan(const TuneOptions& o) {
  Plan plan;
  for (double kp : o.kp_grid) {
    TrialSpec s = tune_spec(o, long_straight_track_json(o.straight_cm), {"set ki 0", "set kd 0", "set kp " + number(kp)});
    s.start_lateral_cm = o.start_offset_cm;
    s.oscillation_skip_s = o.skip_s;
    s.max_time_s = 3.0 * o.straight_cm / 100 / 0.3 + 10;
    plan.groups.push_back(tune_group(o, "kp" + number(kp), s, o.seeds));
  }
  return plan;
}

std::vector<TunePoint> tune_points(const Plan& sweep, const Results& res) {
  std::vector<TunePoint> out;
  for (const Group& g : sweep.groups) {
    TunePoint p;
    p.kp = std::atof(g.variant.c_str() + 2);
    const auto it = res.find(g.name);
    if (it == res.end()) continue;
    bool all_sustained = true;
    std::string other;
    for (const TrialRecord& r : it->second) {
      ++p.seeds;
      const bool on_line = r.ok && r.completed && r.line_lost_events == 0;
      if (!on_line) {
        other = kLost;
        all_sustained = false;
        continue;
      }
      ++p.on_line;
      p.period_s += r.oscillation.period_s;
      p.amplitude_cm += r.oscillation.amplitude_cm;
      p.error_mean_cm += r.error_mean_cm;
      if (r.oscillation.verdict != Verdict::Sustained) {
        all_sustained = false;
        if (other.empty()) other = verdict_name(r.oscillation.verdict);
      }
    }
    if (p.on_line > 0) {
      p.period_s /= p.on_line;
      p.amplitude_cm /= p.on_line;
      p.error_mean_cm /= p.on_line;
    }
    p.verdict = all_sustained && p.seeds > 0 ? verdict_name(Verdict::Sustained) : other;
    out.push_back(p);
  }
  return out;
}

TuneFinding find_ultimate(const std::vector<TunePoint>& points) {
  TuneFinding f;
  f.points = points;
  const std::string sustained = verdict_name(Verdict::Sustained);
  size_t i = 0;
  while (i < points.size() && points[i].verdict != sustained) ++i;
  if (i == points.size()) return f;
  f.found = true;
  f.ku_first = points[i].kp;
  f.tu_first_s = points[i].period_s;
  // The edge: the last Kp that keeps every robot on the line before one that
  // loses it (a growing oscillation ends that way on a 2 cm line).
  auto unstable = [](const TunePoint& p) { return p.verdict == kLost; };
  size_t j = i;
  while (j + 1 < points.size() && !unstable(points[j + 1])) ++j;
  f.ku_edge = points[j].kp;
  f.tu_edge_s = points[j].period_s;
  f.edge_found = j + 1 < points.size();
  f.edge_reason = f.edge_found ? "at Kp " + number(points[j + 1].kp) + ": " + points[j + 1].verdict
                               : "still on the line at the end of the grid";
  return f;
}

std::vector<GainSet> gain_sets(const TuneFinding& f, const ParamDump& shipped) {
  std::vector<GainSet> s;
  auto zn = [&s](const std::string& name, double ku, double tu, const std::string& source) {
    const lm::PidGains g = lm::ziegler_nichols_classic(static_cast<int32_t>(std::lround(ku * 1000)),
                                                       static_cast<int32_t>(std::lround(tu * 1000)));
    s.push_back(GainSet{name, clamp_gain(g.kp_milli / 1000.0, 1000), clamp_gain(g.ki_milli / 1000.0, 1000),
                        clamp_gain(g.kd_milli / 1000.0, 100), source});
  };
  if (f.found) {
    zn("zn-first", f.ku_first, f.tu_first_s, "classic ZN from the first sustained Kp");
    if (f.ku_edge != f.ku_first) zn("zn-edge", f.ku_edge, f.tu_edge_s, "classic ZN from the stability edge");
  }
  s.push_back(GainSet{"paper-zn", paper::kZnKp, paper::kZnKi, paper::kZnKd, "the paper's ZN gains"});
  s.push_back(GainSet{"paper-fine", paper::kFineKp, paper::kFineKi, paper::kFineKd, "the paper's fine-tuned gains"});
  s.push_back(GainSet{"shipped", param_number(shipped, "kp"), param_number(shipped, "ki"), param_number(shipped, "kd"),
                      "the tuned default"});
  return s;
}

Plan tune_verify_plan(const TuneOptions& o, const std::vector<GainSet>& sets) {
  Plan plan;
  for (const GainSet& gs : sets) {
    TrialSpec s = tune_spec(o, course_track_json(),
                            {"set kp " + number(gs.kp), "set ki " + number(gs.ki), "set kd " + number(gs.kd)});
    s.straight_from_cm = kCourseStraightFromCm;
    s.straight_to_cm = kCourseStraightToCm;
    plan.groups.push_back(tune_group(o, gs.name, s, o.verify_n));
  }
  return plan;
}

Tune tune_result(const TuneOptions& o, const TuneFinding& f, const std::vector<GainSet>& sets, const Plan& verify,
                 const Results& res) {
  Tune t;
  t.config = o.config.label;
  t.base_pwm = o.base_pwm;
  t.straight_cm = o.straight_cm;
  t.seeds = o.seeds;
  t.skip_s = o.skip_s;
  t.points = f.points;
  t.found = f.found;
  t.ku_first = f.ku_first;
  t.tu_first_s = f.tu_first_s;
  t.edge_found = f.edge_found;
  t.ku_edge = f.ku_edge;
  t.tu_edge_s = f.tu_edge_s;
  t.edge_reason = f.edge_reason;
  t.paper = TunePaper{paper::kKu, paper::kTuS};
  for (const GainSet& g : sets) {
    TunedGains row{g.name, g.kp, g.ki, g.kd, g.source, std::nullopt};
    if (const Group* grp = verify.find(group_name(o, g.name))) {
      const auto it = res.find(grp->name);
      if (it != res.end()) row.course = analyze_course(it->second);
    }
    t.gains.push_back(row);
  }
  return t;
}

}  // namespace lmsim::experiment
