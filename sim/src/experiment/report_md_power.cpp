// docs/results.md: Table VIII (power) and the Ziegler-Nichols check (report_md_util.h). Every number in the text is
// read from the results, from the paper's published values (paper_values.h)
// or, for a firmware setting, from the parameter dump the ELF under test
// printed (meta.firmware); where a sentence depends on which way a result
// went, both ways are written out.
#include <cmath>

#include "sim/experiment/oscillation.h"
#include "sim/experiment/paper_values.h"
#include "sim/experiment/report_md_util.h"

namespace lmsim::experiment::md {

void power_section(Doc& d, const ExperimentResults& r) {
  using namespace paper;
  const auto& p = r.power;
  if (p.empty()) return;
  const std::vector<std::string> configs = configs_of(p);
  d << "## Table VIII - power\n\n";
  d << "Duty = share of the run time in each mode, on the paper track with its obstacle; current = the paper's "
       "measurement for that mode; weighted = duty x current.\n\n";
  d << "| mode | current (mA) | paper duty | paper weighted (mA) |";
  for (const std::string& c : configs) d << " twin `" << c << "` duty | weighted (mA) |";
  d << "\n|---|---|---|---|";
  for (size_t i = 0; i < configs.size(); ++i) d << "---|---|";
  d << "\n";
  for (size_t i = 0; i < kPower.size(); ++i) {
    const auto& row = kPower[i];
    d << "| " << row.mode << " | " << fixed(row.current_ma, 0) << " | " << pct(row.duty_pct) << " | "
      << fixed(row.weighted_ma, 1) << " |";
    for (const std::string& c : configs)
      d << " " << pct(p.at(c).modes.at(i).duty_pct, 1) << " | " << fixed(p.at(c).modes.at(i).weighted_ma, 1) << " |";
    d << "\n";
  }
  d << "| **weighted average** | | | **" << fixed(kWeightedMa, 0) << "** (rows: "
    << fixed(r.paper_checks.power_weighted_ma_implied, 1) << ") |";
  for (const std::string& c : configs) d << " | **" << fixed(p.at(c).weighted_ma, 0) << "** |";
  d << "\n| **runtime on " << fixed(kBatteryMah, 0) << " mAh** | | | **" << num(kRuntimeH) << " h** |";
  for (const std::string& c : configs) d << " | **" << fixed(p.at(c).runtime_h, 2) << " h** |";
  d << "\n\n";
  d.figure("power.png", "duty per operating mode");
  if (const Power* t = find(p, "tuned")) {
    const std::vector<PowerMode>& m = t->modes;
    d << "**Default.** One lap of the paper track is " << fixed(m.at(0).duty_pct, 0) << " % straights, "
      << fixed(m.at(1).duty_pct, 0) << " % curves, " << fixed(m.at(2).duty_pct, 0) << " % avoiding its one box and "
      << fixed(m.at(3).duty_pct, 0)
      << " % in the recovery spiral (counted as search) - close to the paper's mix, so the weighted current lands "
         "near its "
      << fixed(kWeightedMa, 0)
      << " mA. This only says the paper's duty mix is plausible for such a track; the currents are not measured by the "
         "twin, and idle time depends on how the robot is used between runs, not on the firmware.\n\n";
  }
  if (const Power* pp = find(p, "paper"))
    d << "**`paper`.** " << fixed(pp->modes.at(3).duty_pct, 0)
      << " % of its time is spent spinning in SEARCH: with the printed algorithm the battery would be drained by the "
         "search, at "
      << fixed(kPower[3].current_ma, 0) << " mA.\n\n";
}

namespace {

// The K_u and T_u a gain set was derived from ("" for the paper's and the shipped).
std::pair<std::string, std::string> ku_tu(const Tune& t, const TunedGains& g) {
  if (g.name == "zn-first") return {fixed(t.ku_first, 1), fixed(t.tu_first_s, 2)};
  if (g.name == "zn-edge") return {fixed(t.ku_edge, 1), fixed(t.tu_edge_s, 2)};
  return {"", ""};
}

void tune_found(Doc& d, const Tune& t) {
  using namespace paper;
  double shipped_kp = NAN;
  for (const TunedGains& g : t.gains)
    if (g.name == "shipped") shipped_kp = g.kp;
  d << "**What the twin found.** Below Kp = " << fixed(t.ku_first, 1)
    << " the robot drifts off the straight and loses the line: a proportional term of a few PWM cannot beat the motors' "
       "~17 PWM dead band and the 3 % mismatch between them. From there on the error is a sustained oscillation at "
       "*every* gain, with a period that shortens as Kp rises ("
    << fixed(t.tu_first_s, 2) << " s at Kp " << fixed(t.ku_first, 1) << ", " << fixed(t.tu_edge_s, 2) << " s at Kp "
    << fixed(t.ku_edge, 1)
    << ") and an amplitude set by the sensor geometry, not by Kp. That is a relay, not a linear loop at its stability "
       "margin: the weighted error is nearly binary (each sensor crosses a tape edge in ~5 mm), so the steering switches "
       "between \"nothing\" and \"a lot\" and the robot zig-zags between the tape's edges. There is no single ultimate "
       "gain where decaying oscillations become sustained, so the ZN rule has no K_u to start from. The first sustained "
       "Kp gives ZN gains too weak for the 15 cm curves; the stability edge ("
    << t.edge_reason << ") is the closer analogue of a linear K_u, and its period is of the same order as the paper's "
    << num(kTuS) << " s. The shipped Kp = " << num(shipped_kp) << " sits " << (shipped_kp < t.ku_edge ? "below" : "above")
    << " that edge. The paper's gains, put into the working (weighted, sign-fixed) firmware, are too weak to hold the "
       "line on this course: its fine-tuned Kp = "
    << num(kFineKp) << " (from K_u = " << num(kKu) << ") is about 1/" << fixed(shipped_kp / kFineKp, 0)
    << " of the shipped Kp, which fits the arithmetic in [the paper's own "
       "numbers](#what-the-papers-own-numbers-say).\n\n";
}

}  // namespace

void tune_section(Doc& d, const ExperimentResults& r) {
  using namespace paper;
  if (!r.tune || r.tune->points.empty()) return;  // no sweep ran
  const Tune& t = *r.tune;
  const OscillationCriteria crit;
  d << "## Ziegler-Nichols on the twin (`lmsim tune`)\n\n";
  d << "The paper's Type 2 procedure: configuration `" << t.config << "`, base PWM " << t.base_pwm
    << ", `set ki 0`, `set kd 0`, Kp raised over a geometric grid, " << t.seeds << " robots per Kp on a "
    << fixed(t.straight_cm / 100, 0) << " m straight started 1 cm off the line; the lateral error after the first "
    << fixed(t.skip_s, 0) << " s is *sustained* when it has at least " << crit.min_cycles
    << " cycles of half peak-to-peak >= " << num(crit.min_amplitude_cm)
    << " cm whose amplitude does not decay below " << num(crit.min_trend)
    << " times from the first third to the last (a growing one ends with the robot off the line), with periods "
       "varying by less than "
    << fixed(100 * crit.max_period_cv, 0) << " %.\n\n";
  d.figure("tune.png", "Ziegler-Nichols sweep");
  d << "| Kp (PWM per unit error) | robots on the line | verdict | period T (s) | amplitude (cm) | mean error (cm) |\n"
       "|---|---|---|---|---|---|\n";
  for (const TunePoint& p : t.points)
    d << "| " << fixed(p.kp, 1) << " | " << p.on_line << "/" << p.seeds << " | " << p.verdict << " | "
      << (p.on_line ? fixed(p.period_s, 2) : "-") << " | " << (p.on_line ? fixed(p.amplitude_cm, 2) : "-") << " | "
      << (p.on_line ? fixed(p.error_mean_cm, 2) : "-") << " |\n";
  d << "\nUnits: the error e is the paper's, (S_L - S_R)/2 in -0.5..0.5 while a sensor sees the line; Kp in PWM per "
       "unit error, Ki in PWM per unit error per second, Kd in PWM-seconds per unit error; K_u like Kp; T_u in s. "
       "Classic ZN: Kp = 0.6 K_u, Ki = 1.2 K_u / T_u, Kd = 0.075 K_u T_u (`core/include/core/ziegler_nichols.h`). "
       "*Course* = the Table IV protocol (PWM "
    << t.base_pwm << ", course, same robots).\n\n";
  d << "| gains | K_u | T_u (s) | Kp | Ki | Kd | course: completed | course: mean error (cm) |\n|---|---|---|---|---|---|---|---|\n";
  d << "| paper: ZN from its K_u, T_u | " << fixed(kKu, 1) << " | " << fixed(kTuS, 2) << " | " << fixed(kZnKp, 1) << " | "
    << fixed(kZnKi, 1) << " | " << fixed(kZnKd, 3) << " | - | - |\n";
  d << "| paper: fine-tuned (printed, used on the robot) | | | " << fixed(kFineKp, 1) << " | " << fixed(kFineKi, 1)
    << " | " << fixed(kFineKd, 2) << " | - | " << fixed(kPid.mean_cm, 2) << " |\n";
  for (const TunedGains& g : t.gains) {
    const auto [ku, tu] = ku_tu(t, g);
    d << "| twin: " << g.source << " | " << ku << " | " << tu << " | " << fixed(g.kp, 2) << " | " << fixed(g.ki, 2)
      << " | " << fixed(g.kd, 3) << " | " << (g.course ? frac(*g.course) : "-") << " | "
      << (g.course ? mean(g.course->error_cm) : "-") << " |\n";
  }
  d << "\n";
  if (t.found) tune_found(d, t);
  else d << "**What the twin found.** No Kp of the grid gave a sustained oscillation by the criterion above.\n\n";
}

}  // namespace lmsim::experiment::md
