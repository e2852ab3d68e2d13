#include "sim/experiment/report_text.h"

#include <cstdio>
#include <string>

#include "sim/experiment/paper_values.h"

namespace lmsim::experiment {
namespace {

using nlohmann::json;

std::string f(const char* fmt, double v) {
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

// "mean" of a summary, or "-" when it has no samples.
std::string m(const json& s, const char* fmt = "%.2f", const char* key = "mean") {
  if (!s.is_object() || !s.contains(key) || s[key].is_null()) return "-";
  return f(fmt, s[key].get<double>());
}

std::string ci(const json& s, const char* fmt = "%.2f") {
  if (!s.is_object() || !s.contains("ci95")) return "-";
  return "[" + f(fmt, s["ci95"][0].get<double>()) + ", " + f(fmt, s["ci95"][1].get<double>()) + "]";
}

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

void tracking(std::ostream& out, const json& t) {
  out << "\nTable IV - tracking error at base PWM 150 (per-trial mean |lateral error|, cm)\n";
  const std::vector<int> w = {22, 6, 9, 7, 7, 7, 7, 16};  // the CI "[0.53, 0.57]" is the widest cell
  row(out, {"source / control", "n", "done", "mean", "sd", "min", "max", "95% CI"}, w);
  using namespace paper;
  for (const auto* p : {&kOnOff, &kPid})
    row(out, {std::string("printed ") + p->control, std::to_string(kTrackingN), "-", f("%.2f", p->mean_cm),
              f("%.2f", p->sd_cm), f("%.2f", p->min_cm), f("%.2f", p->max_cm),
              "[" + f("%.2f", p->ci_low_cm) + ", " + f("%.2f", p->ci_high_cm) + "]"},
        w);
  for (auto it = t.begin(); it != t.end(); ++it) {
    for (const char* c : {"onoff", "pid"}) {
      const json& g = (*it)[c];
      const json& e = g["error_cm"];
      row(out, {it.key() + " " + c, std::to_string(g["trials"].get<int>()),
                std::to_string(g["completed"].get<int>()), m(e), m(e, "%.2f", "sd"), m(e, "%.2f", "min"),
                m(e, "%.2f", "max"), ci(e)},
          w);
    }
    const json& v = *it;
    if (v.contains("welch"))
      out << "    " << it.key() << ": improvement " << f("%.1f", v.value("improvement_mean_pct", 0.0))
          << " % (mean), " << f("%.1f", v.value("improvement_sd_pct", 0.0)) << " % (sd); Welch t "
          << f("%.2f", v["welch"]["t"].get<double>()) << ", df " << f("%.1f", v["welch"]["df"].get<double>())
          << ", p (one-tailed) " << f("%.2g", v["welch"]["p_one_tailed"].get<double>()) << "; Cohen's d "
          << f("%.2f", v["cohens_d"].get<double>()) << "\n";
    if (v.contains("figure")) {
      const json& fg = v["figure"];
      out << "    " << it.key() << ": Fig. (two 90 deg curves, first 10 s) RMSE pid " << m(fg["pid"]["rmse_cm"])
          << " cm, on-off " << m(fg["onoff"]["rmse_cm"]) << " cm  (paper 0.32 / 1.84)\n";
    }
  }
  out << "    printed: improvement 43.3 % / 34.6 %, p < 0.001, df 98, d 2.34\n";
}

void speed(std::ostream& out, const json& s) {
  out << "\nTable V - speed sweep (per-trial mean |lateral error|)\n";
  const std::vector<int> w = {16, 5, 5, 8, 9, 8, 7, 7, 8, 8};
  row(out, {"source", "PWM", "n", "done", "v_str m/s", "v_run", "mean cm", "sd cm", "max cm", "RMSE cm"}, w);
  for (const auto& p : paper::kSpeed)
    row(out, {"printed", std::to_string(p.pwm), "40", "-", f("%.2f", p.speed_m_s), "-", f("%.2f", p.mean_cm),
              f("%.2f", p.sd_cm), f("%.1f", p.max_cm), f("%.2f", p.rmse_cm)},
        w);
  for (auto it = s.begin(); it != s.end(); ++it)
    for (const json& r : *it)
      row(out, {it.key(), std::to_string(r["pwm"].get<int>()), std::to_string(r["trials"].get<int>()),
                f("%.0f%%", 100 * r["completion"].get<double>()), m(r["straight_speed_m_s"]),
                m(r["course_speed_m_s"]), m(r["error_cm"]), m(r["error_cm"], "%.2f", "sd"),
                m(r["error_cm"], "%.2f", "max"), f("%.2f", r["rmse_pooled_cm"].get<double>())},
          w);
  out << "    v_str: on the 5 m straight; v_run: progress / run time over the whole course\n";
}

void obstacle(std::ostream& out, const json& o) {
  out << "\nTable VI - obstacle detection (held robot, box d cm ahead, 2 s of pings each;\n"
         "           react = first near reading to the brake command)\n";
  const std::vector<int> w = {16, 5, 5, 8, 8, 9, 11, 11, 18};
  row(out, {"source", "d cm", "n", "detect%", "FP %", "DETECT%", "brake %", "react ms", "react 95% CI"}, w);
  for (const auto& p : paper::kObstacle)
    row(out, {"printed", std::to_string(p.distance_cm), "25", f("%.1f", p.detection_pct),
              f("%.1f", p.false_positive_pct), "-", f("%.0f", p.response_ms), "-",
              "[" + f("%.1f", p.ci_low_ms) + ", " + f("%.1f", p.ci_high_ms) + "]"},
        w);
  for (auto it = o.begin(); it != o.end(); ++it) {
    const json& fp = (*it)["false_positives"];
    for (const json& r : (*it)["rows"])
      row(out, {it.key(), f("%.0f", r["distance_cm"].get<double>()), std::to_string(r["encounters"].get<int>()),
                f("%.1f", r["detection_pct"].get<double>()), f("%.2f", fp["false_positive_pct"].get<double>()),
                f("%.0f", r["recognized_pct"].get<double>()), f("%.0f", r["braked_pct"].get<double>()),
                m(r["reaction_ms"], "%.0f"), ci(r["reaction_ms"], "%.0f")},
          w);
    out << "    " << it.key() << ": false positives = near readings on the obstacle-free course: "
        << f("%.0f", fp["near_pings"].get<double>()) << " of " << f("%.0f", fp["pings"].get<double>())
        << " pings; false DETECT entries " << fp["false_detect_entries"].get<int>() << " over "
        << f("%.2f", fp["km"].get<double>()) << " km\n";
  }
}

void fsm(std::ostream& out, const json& s) {
  out << "\nTable VII - state machine (s)\n";
  const std::vector<int> w = {16, 22, 7, 7, 9, 16};
  row(out, {"source", "metric", "mean", "sd", "success", "95% CI"}, w);
  for (const auto& p : paper::kFsm)
    row(out, {"printed", p.metric, f("%.2f", p.mean_s), f("%.2f", p.sd_s), f("%.0f%%", p.success_pct),
              "[" + f("%.2f", p.ci_low_s) + ", " + f("%.2f", p.ci_high_s) + "]"},
        w);
  const std::pair<const char*, const char*> rows[] = {{"detect_to_avoid", "Detect to avoid"},
                                                      {"avoid_completion", "Avoid completion"},
                                                      {"reacquisition", "Line reacquisition"},
                                                      {"recovery", "Recovery from loss"},
                                                      {"detect_to_brake", "(DETECT to brake)"}};
  for (auto it = s.begin(); it != s.end(); ++it)
    for (const auto& [key, name] : rows) {
      const json& r = (*it)[key];
      row(out, {it.key(), name, m(r["s"]), m(r["s"], "%.2f", "sd"), f("%.0f%%", r["success_pct"].get<double>()),
                ci(r["s"])},
          w);
    }
}

void power(std::ostream& out, const json& p) {
  out << "\nTable VIII - duty per operating mode (paper's currents), weighted current and runtime\n";
  const std::vector<int> w = {24, 9, 9, 9};
  std::vector<std::string> head = {"mode", "mA", "printed %"};
  for (auto it = p.begin(); it != p.end(); ++it) head.push_back(it.key() + " %");
  row(out, head, w);
  for (size_t i = 0; i < paper::kPower.size(); ++i) {
    const auto& r = paper::kPower[i];
    std::vector<std::string> cells = {r.mode, f("%.0f", r.current_ma), f("%.0f", r.duty_pct)};
    for (auto it = p.begin(); it != p.end(); ++it) cells.push_back(f("%.1f", (*it)["modes"][i]["duty_pct"].get<double>()));
    row(out, cells, w);
  }
  std::vector<std::string> ma = {"weighted (mA)", "", "412"}, h = {"runtime (h)", "", "5.2"};
  for (auto it = p.begin(); it != p.end(); ++it) {
    ma.push_back(f("%.0f", (*it)["weighted_ma"].get<double>()));
    h.push_back(f("%.1f", (*it)["runtime_h"].get<double>()));
  }
  row(out, ma, w);
  row(out, h, w);
}

void ablation(std::ostream& out, const json& a) {
  out << "\nAblations (tuned default vs one change, same robots)\n";
  for (const json& r : a) {
    const json& x = r["result"];
    const json& b = r["baseline"];
    const std::string p = r["protocol"];
    std::string what;
    if (p == "tracking")
      what = "completed " + std::to_string(x["completed"].get<int>()) + "/" + std::to_string(x["trials"].get<int>()) +
             " (default " + std::to_string(b["completed"].get<int>()) + "), error " +
             f("%.2f", x["error_mean_cm"].get<double>()) + " cm (default " + f("%.2f", b["error_mean_cm"].get<double>()) +
             "), progress " + f("%.1f", x["progress_m_mean"].get<double>()) + " m";
    else if (p == "encounter")
      what = "avoided " + std::to_string(x["avoided"].get<int>()) + "/" + std::to_string(x["trials"].get<int>()) +
             " (default " + std::to_string(b["avoided"].get<int>()) + "), contact " +
             std::to_string(x["contact"].get<int>()) + " (default " + std::to_string(b["contact"].get<int>()) +
             "), stop gap " + f("%.1f", x["stop_gap_cm_mean"].get<double>()) + " cm (default " +
             f("%.1f", b["stop_gap_cm_mean"].get<double>()) + ")";
    else
      what = "stopped " + std::to_string(x["gave_up"].get<int>()) + "/" + std::to_string(x["trials"].get<int>()) +
             " (default " + std::to_string(b["gave_up"].get<int>()) + "), searching " +
             f("%.0f", x["search_s_mean"].get<double>()) + " s (default " + f("%.0f", b["search_s_mean"].get<double>()) + ")";
    out << "  " << r["config"].get<std::string>() << ": " << what << "\n";
  }
}

}  // namespace

void print_tune(std::ostream& out, const json& t) {
  out << "\nZiegler-Nichols Type 2 on the twin (config " << t["config"].get<std::string>() << ", base PWM "
      << t["base_pwm"].get<int>() << ", Ki = Kd = 0, " << f("%.0f", t["straight_cm"].get<double>() / 100)
      << " m straight)\n";
  const std::vector<int> w = {10, 8, 18, 10, 12, 11};
  row(out, {"Kp", "on line", "verdict", "T s", "ampl. cm", "error cm"}, w);
  for (const json& p : t["points"])
    row(out, {f("%.1f", p["kp"].get<double>()), std::to_string(p["on_line"].get<int>()) + "/" +
                                                       std::to_string(p["seeds"].get<int>()),
              p["verdict"].get<std::string>(), f("%.2f", p["period_s"].get<double>()),
              f("%.2f", p["amplitude_cm"].get<double>()), f("%.2f", p["error_mean_cm"].get<double>())},
        w);
  out << "\n  units: Kp in PWM per unit error (e = (S_L - S_R)/2, -0.5..0.5), Ki in PWM per unit error-second,\n"
         "         Kd in PWM-second per unit error, T_u in s\n";
  const std::vector<int> w2 = {34, 9, 8, 9, 9, 9, 12, 9};
  row(out, {"", "K_u", "T_u s", "Kp", "Ki", "Kd", "course err", "done"}, w2);
  row(out, {"paper (printed)", "8.5", "0.40", "5.1", "25.5", "0.255", "1.18", "-"}, w2);
  row(out, {"paper fine-tuned (printed)", "", "", "4.8", "22.0", "0.18", "", ""}, w2);
  for (const json& g : t["gains"]) {
    std::string ku, tu;
    if (g["name"] == "zn-first") {
      ku = f("%.1f", t["ku_first"].get<double>());
      tu = f("%.2f", t["tu_first_s"].get<double>());
    } else if (g["name"] == "zn-edge") {
      ku = f("%.1f", t["ku_edge"].get<double>());
      tu = f("%.2f", t["tu_edge_s"].get<double>());
    }
    std::string err = "-", done = "-";
    if (g.contains("course")) {
      err = m(g["course"]["error_cm"]);
      done = std::to_string(g["course"]["completed"].get<int>()) + "/" + std::to_string(g["course"]["trials"].get<int>());
    }
    row(out, {"twin: " + g["source"].get<std::string>(), ku, tu, f("%.2f", g["kp"].get<double>()),
              f("%.2f", g["ki"].get<double>()), f("%.3f", g["kd"].get<double>()), err, done},
        w2);
  }
  if (!t["found"].get<bool>()) out << "  no Kp of the grid gave a sustained oscillation\n";
  else out << "  stability edge: " << t["edge_reason"].get<std::string>() << "\n";
}

void print_results(std::ostream& out, const json& r) {
  if (r.contains("tracking")) tracking(out, r["tracking"]);
  if (r.contains("speed")) speed(out, r["speed"]);
  if (r.contains("obstacle")) obstacle(out, r["obstacle"]);
  if (r.contains("fsm")) fsm(out, r["fsm"]);
  if (r.contains("power")) power(out, r["power"]);
  if (r.contains("ablation")) ablation(out, r["ablation"]);
  if (r.contains("tune")) print_tune(out, r["tune"]);
}

}  // namespace lmsim::experiment
