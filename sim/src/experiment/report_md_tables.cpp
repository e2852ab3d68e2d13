// docs/results.md: the key figures, the parameter differences, the ablations and the
// closing note; the tables are in report_md_tracking.cpp, report_md_sonar.cpp
// and report_md_power.cpp (report_md_util.h). Every number in the text is
// read from the results, from the paper's published values (paper_values.h)
// or, for a firmware setting, from the parameter dump the ELF under test
// printed (meta.firmware); where a sentence depends on which way a result
// went, both ways are written out.
#include <cmath>
#include <iterator>

#include "sim/experiment/paper_values.h"
#include "sim/experiment/protocol.h"
#include "sim/experiment/report_md_util.h"

namespace lmsim::experiment::md {
namespace {

const AblationRow* ablation(const ExperimentResults& r, const std::string& config) {
  for (const AblationRow& a : r.ablation)
    if (a.config == config) return &a;
  return nullptr;
}

std::string gap_text(double cm) { return cm >= 0 ? fixed(cm, 1) + " cm" : std::string("-"); }

// One ablation as a sentence: what reverting it did, against the default on the same robots.
std::string ablation_text(const AblationRow& a) {
  const AblationResult& x = a.result;
  const AblationResult& b = a.baseline;
  const std::string n = std::to_string(x.trials);
  if (a.protocol == "tracking")
    return "course at PWM " + std::to_string(paper::kTrackingPwm) + ": completed " + frac(x.completed, x.trials) +
           " (default " + frac(b.completed, x.trials) + "), mean error " + fixed(x.error_mean_cm, 2) + " cm (default " +
           fixed(b.error_mean_cm, 2) + "), " + fixed(x.progress_m_mean, 1) + " m along the line on average (default " +
           fixed(b.progress_m_mean, 1) + ")";
  if (a.protocol == "encounter")
    return "box encounters: got past " + frac(x.avoided, x.trials) + " (default " + frac(b.avoided, x.trials) +
           "), touched the box in " + std::to_string(x.contact) + " (default " + std::to_string(b.contact) + "), braked " +
           gap_text(x.stop_gap_cm_mean) + " from it (default " + gap_text(b.stop_gap_cm_mean) + ")";
  return "a corner it cannot recover from (" + num(Protocol::full().hairpin_lost_deg) + " deg): stopped by itself in " + frac(x.gave_up, x.trials) + " (default " +
         frac(b.gave_up, x.trials) + "), " + fixed(x.search_s_mean, 0) + " s spinning (default " +
         fixed(b.search_s_mean, 0) + " s, " + fixed(b.search_mah_mean, 1) + " mAh) before the run ended";
}

// Why each shipped value differs from the paper's, quoting the two parameter
// dumps (p: `paper`, t: `tuned`) for every setting it names.
using D = const ParamDump&;
struct Difference {
  const char* param;
  std::string (*why)(D p, D t);
  const char* ablation;  // config in sim/configs that reverts it
};

double ms(D d, const char* name) { return param_number(d, name); }

const std::vector<Difference>& differences() {
  static const std::vector<Difference> d = {
      {"samples",
       [](D p, D t) {
         const double tick = ms(p, "tick_ms"), n = param_number(t, "samples");  // at the paper's tick
         return "all " + words(n) + " samples of the median are taken within the tick: the paper's " +
                words(param_number(p, "samples")) + " sample per tick makes the " + num(n) + "-sample median a " +
                num(n * tick) + " ms window that lags the line by " + num((n - 1) / 2 * tick) +
                " ms and erases a glimpse of it shorter than " + num((n + 1) / 2 * tick) + " ms";
       },
       "tuned-samples-1"},
      {"line_mode",
       [](D, D) {
         return std::string("with 3 cm sensor spacing and 2 cm tape, a centred robot sees white on both sensors: the "
                            "binary rule calls that lost. The weighted mode calibrates each sensor 0..1000 and "
                            "remembers which side the line went");
       },
       "tuned-binary"},
      {"steer",
       [](D, D) {
         return std::string("e > 0 means the line is to the left; v_L = base + u then speeds up the left wheel and turns "
                            "away");
       },
       "tuned-steer-away"},
      {"kp",
       [](D p, D) {
         return "in PWM per unit error: " + param_value(p, "kp") + " x 0.5 = " + num(param_number(p, "kp") * 0.5) +
                " PWM is below the motors' ~17 PWM dead band";
       },
       "tuned-paper-gains"},
      {"ki",
       [](D p, D) { return "scaled with Kp (the integral clamp stays at the paper's " + param_value(p, "i_limit") + ")"; },
       "tuned-paper-gains"},
      {"kd",
       [](D, D t) {
         return "damps the swing that the " + num(1000 / ms(t, "tick_ms")) + " Hz loop and the 80 ms motor lag leave";
       },
       "tuned-paper-gains"},
      {"cond_int",
       [](D, D) {
         return std::string("the integrator may shrink but not grow while the output is limited (no wind-up in long "
                            "curves)");
       },
       "tuned-no-cond-int"},
      {"turn_slow",
       [](D, D t) {
         return "the base speed drops in tight turns so the 15 cm radii are possible at PWM " + param_value(t, "base_pwm");
       },
       "tuned-no-turn-slow"},
      {"obstacle_mm",
       [](D p, D t) {
         const double samples = param_number(t, "detect") + param_number(t, "confirm");
         const double v = paper_speed_m_s(param_number(t, "base_pwm"));
         return "stop margin: " + num(samples) + " samples at " + num(v) + " m/s take " +
                fixed(samples * ms(t, "tick_ms") / 1000 * v * 100, 0) + " cm, braking 3 cm more; from " +
                param_cm(p, "obstacle_mm") + " that ends at the box";
       },
       "tuned-obstacle-200"},
      {"forgive",
       [](D, D) {
         return std::string("a robot swinging on the line loses a 10 cm box from the 15 deg cone for a ping; one missing "
                            "echo no longer restarts the count");
       },
       "tuned-no-forgive"},
      {"aside_mm",
       [](D p, D t) {
         return "forward " + param_cm(t, "aside_mm") + ", not " + param_cm(p, "aside_mm") +
                ": the 15 cm chassis must clear a 10 cm box";
       },
       "tuned-paper-avoid"},
      {"return_deg", [](D, D) { return std::string("turn back parallel to the line (the paper turns only once)"); },
       "tuned-paper-avoid"},
      {"pass_mm", [](D, D) { return std::string("drive past the box before curling back"); }, "tuned-paper-avoid"},
      {"spiral0_mm",
       [](D, D) { return std::string("a wide arc meets the line at ~45 degrees instead of circling next to the box"); },
       "tuned-paper-spiral"},
      {"spiral_mm", [](D, D) { return std::string("(the spiral's final radius, with the start radius)"); },
       "tuned-paper-spiral"},
      {"search_ms",
       [](D, D t) {
         return "give up and stop after " + param_s(t, "search_ms") + " instead of spinning until the battery is flat";
       },
       "tuned-no-search-timeout"},
  };
  return d;
}

// A configuration's parameter dump without what is measured on each robot,
// not configured: the calibration (white_l .. black_r) and the robot's
// turn timing and trim (spin_ms, spin_fast_ms, trim, robot_measured).
ParamDump configured(const ParamDump& dump) {
  ParamDump p = dump;
  for (auto it = p.begin(); it != p.end();) {
    const std::string& k = it->first;
    const bool calibration = k.rfind("white_", 0) == 0 || k.rfind("black_", 0) == 0 || k == "spin_ms" ||
                             k == "spin_fast_ms" || k == "trim" || k == "robot_measured";
    it = calibration ? p.erase(it) : std::next(it);
  }
  return p;
}

}  // namespace

void summary(Doc& d, const ExperimentResults& r) {
  using namespace paper;
  d << "## Key figures\n\n";
  const Tracking* tuned = find(r.tracking, "tuned");
  const Tracking* printed = find(r.tracking, "paper");
  if (tuned) {
    d << "- **Tracking at PWM " << kTrackingPwm << "** (Table IV, mean |lateral error| per trial, n = "
      << count(tuned->pid.error_cm) << "): paper **" << fixed(kPid.mean_cm, 2) << " cm** (on-off "
      << fixed(kOnOff.mean_cm, 2) << "); twin, tuned PID **" << mean(tuned->pid.error_cm) << " cm** ("
      << frac(tuned->pid) << " completed), tuned on-off **" << mean(tuned->onoff.error_cm) << " cm** ("
      << frac(tuned->onoff) << ")";
    if (printed)
      d << "; the paper's algorithm as printed **" << mean(printed->pid.error_cm) << " cm over the "
        << fixed(100 * printed->pid.follow_fraction, 1) << " % of the run it spent following, " << frac(printed->pid)
        << " completed, " << fixed(printed->pid.progress_m_mean, 2) << " m along the line on average**";
    d << ".\n";
  }
  if (printed)
    d << "- **The paper's algorithm as printed cannot follow a line**: its sign turns away from the line, a centred robot "
         "(both sensors white) counts as lost, its gains give at most a few PWM of steering, and its search spins past "
         "the line because the one-sample-per-tick median hides it.\n";
  if (const auto* sp = find(r.speed, "tuned"); sp && !sp->empty()) {
    d << "- **Speed sweep** (tuned): completion";
    for (const auto& row : *sp) d << " " << row.pwm << ": " << pct(100 * row.completion);
    d << "; error";
    for (const auto& row : *sp) d << " " << mean(row.error_cm);
    d << " cm.\n";
  }
  if (const Obstacle* ob = find(r.obstacle, "tuned"); ob && !ob->rows.empty()) {
    d << "- **Detection** (tuned, per ping):";
    for (const BenchRow& row : ob->rows) d << " " << fixed(row.distance_cm, 0) << " cm " << pct(row.detection_pct, 1);
    d << " (paper " << paper_list(kObstacle, [](const ObstacleRow& o) { return o.detection_pct; }, 1)
      << " %); reaction from the first near ping to the brake " << mean(ob->rows[0].reaction_ms, 0) << " ms (paper "
      << fixed(kObstacle[0].response_ms, 0) << " ms).\n";
  }
  if (const Fsm* f = find(r.fsm, "tuned"))
    d << "- **State machine** (tuned, n = " << f->encounters << "): detect to avoid " << mean(f->detect_to_avoid.s)
      << " s, avoid completion " << mean(f->avoid_completion.s) << " s, reacquisition " << mean(f->reacquisition.s)
      << " s (" << pct(f->reacquisition.success_pct) << "), recovery from a line loss " << mean(f->recovery.s) << " s ("
      << pct(f->recovery.success_pct) << "); paper " << paper_list(kFsm, [](const FsmRow& o) { return o.mean_s; }, 1)
      << " s.\n";
  if (const Power* p = find(r.power, "tuned"))
    d << "- **Power** (tuned, paper track with its obstacle, the paper's currents): " << fixed(p->weighted_ma, 0)
      << " mA, " << fixed(p->runtime_h, 1) << " h (paper " << fixed(kWeightedMa, 0) << " mA, " << fixed(kRuntimeH, 1)
      << " h).\n";
  const std::string paper_zn = "the paper: K_u = " + num(kKu) + ", T_u = " + num(kTuS) + " s.\n";
  if (r.tune && !r.tune->found)
    d << "- **Ziegler-Nichols on the twin**: no Kp of the grid gave a sustained oscillation; " << paper_zn;
  else if (r.tune)
    d << "- **Ziegler-Nichols on the twin**: the first sustained oscillation at Kp = " << fixed(r.tune->ku_first, 1)
      << " (T = " << fixed(r.tune->tu_first_s, 2) << " s), the loop's stability edge at Kp = " << fixed(r.tune->ku_edge, 1)
      << " (T = " << fixed(r.tune->tu_edge_s, 2) << " s); " << paper_zn;
  d << "\n";
}

void differences_table(Doc& d, const ExperimentResults& r) {
  // Only where the traced runs of both were drawn, as before the dumps were in meta.
  if (!r.pictures.count("paper/paper-track") || !r.pictures.count("tuned/paper-track")) return;
  const ParamDump& p_dump = firmware(r, "paper");
  const ParamDump& t_dump = firmware(r, "tuned");
  const ParamDump paper = configured(p_dump), tuned = configured(t_dump);
  d << "Every parameter on which the two firmware parameter dumps differ (read from the firmware itself, so this list "
       "cannot drift from the code):\n\n";
  d << "| parameter | paper | tuned | why | measured: the tuned default with this reverted, same robots |\n|---|---|---|---|---|\n";
  for (const auto& [name, pv] : paper) {
    const auto t = tuned.find(name);
    if (t == tuned.end() || t->second == pv) continue;
    std::string why = "(no reason recorded: add it to report_md_tables.cpp)", measured = "-";
    for (const Difference& x : differences()) {
      if (name != x.param) continue;
      why = x.why(p_dump, t_dump);
      if (const AblationRow* a = ablation(r, x.ablation)) measured = "`" + std::string(x.ablation) + "`: " + ablation_text(*a);
    }
    d << "| `" << name << "` | " << pv << " | " << t->second << " | " << why << " | " << measured << " |\n";
  }
  d << "\n";
}

void ablation_section(Doc& d, const ExperimentResults& r) {
  if (r.ablation.empty()) return;
  d << "## Ablations: what each difference buys\n\n";
  d << "Each row changes one thing (or, for the `paper-*` chain, adds the fixes one by one to the paper as printed) "
       "and runs "
    << r.ablation.front().result.trials
    << " robots - the same robots as the default's row it is compared with. Files in `sim/configs/`; any of them runs "
       "with `lmsim run --config sim/configs/NAME.json` or `lmsim experiment tracking --config NAME`.\n\n";
  d << "| configuration | change | measured |\n|---|---|---|\n";
  for (const AblationRow& a : r.ablation)
    d << "| `" << a.config << "` | " << a.changes << " | " << ablation_text(a) << " |\n";
  d << "\n";
}

void closing(Doc& d, const ExperimentResults& r) {
  using namespace paper;
  d << "## Closing note\n\n";
  if (const Tracking* tuned = find(r.tracking, "tuned")) {
    d << "Mean tracking error at base PWM " << kTrackingPwm << " (per-trial mean |lateral error|, n = "
      << count(tuned->pid.error_cm) << " each): ";
    if (const Tracking* printed = find(r.tracking, "paper"))
      d << "**paper as printed " << mean(printed->pid.error_cm) << " cm** (over the first "
        << fixed(100 * printed->pid.follow_fraction, 1) << " % of the run, before it lost the line; "
        << frac(printed->pid) << " completed), ";
    d << "**default (tuned PID) " << mean(tuned->pid.error_cm) << " cm** (" << frac(tuned->pid) << "), **on-off "
      << mean(tuned->onoff.error_cm) << " cm** (" << frac(tuned->onoff) << "); the paper reports "
      << fixed(kPid.mean_cm, 2) << " cm (PID) and " << fixed(kOnOff.mean_cm, 2) << " cm (on-off). ";
  }
  d << "The full run took **" << duration(r.meta.wall_time_s) << "** of wall time on " << r.meta.jobs << " processes ("
    << fixed(r.meta.cpu_time_s, 0) << " s of CPU).\n";
}

}  // namespace lmsim::experiment::md
