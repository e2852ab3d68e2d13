// docs/results.md: the robustness section (`lmsim experiment robustness`,
// robustness.h; report_md_util.h). Every figure is read from the results;
// the targets are issue 13's, the error bounds the paper's Table V.
#include <algorithm>
#include <cmath>

#include "sim/experiment/paper_values.h"
#include "sim/experiment/report_md_util.h"
#include "sim/world/robot_envelope.h"

namespace lmsim::experiment::md {
namespace {

const RobustnessCell* cell(const std::vector<RobustnessCell>& cells, const std::string& track, int pwm) {
  for (const RobustnessCell& c : cells)
    if (c.track == track && c.pwm == pwm) return &c;
  return nullptr;
}

// Table V's mean error at a base PWM, NaN where it has no row (255).
double paper_error_cm(int pwm) {
  for (const auto& row : paper::kSpeed)
    if (row.pwm == pwm) return row.mean_cm;
  return NAN;
}

std::string completion(const RobustnessCell& c) {
  return frac(c.completed, c.trials) + (c.trials ? " (" + pct(100.0 * c.completed / c.trials) + ")" : "");
}

std::string ends(const RobustnessCell& c) {
  std::string out;
  for (const auto& [reason, n] : c.end_reasons) out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + reason;
  if (c.ran < c.trials) out += (out.empty() ? "" : ", ") + std::to_string(c.trials - c.ran) + " could not run";
  return out.empty() ? "-" : out;
}

void cells_table(Doc& d, const Robustness& r, const std::string& robots, const std::vector<RobustnessCell>& cells) {
  d << "| robots | track | base PWM | completed | passed the box | mean error (cm) | Table V error (cm) | lap (s) | "
       "fastest lap (s) | how the others ended |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& track : r.tracks)
    for (int pwm : r.pwms) {
      const RobustnessCell* c = cell(cells, track, pwm);
      if (!c) continue;
      const bool box = track == "paper";
      d << "| " << robots << " | " << (box ? "paper, with its box" : track) << " | " << pwm << " | " << completion(*c)
        << " | " << (box ? frac(c->passed_box, c->trials) : std::string("-")) << " | " << mean(c->error_cm) << " | "
        << (std::isnan(paper_error_cm(pwm)) ? std::string("-") : fixed(paper_error_cm(pwm), 2)) << " | "
        << mean(c->lap_s, 1) << " | " << (c->lap_s.n ? fixed(c->lap_s.min, 1) : std::string("-")) << " | " << ends(*c)
        << " |\n";
    }
  d << "\n";
}

// One row per swept robot: its completions per track and PWM.
void sweep_table(Doc& d, const Robustness& r) {
  if (r.sweep.empty()) return;
  d << "**One parameter at a time** (n = " << r.sweep_n
    << " per cell, the rest of the robot nominal; completed of the trials, and on the paper track how many got past "
       "the box):\n\n| parameter | value |";
  for (const std::string& track : r.tracks)
    for (int pwm : r.pwms) d << " " << track << " " << pwm << " |";
  d << "\n|---|---|";
  for (size_t i = 0; i < r.tracks.size() * r.pwms.size(); ++i) d << "---|";
  d << "\n";
  for (const RobustnessRobot& robot : r.sweep) {
    const world::EnvelopeParam* e = world::envelope_param(robot.param);
    d << "| `" << robot.param << "` | " << num(robot.value) << (e && !e->unit.empty() ? " " + e->unit : "") << " |";
    for (const std::string& track : r.tracks)
      for (int pwm : r.pwms) {
        const RobustnessCell* c = cell(robot.cells, track, pwm);
        if (!c) {
          d << " - |";
          continue;
        }
        const bool all = c->completed == c->trials;
        d << " " << (all ? "" : "**") << frac(c->completed, c->trials) << (all ? "" : "**");
        if (track == "paper") d << " (box " << frac(c->passed_box, c->trials) << ")";
        d << " |";
      }
    d << "\n";
  }
  d << "\n";
}

// Issue 13's targets against what was measured, both ways written out.
void targets(Doc& d, const Robustness& r) {
  d << "**Against the targets** (issue 13):\n\n";
  std::string met, short_of;
  for (int pwm : r.pwms)
    if (const RobustnessCell* c = cell(r.nominal, "paper", pwm)) {
      std::string& list = c->completed == c->trials ? met : short_of;
      list += (list.empty() ? "" : ", ") + std::string("PWM ") + std::to_string(pwm) + " " + frac(c->completed, c->trials);
    }
  d << "- nominal robot, 100 % of the paper track with its box at every base PWM: "
    << (short_of.empty() ? "met (" + met + ")" : "**not met** at " + short_of + (met.empty() ? "" : " (met at " + met + ")"))
    << ".\n";
  for (const auto& [pwm, goal] : std::vector<std::pair<int, double>>{{150, 98}, {200, 95}}) {
    const RobustnessCell* c = cell(r.joint, "paper", pwm);
    if (!c || !c->trials) continue;
    const double got = 100.0 * c->completed / c->trials;
    d << "- joint envelope (n = " << c->trials << "), >= " << pct(goal) << " at PWM " << pwm << ": "
      << (got >= goal ? "met" : "**not met**") << " (" << pct(got, 1) << ")"
      << (c->trials < 200 ? "; n is below the 200 the target asks for" : "") << ".\n";
  }
  std::string over;
  for (int pwm : r.pwms) {
    const double bound = paper_error_cm(pwm);
    if (std::isnan(bound)) continue;
    for (const auto* cells : {&r.nominal, &r.joint})
      if (const RobustnessCell* c = cell(*cells, "paper", pwm); c && c->error_cm.n && c->error_cm.mean > bound)
        over += (over.empty() ? "" : ", ") + std::string(cells == &r.nominal ? "nominal" : "joint") + " PWM " +
                std::to_string(pwm) + " " + fixed(c->error_cm.mean, 2) + " cm > " + fixed(bound, 2);
  }
  d << "- mean tracking error no higher than Table V's at each PWM (paper track; Table V has no PWM 255 row): "
    << (over.empty() ? std::string("met") : "**not met**: " + over) << ".\n";
  double fastest = NAN;
  int at = 0;
  for (const RobustnessCell& c : r.nominal)
    if (c.track == "paper" && c.lap_s.n && !(c.lap_s.mean >= fastest)) fastest = c.lap_s.mean, at = c.pwm;
  if (!std::isnan(fastest))
    d << "- fastest lap of the paper track (nominal robot, mean of the completed laps): " << fixed(fastest, 1)
      << " s at PWM " << at << " (aim: <= 35 s; " << (fastest <= 35 ? "met" : "**not met**") << ").\n";
  d << "\n";
}

}  // namespace

void robustness_section(Doc& d, const ExperimentResults& r) {
  if (r.robustness.empty()) return;
  d << "## Robustness - every LineMaster, at every speed\n\n";
  d << "`lmsim experiment robustness`: robots other than the nominal one, each following the README's procedure "
       "(`cal auto` on a straight calibration mat, `save`, then at the start `set base_pwm`, `go`; calibrated once per "
       "robot and booted from its saved EEPROM for each run), on the paper track with its box and on `curves15`. The "
       "robots are drawn from the envelope of [docs/twin.md](twin.md#describe-your-robot): the nominal robot, each "
       "parameter swept alone over its range, and a joint draw with every parameter uniform in its range at once. Every "
       "trial adds the usual per-trial spread around its robot (sensor levels, +-3 % motors, start pose, noise, "
       "ambient light).\n\n";
  for (const std::string& config : configs_of(r.robustness)) {
    const Robustness& x = r.robustness.at(config);
    if (r.robustness.size() > 1) d << "### `" << config << "`\n\n";
    cells_table(d, x, "nominal (n = " + std::to_string(x.nominal_n) + ")", x.nominal);
    cells_table(d, x, "joint envelope (n = " + std::to_string(x.joint_n) + ")", x.joint);
    targets(d, x);
    sweep_table(d, x);
  }
  d.figure("robustness.png", "completion and tracking error against base PWM, nominal robot and the joint envelope");
}

}  // namespace lmsim::experiment::md
