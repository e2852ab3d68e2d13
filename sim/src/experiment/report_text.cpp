#include "sim/experiment/report_text.h"

#include <cstdio>
#include <string>

#include "sim/experiment/paper_values.h"
#include "sim/experiment/protocol.h"

namespace lmsim::experiment {
namespace {

std::string f(const char* fmt, double v) {
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

// A field of a summary ("mean" by default), or "-" when it has no samples.
std::string m(const Summary& s, const char* fmt = "%.2f", double Summary::*field = &Summary::mean) {
  if (s.n == 0) return "-";
  return f(fmt, s.*field);
}

std::string interval(double lo, double hi, const char* fmt) { return "[" + f(fmt, lo) + ", " + f(fmt, hi) + "]"; }

std::string ci(const Summary& s, const char* fmt = "%.2f") {
  if (s.n == 0) return "-";
  return interval(s.ci95_low, s.ci95_high, fmt);
}

std::string frac(int k, int n) { return std::to_string(k) + "/" + std::to_string(n); }

void row(std::ostream& out, const std::vector<std::string>& cells, const std::vector<int>& widths) {
  std::string line = " ";
  for (size_t i = 0; i < cells.size(); ++i) {
    const int w = i < widths.size() ? widths[i] : 10;
    char b[256];
    std::snprintf(b, sizeof b, i == 0 ? " %-*s" : " %*s", w, cells[i].c_str());
    line += b;
  }
  out << line << "\n";
}

void tracking(std::ostream& out, const std::map<std::string, Tracking>& t) {
  using namespace paper;
  out << "\nTable IV - tracking error at base PWM " << kTrackingPwm << " (per-trial mean |lateral error|, cm)\n";
  const std::vector<int> w = {22, 6, 9, 7, 7, 7, 7, 16};  // the CI "[0.53, 0.57]" is the widest cell
  row(out, {"source / control", "n", "done", "mean", "sd", "min", "max", "95% CI"}, w);
  for (const auto* p : {&kOnOff, &kPid})
    row(out, {std::string("printed ") + p->control, std::to_string(kTrackingN), "-", f("%.2f", p->mean_cm),
              f("%.2f", p->sd_cm), f("%.2f", p->min_cm), f("%.2f", p->max_cm), interval(p->ci_low_cm, p->ci_high_cm, "%.2f")},
        w);
  for (const auto& [config, v] : t) {
    const std::pair<const char*, const CourseGroup*> groups[] = {{"onoff", &v.onoff}, {"pid", &v.pid}};
    for (const auto& [c, g] : groups) {
      const Summary& e = g->error_cm;
      row(out, {config + " " + c, std::to_string(g->trials), std::to_string(g->completed), m(e),
                m(e, "%.2f", &Summary::stddev), m(e, "%.2f", &Summary::min), m(e, "%.2f", &Summary::max), ci(e)},
          w);
    }
    if (v.welch)
      out << "    " << config << ": improvement " << f("%.1f", v.improvement_mean_pct.value_or(0)) << " % (mean), "
          << f("%.1f", v.improvement_sd_pct.value_or(0)) << " % (sd); Welch t " << f("%.2f", v.welch->t) << ", df "
          << f("%.1f", v.welch->df) << ", p (one-tailed) " << f("%.2g", v.welch->p_one_tailed) << "; Cohen's d "
          << f("%.2f", v.cohens_d.value_or(0)) << "\n";
    if (v.figure)
      out << "    " << config << ": Fig. (" << (kFigCurves == 2 ? std::string("two") : std::to_string(kFigCurves)) << " "
          << f("%g", kFigCurveDeg) << " deg curves, first " << f("%g", kFigDurationS) << " s) RMSE pid " << m(v.figure->pid.rmse_cm) << " cm, on-off "
          << m(v.figure->onoff.rmse_cm) << " cm  (paper " << f("%.2f", kFigRmsePidCm) << " / "
          << f("%.2f", kFigRmseOnOffCm) << ")\n";
  }
  out << "    printed: improvement " << f("%.1f", kImprovementMeanPct) << " % / " << f("%.1f", kImprovementSdPct)
      << " %, p < " << f("%g", kPOneTailedBelow) << ", df " << kDf << ", d " << f("%.2f", kCohensD) << "\n";
}

void speed(std::ostream& out, const std::map<std::string, std::vector<SpeedRow>>& s) {
  out << "\nTable V - speed sweep (per-trial mean |lateral error|)\n";
  const std::vector<int> w = {16, 5, 5, 8, 9, 8, 7, 7, 8, 8};
  row(out, {"source", "PWM", "n", "done", "v_str m/s", "v_run", "mean cm", "sd cm", "max cm", "RMSE cm"}, w);
  for (const auto& p : paper::kSpeed)
    row(out, {"printed", std::to_string(p.pwm), std::to_string(paper::kSpeedN), "-", f("%.2f", p.speed_m_s), "-",
              f("%.2f", p.mean_cm), f("%.2f", p.sd_cm), f("%.1f", p.max_cm), f("%.2f", p.rmse_cm)},
        w);
  for (const auto& [config, rows] : s)
    for (const SpeedRow& r : rows)
      row(out, {config, std::to_string(r.pwm), std::to_string(r.trials), f("%.0f%%", 100 * r.completion),
                m(r.straight_speed_m_s), m(r.course_speed_m_s), m(r.error_cm), m(r.error_cm, "%.2f", &Summary::stddev),
                m(r.error_cm, "%.2f", &Summary::max), f("%.2f", r.rmse_pooled_cm)},
          w);
  out << "    v_str: on the 5 m straight; v_run: progress / run time over the whole course\n";
}

void obstacle(std::ostream& out, const std::map<std::string, Obstacle>& o) {
  out << "\nTable VI - obstacle detection (held robot, box d cm ahead, " << f("%g", Protocol::full().bench_window_s)
      << " s of pings each;\n"
         "           react = first near reading to the brake command)\n";
  const std::vector<int> w = {16, 5, 5, 8, 8, 9, 11, 11, 18};
  row(out, {"source", "d cm", "n", "detect%", "FP %", "DETECT%", "brake %", "react ms", "react 95% CI"}, w);
  for (const auto& p : paper::kObstacle)
    row(out, {"printed", std::to_string(p.distance_cm), std::to_string(p.samples), f("%.1f", p.detection_pct),
              f("%.1f", p.false_positive_pct), "-", f("%.0f", p.response_ms), "-",
              interval(p.ci_low_ms, p.ci_high_ms, "%.1f")},
        w);
  for (const auto& [config, v] : o) {
    const FalsePositives& fp = v.false_positives;
    for (const BenchRow& r : v.rows)
      row(out, {config, f("%.0f", r.distance_cm), std::to_string(r.encounters), f("%.1f", r.detection_pct),
                f("%.2f", fp.false_positive_pct), f("%.0f", r.recognized_pct), f("%.0f", r.braked_pct),
                m(r.reaction_ms, "%.0f"), ci(r.reaction_ms, "%.0f")},
          w);
    out << "    " << config << ": false positives = near readings on the obstacle-free course: "
        << f("%.0f", fp.near_pings) << " of " << f("%.0f", fp.pings) << " pings; false DETECT entries "
        << fp.false_detect_entries << " over " << f("%.2f", fp.km) << " km\n";
  }
}

void fsm(std::ostream& out, const std::map<std::string, Fsm>& s) {
  out << "\nTable VII - state machine (s)\n";
  const std::vector<int> w = {16, 22, 7, 7, 9, 16};
  row(out, {"source", "metric", "mean", "sd", "success", "95% CI"}, w);
  for (const auto& p : paper::kFsm)
    row(out, {"printed", p.metric, f("%.2f", p.mean_s), f("%.2f", p.sd_s), f("%.0f%%", p.success_pct),
              interval(p.ci_low_s, p.ci_high_s, "%.2f")},
        w);
  const std::pair<FsmTiming Fsm::*, const char*> rows[] = {{&Fsm::detect_to_avoid, "Detect to avoid"},
                                                           {&Fsm::avoid_completion, "Avoid completion"},
                                                           {&Fsm::reacquisition, "Line reacquisition"},
                                                           {&Fsm::recovery, "Recovery from loss"},
                                                           {&Fsm::detect_to_brake, "(DETECT to brake)"}};
  for (const auto& [config, v] : s)
    for (const auto& [timing, name] : rows) {
      const FsmTiming& r = v.*timing;
      row(out, {config, name, m(r.s), m(r.s, "%.2f", &Summary::stddev), f("%.0f%%", r.success_pct), ci(r.s)}, w);
    }
}

void power(std::ostream& out, const std::map<std::string, Power>& p) {
  using namespace paper;
  out << "\nTable VIII - duty per operating mode (paper's currents), weighted current and runtime\n";
  const std::vector<int> w = {24, 9, 9, 9};
  std::vector<std::string> head = {"mode", "mA", "printed %"};
  for (const auto& [config, v] : p) head.push_back(config + " %");
  row(out, head, w);
  for (size_t i = 0; i < kPower.size(); ++i) {
    const auto& r = kPower[i];
    std::vector<std::string> cells = {r.mode, f("%.0f", r.current_ma), f("%.0f", r.duty_pct)};
    for (const auto& [config, v] : p) cells.push_back(f("%.1f", v.modes.at(i).duty_pct));
    row(out, cells, w);
  }
  std::vector<std::string> ma = {"weighted (mA)", "", f("%.0f", kWeightedMa)}, h = {"runtime (h)", "", f("%.1f", kRuntimeH)};
  for (const auto& [config, v] : p) {
    ma.push_back(f("%.0f", v.weighted_ma));
    h.push_back(f("%.1f", v.runtime_h));
  }
  row(out, ma, w);
  row(out, h, w);
}

void ablation(std::ostream& out, const std::vector<AblationRow>& a) {
  out << "\nAblations (tuned default vs one change, same robots)\n";
  for (const AblationRow& r : a) {
    const AblationResult& x = r.result;
    const AblationResult& b = r.baseline;
    std::string what;
    if (r.protocol == "tracking")
      what = "completed " + frac(x.completed, x.trials) + " (default " + std::to_string(b.completed) + "), error " +
             f("%.2f", x.error_mean_cm) + " cm (default " + f("%.2f", b.error_mean_cm) + "), progress " +
             f("%.1f", x.progress_m_mean) + " m";
    else if (r.protocol == "encounter")
      what = "avoided " + frac(x.avoided, x.trials) + " (default " + std::to_string(b.avoided) + "), contact " +
             std::to_string(x.contact) + " (default " + std::to_string(b.contact) + "), stop gap " +
             f("%.1f", x.stop_gap_cm_mean) + " cm (default " + f("%.1f", b.stop_gap_cm_mean) + ")";
    else
      what = "stopped " + frac(x.gave_up, x.trials) + " (default " + std::to_string(b.gave_up) + "), searching " +
             f("%.0f", x.search_s_mean) + " s (default " + f("%.0f", b.search_s_mean) + ")";
    out << "  " << r.config << ": " << what << "\n";
  }
}

}  // namespace

void print_tune(std::ostream& out, const Tune& t) {
  using namespace paper;
  out << "\nZiegler-Nichols Type 2 on the twin (config " << t.config << ", base PWM " << t.base_pwm << ", Ki = Kd = 0, "
      << f("%.0f", t.straight_cm / 100) << " m straight)\n";
  const std::vector<int> w = {10, 8, 18, 10, 12, 11};
  row(out, {"Kp", "on line", "verdict", "T s", "ampl. cm", "error cm"}, w);
  for (const TunePoint& p : t.points)
    row(out, {f("%.1f", p.kp), frac(p.on_line, p.seeds), p.verdict, f("%.2f", p.period_s), f("%.2f", p.amplitude_cm),
              f("%.2f", p.error_mean_cm)},
        w);
  out << "\n  units: Kp in PWM per unit error (e = (S_L - S_R)/2, -0.5..0.5), Ki in PWM per unit error-second,\n"
         "         Kd in PWM-second per unit error, T_u in s\n";
  const std::vector<int> w2 = {34, 9, 8, 9, 9, 9, 12, 9};
  row(out, {"", "K_u", "T_u s", "Kp", "Ki", "Kd", "course err", "done"}, w2);
  row(out, {"paper (printed)", f("%.1f", kKu), f("%.2f", kTuS), f("%.1f", kZnKp), f("%.1f", kZnKi), f("%.3f", kZnKd),
            f("%.2f", kPid.mean_cm), "-"},
      w2);
  row(out, {"paper fine-tuned (printed)", "", "", f("%.1f", kFineKp), f("%.1f", kFineKi), f("%.2f", kFineKd), "", ""}, w2);
  for (const TunedGains& g : t.gains) {
    std::string ku, tu;
    if (g.name == "zn-first") {
      ku = f("%.1f", t.ku_first);
      tu = f("%.2f", t.tu_first_s);
    } else if (g.name == "zn-edge") {
      ku = f("%.1f", t.ku_edge);
      tu = f("%.2f", t.tu_edge_s);
    }
    std::string err = "-", done = "-";
    if (g.course) {
      err = m(g.course->error_cm);
      done = frac(g.course->completed, g.course->trials);
    }
    row(out, {"twin: " + g.source, ku, tu, f("%.2f", g.kp), f("%.2f", g.ki), f("%.3f", g.kd), err, done}, w2);
  }
  if (!t.found) out << "  no Kp of the grid gave a sustained oscillation\n";
  else out << "  stability edge: " << t.edge_reason << "\n";
}

void print_results(std::ostream& out, const ExperimentResults& r) {
  if (!r.tracking.empty()) tracking(out, r.tracking);
  if (!r.speed.empty()) speed(out, r.speed);
  if (!r.obstacle.empty()) obstacle(out, r.obstacle);
  if (!r.fsm.empty()) fsm(out, r.fsm);
  if (!r.power.empty()) power(out, r.power);
  if (!r.ablation.empty()) ablation(out, r.ablation);
  if (r.tune) print_tune(out, *r.tune);
}

}  // namespace lmsim::experiment
