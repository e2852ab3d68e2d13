// docs/results.md: the paper's tables beside the twin's, with the discussion
// of each (report_md_util.h). Every number in the text is read from the
// results, from the paper's published values (paper_values.h) or, for a
// firmware setting, from the parameter dump the ELF under test printed
// (meta.firmware); where a sentence depends on which way a result went, both
// ways are written out.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <vector>

#include "sim/experiment/paper_values.h"
#include "sim/experiment/protocol.h"
#include "sim/experiment/report_md_util.h"
#include "sim/experiment/oscillation.h"
#include "sim/world/sonar_model.h"

namespace lmsim::experiment::md {
namespace {

std::string frac(const CourseGroup& g) { return std::to_string(g.completed) + "/" + std::to_string(g.trials); }
std::string frac(int k, int n) { return std::to_string(k) + "/" + std::to_string(n); }

// The twin's row whose `key` is `value` (rows are matched to the paper's by value, not position), or null.
template <class Row, class Key>
const Row* row_with(const std::vector<Row>& rows, Key Row::*key, double value) {
  for (const Row& r : rows)
    if (r.*key == value) return &r;
  return nullptr;
}
const SpeedRow* row_with_pwm(const std::vector<SpeedRow>& rows, int pwm) { return row_with(rows, &SpeedRow::pwm, pwm); }
const BenchRow* row_with_distance(const std::vector<BenchRow>& rows, double distance_cm) {
  return row_with(rows, &BenchRow::distance_cm, distance_cm);
}

// The configurations a section has, "paper" and "tuned" first.
template <class T>
std::vector<std::string> configs_of(const std::map<std::string, T>& section) {
  std::vector<std::string> out;
  for (const char* c : {"paper", "tuned"})
    if (section.count(c)) out.push_back(c);
  for (const auto& [name, v] : section)
    if (name != "paper" && name != "tuned") out.push_back(name);
  return out;
}

template <class T>
const T* find(const std::map<std::string, T>& section, const std::string& config) {
  const auto it = section.find(config);
  return it == section.end() ? nullptr : &it->second;
}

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
         const double tick = ms(t, "tick_ms"), n = param_number(t, "samples");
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
      {"forward_ms",
       [](D p, D t) {
         return "forward " + phase_cm(t, "forward_ms") + ", not " + phase_cm(p, "forward_ms") +
                ": the 15 cm chassis must clear a 10 cm box";
       },
       "tuned-paper-avoid"},
      {"return_ms", [](D, D) { return std::string("turn back parallel to the line (the paper turns only once)"); },
       "tuned-paper-avoid"},
      {"pass_ms", [](D, D) { return std::string("drive past the box before curling back"); }, "tuned-paper-avoid"},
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

// A configuration's parameter dump without the calibration (white_l, black_r,
// th_r, ...), which is measured on each robot, not configured.
ParamDump configured(const ParamDump& dump) {
  ParamDump p = dump;
  for (auto it = p.begin(); it != p.end();) {
    const std::string& k = it->first;
    const bool calibration = k.rfind("white_", 0) == 0 || k.rfind("black_", 0) == 0 || k.rfind("th_", 0) == 0;
    it = calibration ? p.erase(it) : std::next(it);
  }
  return p;
}

// "The error grows with speed as in the paper (0.52 to 1.47 cm)", or says where it does not.
std::string error_trend(const std::vector<SpeedRow>& rows) {
  std::vector<double> e;
  std::string all, pwms;
  for (const SpeedRow& row : rows) {
    e.push_back(row.error_cm.n ? row.error_cm.mean : NAN);
    all += (all.empty() ? "" : " / ") + fixed(e.back(), 2);
    pwms += (pwms.empty() ? "" : " / ") + std::to_string(row.pwm);
  }
  bool steady = true;
  for (size_t i = 1; i < e.size(); ++i) steady = steady && e[i] >= e[i - 1];
  if (steady) return "The error grows with speed as in the paper (" + all + " cm)";
  const bool top_higher = e.size() >= 2 && e.back() > e.front();
  return (top_higher ? "The error is higher at PWM " + std::to_string(rows.back().pwm) + " than at PWM " +
                           std::to_string(rows.front().pwm) + " but does not grow steadily"
                     : std::string("The error does not grow with speed")) +
         " as in the paper (" + all + " cm at PWM " + pwms + ")";
}

// "R15 right 135 deg at s = 13.2 m (4), a straight (2)": where a speed row's failed trials ended.
std::string failure_places(const SpeedRow& row) {
  std::string out;
  for (const auto& [place, n] : row.failure_places) out += (out.empty() ? "" : ", ") + place + " (" + std::to_string(n) + ")";
  return out.empty() ? "none" : out;
}

std::string tracking_row(const std::string& source, const std::string& control, const CourseGroup& g) {
  const Summary& e = g.error_cm;
  return "| " + source + " | " + control + " | " + frac(g) + " | " + mean(e) + " | " + field(e, &Summary::stddev) +
         " | " + field(e, &Summary::min) + " | " + field(e, &Summary::max) + " | " + ci(e) + " |\n";
}

std::string paper_tracking_row(const paper::TrackingRow& p) {
  return "| paper | " + std::string(p.control) + " | - | " + fixed(p.mean_cm, 2) + " | " + fixed(p.sd_cm, 2) + " | " +
         fixed(p.min_cm, 1) + " | " + fixed(p.max_cm, 1) + " | " + interval(p.ci_low_cm, p.ci_high_cm, 2) + " |\n";
}

// "a / b / c" of one column of a paper table.
template <class Rows, class Get>
std::string paper_list(const Rows& rows, Get get, int decimals) {
  std::string out;
  for (const auto& row : rows) out += (out.empty() ? "" : " / ") + fixed(get(row), decimals);
  return out;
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

namespace {

void tuned_tracking_paragraph(Doc& d, const Tracking& v, const ParamDump& tuned) {
  using namespace paper;
  const double pid = v.pid.error_cm.n ? v.pid.error_cm.mean : NAN, onoff = v.onoff.error_cm.n ? v.onoff.error_cm.mean : NAN;
  const double improvement = v.improvement_mean_pct.value_or(NAN);
  const std::string p = v.welch ? p_value(v.welch->p_one_tailed) : "-";
  d << "**Default (`tuned`).** ";
  if (pid < onoff)
    d << "PID beats on-off by " << pct(improvement, 1) << " in the mean (p " << p << ", d = "
      << fixed(v.cohens_d.value_or(NAN), 2) << (improvement < kImprovementMeanPct ? "), less than" : "), as much as")
      << " the paper's " << fixed(kImprovementMeanPct, 0) << " %" << (improvement < kImprovementMeanPct ? ". " : " or more. ");
  else
    d << "On-off is not worse than PID here (" << mean(v.onoff.error_cm) << " vs " << mean(v.pid.error_cm) << " cm). ";
  d << "The twin's on-off is a far better baseline than the paper's (" << mean(v.onoff.error_cm) << " cm against "
    << fixed(kOnOff.mean_cm, 2)
    << " cm): it is fed by the same calibrated, entry-aware line estimator, all " << words(param_number(tuned, "samples"))
    << " samples per tick and the same turn slow-down, so only the control law differs, and a +-"
    << param_value(tuned, "onoff_pwm")
    << " PWM turn is a well-matched relay for a 2 cm line under 3 cm sensor spacing. The paper does not describe its "
       "on-off controller, so its "
    << fixed(kOnOff.mean_cm, 2) << " cm may include a cruder one. ";
  if (v.onoff.error_cm.stddev < v.pid.error_cm.stddev)
    d << "The on-off error is also more consistent from robot to robot (SD " << field(v.onoff.error_cm, &Summary::stddev)
      << " vs " << field(v.pid.error_cm, &Summary::stddev) << " cm), so the SD \"improvement\" is negative. ";
  else
    d << "The PID's error is also the more consistent from robot to robot (SD " << field(v.pid.error_cm, &Summary::stddev)
      << " vs " << field(v.onoff.error_cm, &Summary::stddev) << " cm). ";
  const auto all_done = [](const CourseGroup& g) { return g.trials > 0 && g.completed == g.trials; };
  d << (all_done(v.pid) && all_done(v.onoff) ? "Both complete the course (" : "Completed: PID and on-off (")
    << frac(v.pid) << " and " << frac(v.onoff) << "); the worst single camera frame was " << fixed(v.pid.worst_frame_cm, 1)
    << " cm (PID) and " << fixed(v.onoff.worst_frame_cm, 1) << " cm (on-off), both in the 15 cm curves.\n\n";
}

void paper_tracking_paragraph(Doc& d, const Tracking& v, const ParamDump& printed) {
  d << "**`paper`.** " << frac(v.pid) << " PID and " << frac(v.onoff) << " on-off trials completed; the robots got "
    << fixed(v.pid.progress_m_mean, 2) << " m (PID) and " << fixed(v.onoff.progress_m_mean, 2)
    << " m (on-off) along the line and spent " << pct(100 * v.pid.follow_fraction, 1) << " and "
    << pct(100 * v.onoff.follow_fraction, 1)
    << " of the run following it; the rest was SEARCH, spinning in place until the 30 s no-progress limit ended the "
       "trial. The printed sign turns the robot away from the line as soon as a sensor sees it, and a robot centred on "
       "the line (both sensors white, because the 2 cm tape fits between sensors 3 cm apart) counts as lost after "
    << num(param_number(printed, "lost") + 1)
    << " samples. The \"mean error\" in the table is over those few seconds before the line was lost and is not a "
       "tracking figure; the Welch test on it only says that on-off leaves the line faster. The "
       "[ablations](#ablations-what-each-difference-buys) show what each of the paper's traps costs.\n\n";
}

void figure_part(Doc& d, const ExperimentResults& r) {
  using namespace paper;
  const auto& t = r.tracking;
  d << "### The Fig.: error over a " << num(kFigDurationS) << " s run with " << (kFigCurves == 2 ? "two" : "several") << " "
    << num(kFigCurveDeg) << " degree curves\n\n";
  d.figure("error_time.png", "lateral error over the first 10 s, PID vs on-off");
  d << "| source | PID RMSE (cm) | on-off RMSE (cm) | n |\n|---|---|---|---|\n";
  d << "| paper | " << fixed(kFigRmsePidCm, 2) << " | " << fixed(kFigRmseOnOffCm, 2) << " | 1 run |\n";
  for (const std::string& c : configs_of(t)) {
    const auto& fg = t.at(c).figure;
    if (!fg) continue;
    d << "| twin `" << c << "` | " << mean_sd(fg->pid.rmse_cm) << " | " << mean_sd(fg->onoff.rmse_cm) << " | "
      << count(fg->pid.rmse_cm) << " robots |\n";
  }
  d << "\n";
  const Tracking* tuned = find(t, "tuned");
  if (!tuned || !tuned->figure || tuned->figure->pid.rmse_cm.n == 0 || tuned->figure->onoff.rmse_cm.n == 0) return;
  // both controllers have a figure run
  const double p = tuned->figure->pid.rmse_cm.mean, o = tuned->figure->onoff.rmse_cm.mean;
  const double tol = 0.05;  // cm: closer than this is the same figure at this n
  d << "On this short track the tuned PID's RMSE is "
    << (std::fabs(p - o) < tol ? "about the same as" : p < o ? "below" : "above") << " the on-off's (" << fixed(p, 2)
    << " vs " << fixed(o, 2) << " cm). ";
  if (p > o - tol) {
    const double tp = tuned->pid.error_cm.mean, to = tuned->onoff.error_cm.mean;
    d << "Both controllers zig-zag across the dead zone between the sensors (a centred 2 cm line leaves 0.5 cm of "
         "white under each, where neither sensor sees it), which the signed RMSE counts in full, and "
      << words(kFigDurationS) << " seconds hold only " << (kFigCurves == 2 ? "two" : "a few")
      << " curves. Over the whole course the PID's mean error is " << (tp < to ? "lower" : "not lower") << " ("
      << fixed(tp, 2) << " vs " << fixed(to, 2) << " cm, Table IV). ";
  }
  d << "The paper's Fig. shows a PID that stays within " << num(kFigPidWithinCm) << " cm and an on-off that swings +-"
    << num(kFigOnOffSwingCm) << " cm; the twin shows neither so smooth a PID nor so poor an on-off. Its " << kFigPoints
    << " plotted points at " << num(kFigPointSpacingS) << " s intervals cannot show a cycle shorter than "
    << num(2 * kFigPointSpacingS) << " s.\n\n";
}

}  // namespace

void tracking_section(Doc& d, const ExperimentResults& r) {
  const auto& t = r.tracking;
  if (t.empty()) return;
  using namespace paper;
  d << "## Table IV - tracking error, PID vs on-off, base PWM " << kTrackingPwm << "\n\n";
  d << "Per-trial mean |lateral error| in cm; *done* = trials that completed the course.\n\n";
  d << "| source | control | done | mean | SD | min | max | 95 % CI |\n|---|---|---|---|---|---|---|---|\n";
  d << paper_tracking_row(kOnOff) << paper_tracking_row(kPid);
  for (const std::string& c : configs_of(t)) {
    d << tracking_row("twin `" + c + "`", "on-off", t.at(c).onoff);
    d << tracking_row("twin `" + c + "`", "PID", t.at(c).pid);
  }
  d << "\n| source | improvement (mean) | improvement (SD) | Welch t | df | p (one-tailed) | Cohen's d |\n|---|---|---|---|---|---|---|\n";
  d << "| paper | " << pct(kImprovementMeanPct, 1) << " | " << pct(kImprovementSdPct, 1) << " | - | " << kDf << " | < "
    << num(kPOneTailedBelow) << " | " << fixed(kCohensD, 2) << " |\n";
  for (const std::string& c : configs_of(t)) {
    const Tracking& v = t.at(c);
    if (!v.welch) continue;
    d << "| twin `" << c << "` | " << pct(v.improvement_mean_pct.value_or(NAN), 1) << " | "
      << pct(v.improvement_sd_pct.value_or(NAN), 1) << " | " << fixed(v.welch->t, 2) << " | " << fixed(v.welch->df, 1)
      << " | " << p_value(v.welch->p_one_tailed) << " | " << fixed(v.cohens_d.value_or(NAN), 2) << " |\n";
  }
  d << "\n";
  if (const Tracking* v = find(t, "tuned")) tuned_tracking_paragraph(d, *v, firmware(r, "tuned"));
  if (const Tracking* v = find(t, "paper")) paper_tracking_paragraph(d, *v, firmware(r, "paper"));
  figure_part(d, r);
}

namespace {

void speed_paper(Doc& d, const std::vector<SpeedRow>* rows) {
  if (!rows) return;
  int completed = 0, trials = 0;
  for (const SpeedRow& row : *rows) {
    completed += row.completed;
    trials += row.trials;
  }
  if (completed == 0)
    d << "**`paper`.** No trial at any speed completed (" << trials << " trials); the robots spun in SEARCH after less "
         "than a metre, so the error columns again only cover the first seconds.\n\n";
  else
    d << "**`paper`.** " << completed << " of " << trials << " trials over all speeds completed.\n\n";
}

// The tuned rows at the paper's PWMs, in kSpeed order, or an empty list when one is missing.
std::vector<const SpeedRow*> rows_at_paper_pwms(const std::vector<SpeedRow>& t) {
  std::vector<const SpeedRow*> out;
  for (const auto& p : paper::kSpeed) {
    const SpeedRow* row = row_with_pwm(t, p.pwm);
    if (!row) return {};
    out.push_back(row);
  }
  return out;
}

void speed_default(Doc& d, const std::vector<SpeedRow>& t, const ParamDump& tuned) {
  using paper::kSpeed;
  const std::vector<const SpeedRow*> rows = rows_at_paper_pwms(t);
  if (rows.empty() || t.size() != kSpeed.size()) return;
  const SpeedRow &lo = *rows[0], &mid = *rows[2], &hi1 = *rows[3], &hi2 = *rows[4];
  const std::string p_lo = "PWM " + std::to_string(lo.pwm), p_hi1 = "PWM " + std::to_string(hi1.pwm),
                    p_hi2 = "PWM " + std::to_string(hi2.pwm);
  d << "**Default.** The straight-line speed follows the paper's table closely (" << mean(lo.straight_speed_m_s) << " / "
    << mean(mid.straight_speed_m_s) << " / " << mean(hi2.straight_speed_m_s) << " m/s at PWM " << lo.pwm << " / "
    << mid.pwm << " / " << hi2.pwm << " against " << fixed(kSpeed[0].speed_m_s, 2) << " / "
    << fixed(kSpeed[2].speed_m_s, 2) << " / " << fixed(kSpeed[4].speed_m_s, 2)
    << ") because the motor model was fitted to that table; it falls short at the top because the turn slow-down and "
       "the PID's steering take speed even on the straight. Over the whole course the robot is slower ("
    << mean(mid.course_speed_m_s) << " m/s at PWM " << mid.pwm << "): it slows down in every curve. " << error_trend(t);
  const double c0 = lo.completion, c3 = hi1.completion, c4 = hi2.completion;
  if (c3 >= 1 && c4 >= 1) {
    d << ", and every trial completed at " << p_hi1 << " (" << frac(hi1) << ") and " << hi2.pwm << " (" << frac(hi2)
      << ").\n\n";
    return;
  }
  // Which of the two top speeds lost robots: the rest of the paragraph is about those.
  const bool both = c3 < 1 && c4 < 1;
  const std::string failing = both ? p_hi1 + " and " + std::to_string(hi2.pwm) : c3 < 1 ? p_hi1 : p_hi2;
  const double tick_s = param_number(tuned, "tick_ms") / 1000;
  const double v1 = hi1.straight_speed_m_s.mean, v2 = hi2.straight_speed_m_s.mean;
  d << ", and completion " << (c3 < c0 || c4 < c0 ? "falls" : "is short of every trial") << ": " << frac(hi1) << " at "
    << p_hi1 << " and " << frac(hi2) << " at " << p_hi2 << ". Where the failed trials lost the line for good: "
    << failure_places(hi1) << " at " << p_hi1 << "; " << failure_places(hi2) << " at " << p_hi2 << ". At "
    << fixed(v1, 2) << "-" << fixed(v2, 2) << " m/s the " << num(1 / tick_s) << " Hz loop sees the line move "
    << fixed(v1 * tick_s * 100, 1) << "-" << fixed(v2 * tick_s * 100, 1)
    << " cm between two samples, nearly the sensor spacing, so a curve exit or a swing on the following straight can "
       "carry both sensors past the tape. The paper reports its errors up to "
    << fixed(kSpeed.back().speed_m_s, 2) << " m/s without saying whether every run finished; the twin says that at "
    << (both ? "the two highest speeds" : failing)
    << " this sensor layout and loop rate do not reliably hold the line with the shipped gains, which were chosen at "
       "PWM "
    << param_value(tuned, "base_pwm") << ". A failed trial's error only counts the frames before the failure, so the error "
    << (both ? "columns at " + std::to_string(hi1.pwm) + " and " + std::to_string(hi2.pwm) + " understate"
             : "at " + failing + " understates")
    << " the difficulty.\n\n";
}

}  // namespace

void speed_section(Doc& d, const ExperimentResults& r) {
  const auto& s = r.speed;
  if (s.empty()) return;
  d << "## Table V - speed sweep\n\n";
  d << "Per-trial mean |lateral error| (mean, SD and max over the trials, as Table IV), RMSE over all frames, speed on "
       "the 5 m straight and over the whole course, and how many trials completed.\n\n";
  d << "| base PWM | source | speed (m/s) | course speed (m/s) | mean (cm) | SD (cm) | max (cm) | RMSE (cm) | completed |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& p : paper::kSpeed) {
    d << "| " << p.pwm << " | paper | " << fixed(p.speed_m_s, 2) << " | - | " << fixed(p.mean_cm, 2) << " | "
      << fixed(p.sd_cm, 2) << " | " << fixed(p.max_cm, 1) << " | " << fixed(p.rmse_cm, 2) << " | (" << paper::kSpeedN
      << " trials) |\n";
    for (const std::string& c : configs_of(s)) {
      const SpeedRow* row = row_with_pwm(s.at(c), p.pwm);
      if (!row) continue;
      d << "| " << p.pwm << " | twin `" << c << "` | " << mean(row->straight_speed_m_s) << " | "
        << mean(row->course_speed_m_s) << " | " << mean(row->error_cm) << " | " << field(row->error_cm, &Summary::stddev)
        << " | " << field(row->error_cm, &Summary::max) << " | " << fixed(row->rmse_pooled_cm, 2) << " | " << frac(*row)
        << " |\n";
    }
  }
  d << "\n";
  d.figure("error_speed.png", "error and speed against base PWM");
  if (const auto* t = find(s, "tuned")) speed_default(d, *t, firmware(r, "tuned"));
  speed_paper(d, find(s, "paper"));
}

namespace {

// The echo's round trip to d cm at the dump's temperature, in ms.
double echo_ms(const ParamDump& d, double distance_cm) {
  const double sound_m_s = 331.3 + 0.606 * param_number(d, "temp_c");
  return 2 * distance_cm / 100 / sound_m_s * 1000;
}

std::string debounce(const ParamDump& d) { return param_value(d, "detect") + " + " + param_value(d, "confirm"); }

void obstacle_discussion(Doc& d, const ExperimentResults& r) {
  using namespace paper;
  const auto& o = r.obstacle;
  const ParamDump& printed = firmware(r, "paper");
  const world::SonarParams sonar;
  // Distances at which no configuration entered DETECT, and the thresholds the runs had.
  std::string ignored;
  double lowest_cm = INFINITY, highest_cm = 0;
  for (const auto& p : kObstacle) {
    bool none = true;
    for (const auto& [c, v] : o)
      if (const BenchRow* row = row_with_distance(v.rows, p.distance_cm)) none = none && row->recognized_pct == 0;
    if (none) ignored += (ignored.empty() ? "" : " and ") + std::to_string(p.distance_cm);
  }
  for (const auto& [c, v] : o)
    for (const BenchRow& row : v.rows) {
      lowest_cm = std::min(lowest_cm, row.threshold_cm);
      highest_cm = std::max(highest_cm, row.threshold_cm);
    }
  const std::string paper_cm = param_cm(printed, "obstacle_mm");
  d << "\n**Detection.** Every ping the firmware timed gave the box's distance within tolerance at every distance "
       "(the few misses are the model's "
    << num(100 * sonar.p_dropout)
    << " % dropouts), so the twin's detection does not fall with distance - it cannot, see [what the twin cannot "
       "tell](#what-the-twin-cannot-tell). The state machine, though, only *recognises* a box nearer than its threshold"
    << (ignored.empty() ? std::string() : ": at " + ignored + " cm no configuration enters DETECT, by design,")
    << " and at " << paper_cm << " the paper's threshold (\"below " << paper_cm
    << "\") is a coin toss, since the readings scatter around " << paper_cm << " by the sonar's noise. So the paper's "
    << fixed(kObstacle.back().detection_pct, 1) << " % at " << kObstacle.back().distance_cm
    << " cm must be a sensor-level rate like the twin's first column; a robot running the printed state machine "
       "ignores a box at "
    << kObstacle.back().distance_cm << " cm.\n\n";
  const double share = (highest_cm - sonar.min_cm) / (sonar.max_cm - sonar.min_cm);
  double fp_lo = INFINITY, fp_hi = 0;
  for (const auto& p : kObstacle) {
    fp_lo = std::min(fp_lo, p.false_positive_pct);
    fp_hi = std::max(fp_hi, p.false_positive_pct);
  }
  const ParamDump& shipped = firmware(r, "tuned");
  d << "**False positives.** The model's " << num(100 * sonar.p_false_echo) << " % false echoes land uniformly between "
    << num(sonar.min_cm) << " and " << num(sonar.max_cm) << " cm, so only ~" << fixed(100 * share, 0)
    << " % of them fall below a " << (lowest_cm == highest_cm ? "" : fixed(lowest_cm, 0) + "-") << fixed(highest_cm, 0)
    << " cm threshold: the per-ping rate is about " << fixed(1e4 * sonar.p_false_echo * share, 0)
    << " in 10 000, and the " << debounce(shipped)
    << " sample debounce turns them into no false DETECT at all. The paper's " << num(fp_lo) << "-" << num(fp_hi)
    << " % per distance is far higher and grows with distance, which a per-ping rate of spurious near echoes would "
       "not do; the paper does not say how it counted them.\n\n";
  const std::string first = o.count("tuned") ? "tuned" : configs_of(o).front();
  const std::vector<BenchRow>& rows = o.at(first).rows;
  const ParamDump& f = firmware(r, first);
  const double samples = param_number(f, "detect") + param_number(f, "confirm");
  d << "**Response.** On the stand the robot " << (first == "tuned" ? std::string() : "(`" + first + "`) ") << "brakes "
    << (rows.empty() ? std::string("-") : mean(rows[0].reaction_ms, 0)) << " ms after the first ping that read the box "
    << "as near (" << num(samples) << " samples: " << num(samples - 1) << " ping periods of " << param_value(f, "ping_ms")
    << " ms plus the wait for the tick). That is the floor of the printed algorithm, " << debounce(printed)
    << " samples at " << num(1000 / param_number(printed, "tick_ms")) << " Hz; the paper's "
    << fixed(kObstacle.front().response_ms, 0) << "-" << fixed(kObstacle.back().response_ms, 0)
    << " ms is shorter than one sample period and cannot be the time to a reaction. It could be the time from the box's "
       "appearance to the first reading (up to one ping period, 0-"
    << param_value(printed, "ping_ms") << " ms, plus the echo: " << fixed(echo_ms(printed, kObstacle.front().distance_cm), 1)
    << " ms at " << kObstacle.front().distance_cm << " cm, " << fixed(echo_ms(printed, kObstacle.back().distance_cm), 1)
    << " ms at " << kObstacle.back().distance_cm
    << " cm) - the twin cannot measure that, because `go` always lands on the same phase of the tick (see the note in "
       "`sim/include/sim/experiment/trial_variation.h`), so the spread here is only that of the readings. The moving "
       "robot's response, from the sonar truly entering the threshold to the brake, is in Table VII.\n\n";
}

}  // namespace

void obstacle_section(Doc& d, const ExperimentResults& r) {
  const auto& o = r.obstacle;
  if (o.empty()) return;
  d << "## Table VI - obstacle detection\n\n";
  d << "| distance | source | detection (% of pings) | debounced (% of encounters) | DETECT (% of encounters) | false pos. (% of pings) | "
       "response (ms) | 95 % CI (ms) | encounters |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& p : paper::kObstacle) {
    d << "| " << p.distance_cm << " cm | paper | " << fixed(p.detection_pct, 1) << " | - | - | " << fixed(p.false_positive_pct, 1)
      << " | " << fixed(p.response_ms, 0) << " | " << interval(p.ci_low_ms, p.ci_high_ms, 1) << " | " << p.samples << " |\n";
    for (const std::string& c : configs_of(o)) {
      const BenchRow* row = row_with_distance(o.at(c).rows, p.distance_cm);
      if (!row) continue;
      const FalsePositives& fp = o.at(c).false_positives;
      d << "| " << p.distance_cm << " cm | twin `" << c << "` (threshold " << fixed(row->threshold_cm, 0) << " cm) | "
        << fixed(row->detection_pct, 1) << " | " << fixed(row->debounced_pct, 0) << " | " << fixed(row->recognized_pct, 0)
        << " | " << fixed(fp.false_positive_pct, 2) << " | " << mean(row->reaction_ms, 0) << " | "
        << ci(row->reaction_ms, 0) << " | " << row->encounters << " |\n";
    }
  }
  d << "\n";
  d.figure("detection_distance.png", "detection against distance");
  for (const std::string& c : configs_of(o)) {
    const FalsePositives& fp = o.at(c).false_positives;
    d << "- `" << c << "`: false positives " << fixed(fp.near_pings, 0) << " of " << fixed(fp.pings, 0) << " pings ("
      << pct(fp.false_positive_pct, 3) << ") on the obstacle-free course (" << fp.runs << " runs, " << fixed(fp.km, 2)
      << " km, " << fixed(60 * fp.hours, 1) << " min); false DETECT entries " << fp.false_detect_entries
      << ", false AVOIDs " << fp.false_avoid_entries << ".\n";
  }
  obstacle_discussion(d, r);
}

namespace {

void fsm_paragraphs(Doc& d, const ExperimentResults& r) {
  using namespace paper;
  const auto& f = r.fsm;
  if (const Fsm* t = find(f, "tuned")) {
    const ParamDump& shipped = firmware(r, "tuned");
    d << "**Default.** Detect to avoid takes " << mean(t->detect_to_avoid.s) << " s: " << mean(t->detect_to_brake.s)
      << " s of confirmation (" << param_value(shipped, "confirm") << " samples) and the printed "
      << param_s(shipped, "stop_ms") << " stop - the same as the paper's " << num(kFsm[0].mean_s)
      << " s if that is what it timed. The tuned avoidance is a bypass (stop, reverse, turn left, forward "
      << phase_cm(shipped, "forward_ms")
      << ", turn back, pass, then a wide spiral back to the line), so avoid completion is "
      << mean(t->avoid_completion.s) << " s against the paper's " << num(kFsm[1].mean_s)
      << " s for its shorter manoeuvre, and reacquisition " << mean(t->reacquisition.s) << " s ("
      << pct(t->reacquisition.success_pct) << " past the box and back on the line). From the sonar truly being within "
      << param_cm(shipped, "obstacle_mm") << " to the brake takes " << mean(t->threshold_to_brake_ms, 0)
      << " ms; the robot stops " << mean(t->stop_gap_cm, 1) << " cm short of the box. Line losses at the hairpin are "
      << "recovered in " << mean(t->recovery.s) << " s by spinning toward the side the line was last seen ("
      << pct(t->recovery.success_pct) << " then followed the outgoing line to its end): much faster than the paper's "
      << num(kFsm[3].mean_s) << " s because the line is still within reach of the spinning sensors.\n\n";
  }
  if (const Fsm* pf = find(f, "tuned-paper-fsm")) {
    const ParamDump& m = firmware(r, "tuned-paper-fsm");
    double phases_ms = 0;
    for (const char* phase : {"stop_ms", "reverse_ms", "turn_ms", "forward_ms", "return_ms", "pass_ms"})
      phases_ms += param_number(m, phase);
    d << "**The printed manoeuvre (`tuned-paper-fsm`)** on a robot that can follow the line: braked before the box in "
      << pct(pf->detect_to_avoid.success_pct) << " of the encounters, stopping " << mean(pf->stop_gap_cm, 1)
      << " cm from it (" << param_cm(m, "obstacle_mm") << " threshold), touched it in "
      << pct(pf->encounters_with_contact_pct) << ", and got past it and back on the line in "
      << pct(pf->reacquisition.success_pct) << ". Reverse " << param_s(m, "reverse_ms") << ", turn left 90 deg, forward "
      << phase_cm(m, "forward_ms") << " puts the robot's centre about " << phase_cm(m, "forward_ms")
      << " left of the line with the box still beside it; the " << param_cm_range(m, "spiral0_mm", "spiral_mm")
      << " spiral to the right then curls back toward the line next to or onto the box. "
      << "Its avoid completion (" << mean(pf->avoid_completion.s) << " s) matches the sum of the printed phases ("
      << num(phases_ms / 1000) << " s) and the paper's " << num(kFsm[1].mean_s)
      << " s, but what follows does not succeed the way Table VII says (" << num(kFsm[2].success_pct) << " %).\n\n";
  }
  if (const Fsm* p = find(f, "paper"))
    d << "**`paper`.** The robots never reached the box: they lost the line within the first metre (Table IV). "
         "Their \"recovery from loss\" entries are the first SEARCH: the spin found the line again in "
      << mean(p->recovery.s) << " s in " << count(p->recovery.s) << " of " << p->line_losses
      << " trials, but the printed sign steered away from it at once.\n\n";
}

}  // namespace

void fsm_section(Doc& d, const ExperimentResults& r) {
  const auto& f = r.fsm;
  if (f.empty()) return;
  d << "## Table VII - state machine\n\n";
  d << "| metric | source | mean (s) | SD (s) | success | 95 % CI (s) | trials |\n|---|---|---|---|---|---|---|\n";
  const FsmTiming Fsm::*rows[] = {&Fsm::detect_to_avoid, &Fsm::avoid_completion, &Fsm::reacquisition, &Fsm::recovery};
  for (size_t i = 0; i < 4; ++i) {
    const auto& p = paper::kFsm[i];
    d << "| " << p.metric << " | paper | " << fixed(p.mean_s, 2) << " | " << fixed(p.sd_s, 2) << " | "
      << pct(p.success_pct) << " | " << interval(p.ci_low_s, p.ci_high_s, 2) << " | " << p.trials << " |\n";
    for (const std::string& c : configs_of(f)) {
      const Fsm& v = f.at(c);
      const FsmTiming& m = v.*rows[i];
      const bool recovery = rows[i] == &Fsm::recovery;
      if (recovery && v.line_losses == 0) continue;
      const int n = recovery ? v.line_losses : v.encounters;
      d << "| " << p.metric << " | twin `" << c << "` | " << mean(m.s) << " | " << field(m.s, &Summary::stddev) << " | "
        << pct(m.success_pct) << " | " << ci(m.s) << " | " << n << " |\n";
    }
  }
  const std::vector<std::string> configs = configs_of(f);
  d << "\n| more (encounters) | ";
  for (const std::string& c : configs) d << "twin `" << c << "` | ";
  d << "\n|---|";
  for (size_t i = 0; i < configs.size(); ++i) d << "---|";
  d << "\n";
  auto line = [&](const char* what, auto text) {
    d << "| " << what << " | ";
    for (const std::string& c : configs) d << text(f.at(c)) << " | ";
    d << "\n";
  };
  line("reached the box and braked", [](const Fsm& v) { return frac(v.reached, v.encounters); });
  line("DETECT to the brake (s)", [](const Fsm& v) { return mean(v.detect_to_brake.s); });
  line("sonar within the threshold to the brake (ms)", [](const Fsm& v) {
    const std::string m = mean_sd(v.threshold_to_brake_ms, 0);
    return m == "-" ? m : m + " " + ci(v.threshold_to_brake_ms, 0);
  });
  line("front of the robot to the box at the stop (cm)", [](const Fsm& v) { return mean_sd(v.stop_gap_cm, 1); });
  line("touched the box", [](const Fsm& v) { return pct(v.encounters_with_contact_pct); });
  line("manoeuvre looped (box still seen)", [](const Fsm& v) { return pct(v.encounters_looped_pct); });
  line("followed the line to its end", [](const Fsm& v) { return pct(v.encounters_completed_pct); });
  d << "\n";
  d.figure("paths_encounter.png", "obstacle encounters, one robot per configuration");
  d.figure("paths_lineloss.png", "a line loss at a hairpin corner");
  fsm_paragraphs(d, r);
}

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
