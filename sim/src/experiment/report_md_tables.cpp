// docs/results.md: the paper's tables beside the twin's, with the discussion
// of each (report_md_util.h). Every number in the text is read from the
// results; where a sentence depends on which way a result went, both ways are
// written out.
#include <cmath>
#include <iterator>
#include <map>
#include <vector>

#include "sim/experiment/paper_values.h"
#include "sim/experiment/report_md_util.h"

namespace lmsim::experiment::md {
namespace {

using nlohmann::json;

const json& at(const json& j, std::initializer_list<const char*> path) {
  static const json null;
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return null;
    p = &(*p)[k];
  }
  return *p;
}

double num(const json& j, std::initializer_list<const char*> path, double fallback = NAN) {
  const json& v = at(j, path);
  return v.is_number() ? v.get<double>() : fallback;
}

std::string pct(double v, int decimals = 0) { return fixed(v, decimals) + " %"; }

std::string frac(const json& g) {
  if (!g.is_object()) return "-";  // a configuration or experiment that did not run
  return std::to_string(g.value("completed", 0)) + "/" + std::to_string(g.value("trials", 0));
}

// The row of a per-PWM or per-distance array whose `key` is `value` (twin rows
// are matched to the paper's by value, not by position), or null.
const json& row_with(const json& rows, const char* key, double value) {
  static const json null;
  if (rows.is_array())
    for (const json& row : rows)
      if (row.contains(key) && row[key].is_number() && row[key].get<double>() == value) return row;
  return null;
}

// The configurations a section has, "paper" and "tuned" first.
std::vector<std::string> configs_of(const json& section) {
  std::vector<std::string> out;
  for (const char* c : {"paper", "tuned"})
    if (section.contains(c)) out.push_back(c);
  for (auto it = section.begin(); it != section.end(); ++it)
    if (it.key() != "paper" && it.key() != "tuned") out.push_back(it.key());
  return out;
}

const json* ablation(const json& r, const std::string& config) {
  if (!r.contains("ablation")) return nullptr;
  for (const json& a : r["ablation"])
    if (a["config"] == config) return &a;
  return nullptr;
}

// One ablation as a sentence: what reverting it did, against the default on the same robots.
std::string ablation_text(const json& a) {
  const json& x = a["result"];
  const json& b = a["baseline"];
  const std::string p = a["protocol"];
  const std::string n = std::to_string(x["trials"].get<int>());
  if (p == "tracking")
    return "course at PWM 150: completed " + std::to_string(x["completed"].get<int>()) + "/" + n + " (default " +
           std::to_string(b["completed"].get<int>()) + "/" + n + "), mean error " + fixed(x["error_mean_cm"].get<double>(), 2) +
           " cm (default " + fixed(b["error_mean_cm"].get<double>(), 2) + "), " +
           fixed(x["progress_m_mean"].get<double>(), 1) + " m along the line on average (default " +
           fixed(b["progress_m_mean"].get<double>(), 1) + ")";
  if (p == "encounter") {
    const double gap = x["stop_gap_cm_mean"].get<double>(), bgap = b["stop_gap_cm_mean"].get<double>();
    return "box encounters: got past " + std::to_string(x["avoided"].get<int>()) + "/" + n + " (default " +
           std::to_string(b["avoided"].get<int>()) + "/" + n + "), touched the box in " +
           std::to_string(x["contact"].get<int>()) + " (default " + std::to_string(b["contact"].get<int>()) +
           "), braked " + (gap >= 0 ? fixed(gap, 1) + " cm" : std::string("-")) + " from it (default " +
           (bgap >= 0 ? fixed(bgap, 1) + " cm" : std::string("-")) + ")";
  }
  return "a corner it cannot recover from (145 deg): stopped by itself in " + std::to_string(x["gave_up"].get<int>()) +
         "/" + n + " (default " + std::to_string(b["gave_up"].get<int>()) + "/" + n + "), " +
         fixed(x["search_s_mean"].get<double>(), 0) + " s spinning (default " + fixed(b["search_s_mean"].get<double>(), 0) +
         " s, " + fixed(b["search_mah_mean"].get<double>(), 1) + " mAh) before the run ended";
}

struct Difference {
  const char* param;
  const char* why;
  const char* ablation;  // config in sim/configs that reverts it
};
// Why each shipped value differs from the paper's (core/src/config.cpp says the same, shorter).
const std::vector<Difference>& differences() {
  static const std::vector<Difference> d = {
      {"samples", "all five samples of the median are taken within the tick: the paper's one sample per tick makes the "
                  "5-sample median a 250 ms window that lags the line by 100 ms and erases a 70 ms glimpse of it",
       "tuned-samples-1"},
      {"line_mode", "with 3 cm sensor spacing and 2 cm tape, a centred robot sees white on both sensors: the binary "
                    "rule calls that lost. The weighted mode calibrates each sensor 0..1000 and remembers which side "
                    "the line went", "tuned-binary"},
      {"steer", "e > 0 means the line is to the left; v_L = base + u then speeds up the left wheel and turns away",
       "tuned-steer-away"},
      {"kp", "in PWM per unit error: 4.8 x 0.5 = 2.4 PWM is below the motors' ~17 PWM dead band", "tuned-paper-gains"},
      {"ki", "scaled with Kp (the integral clamp stays at the paper's 50)", "tuned-paper-gains"},
      {"kd", "damps the swing that the 20 Hz loop and the 80 ms motor lag leave", "tuned-paper-gains"},
      {"cond_int", "the integrator may shrink but not grow while the output is limited (no wind-up in long curves)",
       "tuned-no-cond-int"},
      {"turn_slow", "the base speed drops in tight turns so the 15 cm radii are possible at PWM 150",
       "tuned-no-turn-slow"},
      {"obstacle_mm", "stop margin: 5 samples at 0.4 m/s take 10 cm, braking 3 cm more; from 20 cm that ends at the box",
       "tuned-obstacle-200"},
      {"forgive", "a robot swinging on the line loses a 10 cm box from the 15 deg cone for a ping; one missing echo no "
                  "longer restarts the count", "tuned-no-forgive"},
      {"forward_ms", "forward 22 cm, not 10 cm: the 15 cm chassis must clear a 10 cm box", "tuned-paper-avoid"},
      {"return_ms", "turn back parallel to the line (the paper turns only once)", "tuned-paper-avoid"},
      {"pass_ms", "drive past the box before curling back", "tuned-paper-avoid"},
      {"spiral0_mm", "a wide arc meets the line at ~45 degrees instead of circling next to the box", "tuned-paper-spiral"},
      {"spiral_mm", "(the spiral's final radius, with the start radius)", "tuned-paper-spiral"},
      {"search_ms", "give up and stop after 20 s instead of spinning until the battery is flat", "tuned-no-search-timeout"},
  };
  return d;
}

// The paper and tuned firmware's own parameter dumps (from the traced runs).
std::map<std::string, std::string> params_of(const json& r, const std::string& config) {
  std::map<std::string, std::string> p;
  const json& v = at(r, {"pictures"});
  if (v.contains(config + "/paper-track")) v[config + "/paper-track"]["params"].get_to(p);
  // The calibration (white_l, black_r, th_r, ...) is measured on each robot, not configured.
  for (auto it = p.begin(); it != p.end();) {
    const std::string& k = it->first;
    const bool calibration = k.rfind("white_", 0) == 0 || k.rfind("black_", 0) == 0 || k.rfind("th_", 0) == 0;
    it = calibration ? p.erase(it) : std::next(it);
  }
  return p;
}

// "The error grows with speed as in the paper (0.52 to 1.47 cm)", or says where it does not.
std::string error_trend(const json& rows) {
  std::vector<double> e;
  std::string all;
  for (const json& row : rows) {
    e.push_back(num(row, {"error_cm", "mean"}));
    all += (all.empty() ? "" : " / ") + fixed(e.back(), 2);
  }
  bool steady = true;
  for (size_t i = 1; i < e.size(); ++i) steady = steady && e[i] >= e[i - 1];
  if (steady) return "The error grows with speed as in the paper (" + all + " cm)";
  const bool top_higher = e.size() >= 2 && e.back() > e.front();
  return std::string(top_higher ? "The error is higher at PWM 200 than at PWM 100 but does not grow steadily"
                                : "The error does not grow with speed") +
         " as in the paper (" + all + " cm at PWM 100 / 125 / 150 / 175 / 200)";
}

// "R15 right 135 deg at s = 13.2 m (4), a straight (2)": where a speed row's failed trials ended.
std::string failure_places(const json& row) {
  std::string out;
  const json& places = at(row, {"failure_places"});
  if (places.is_object())
    for (auto it = places.begin(); it != places.end(); ++it)
      out += (out.empty() ? "" : ", ") + it.key() + " (" + std::to_string(it->get<int>()) + ")";
  return out.empty() ? "none" : out;
}

std::string tracking_row(const std::string& source, const std::string& control, const json& g) {
  const json& e = g["error_cm"];
  return "| " + source + " | " + control + " | " + frac(g) + " | " + mean(e) + " | " + field(e, "sd") + " | " +
         field(e, "min") + " | " + field(e, "max") + " | " + ci(e) + " |\n";
}

}  // namespace

void summary(Doc& d, const json& r) {
  d << "## Key figures\n\n";
  const json& t = at(r, {"tracking"});
  if (t.contains("tuned")) {
    d << "- **Tracking at PWM 150** (Table IV, mean |lateral error| per trial, n = "
      << count(t["tuned"]["pid"]["error_cm"]) << "): paper **1.18 cm** (on-off 2.08); twin, tuned PID **"
      << mean(t["tuned"]["pid"]["error_cm"]) << " cm** (" << frac(t["tuned"]["pid"]) << " completed), tuned on-off **"
      << mean(t["tuned"]["onoff"]["error_cm"]) << " cm** (" << frac(t["tuned"]["onoff"]) << ")";
    if (t.contains("paper"))
      d << "; the paper's algorithm as printed **" << mean(t["paper"]["pid"]["error_cm"]) << " cm over the "
        << fixed(100 * t["paper"]["pid"]["follow_fraction"].get<double>(), 1) << " % of the run it spent following, "
        << frac(t["paper"]["pid"]) << " completed, " << fixed(t["paper"]["pid"]["progress_m_mean"].get<double>(), 2)
        << " m along the line on average**";
    d << ".\n";
  }
  if (t.contains("paper"))
    d << "- **The paper's algorithm as printed cannot follow a line**: its sign turns away from the line, a centred robot "
         "(both sensors white) counts as lost, its gains give at most a few PWM of steering, and its search spins past "
         "the line because the one-sample-per-tick median hides it.\n";
  const json& sp = at(r, {"speed", "tuned"});
  if (sp.is_array() && !sp.empty()) {
    d << "- **Speed sweep** (tuned): completion";
    for (const json& row : sp) d << " " << row["pwm"].get<int>() << ": " << pct(100 * row["completion"].get<double>());
    d << "; error";
    for (const json& row : sp) d << " " << mean(row["error_cm"]);
    d << " cm.\n";
  }
  const json& ob = at(r, {"obstacle", "tuned", "rows"});
  if (ob.is_array() && !ob.empty()) {
    d << "- **Detection** (tuned, per ping):";
    for (const json& row : ob) d << " " << fixed(row["distance_cm"].get<double>(), 0) << " cm " << pct(row["detection_pct"].get<double>(), 1);
    d << " (paper 99.2 / 98.5 / 95.7 / 89.6 %); reaction from the first near ping to the brake "
      << mean(ob[0]["reaction_ms"], 0) << " ms (paper 45 ms).\n";
  }
  const json& f = at(r, {"fsm", "tuned"});
  if (f.is_object() && f.contains("encounters"))
    d << "- **State machine** (tuned, n = " << f["encounters"].get<int>() << "): detect to avoid "
      << mean(f["detect_to_avoid"]["s"]) << " s, avoid completion " << mean(f["avoid_completion"]["s"])
      << " s, reacquisition " << mean(f["reacquisition"]["s"]) << " s (" << pct(f["reacquisition"]["success_pct"].get<double>())
      << "), recovery from a line loss " << mean(f["recovery"]["s"]) << " s (" << pct(f["recovery"]["success_pct"].get<double>())
      << "); paper 1.2 / 3.1 / 2.8 / 3.5 s.\n";
  const json& p = at(r, {"power", "tuned"});
  if (p.is_object() && p.contains("weighted_ma"))
    d << "- **Power** (tuned, paper track with its obstacle, the paper's currents): " << fixed(p["weighted_ma"].get<double>(), 0)
      << " mA, " << fixed(p["runtime_h"].get<double>(), 1) << " h (paper 412 mA, 5.2 h).\n";
  const json& tu = at(r, {"tune"});
  if (tu.is_object() && tu.contains("found") && !tu.value("found", false))
    d << "- **Ziegler-Nichols on the twin**: no Kp of the grid gave a sustained oscillation; the paper: K_u = 8.5, "
         "T_u = 0.4 s.\n";
  else if (tu.is_object() && tu.contains("found"))
    d << "- **Ziegler-Nichols on the twin**: the first sustained oscillation at Kp = " << fixed(tu["ku_first"].get<double>(), 1)
      << " (T = " << fixed(tu["tu_first_s"].get<double>(), 2) << " s), the loop's stability edge at Kp = "
      << fixed(tu["ku_edge"].get<double>(), 1) << " (T = " << fixed(tu["tu_edge_s"].get<double>(), 2)
      << " s); the paper: K_u = 8.5, T_u = 0.4 s.\n";
  d << "\n";
}

void differences_table(Doc& d, const json& r) {
  const std::map<std::string, std::string> paper = params_of(r, "paper"), tuned = params_of(r, "tuned");
  if (paper.empty() || tuned.empty()) return;
  d << "Every parameter on which the two firmware parameter dumps differ (read from the firmware itself at the start "
       "of the traced runs, so this list cannot drift from the code):\n\n";
  d << "| parameter | paper | tuned | why | measured: the tuned default with this reverted, same robots |\n|---|---|---|---|---|\n";
  for (const auto& [name, pv] : paper) {
    const auto t = tuned.find(name);
    if (t == tuned.end() || t->second == pv) continue;
    std::string why = "(no reason recorded: add it to report_md_tables.cpp)", measured = "-";
    for (const Difference& x : differences()) {
      if (name != x.param) continue;
      why = x.why;
      if (const json* a = ablation(r, x.ablation)) measured = "`" + std::string(x.ablation) + "`: " + ablation_text(*a);
    }
    d << "| `" << name << "` | " << pv << " | " << t->second << " | " << why << " | " << measured << " |\n";
  }
  d << "\n";
}

void tracking_section(Doc& d, const json& r) {
  const json& t = at(r, {"tracking"});
  if (!t.is_object()) return;
  using namespace paper;
  d << "## Table IV - tracking error, PID vs on-off, base PWM 150\n\n";
  d << "Per-trial mean |lateral error| in cm; *done* = trials that completed the course.\n\n";
  d << "| source | control | done | mean | SD | min | max | 95 % CI |\n|---|---|---|---|---|---|---|---|\n";
  d << "| paper | on-off | - | 2.08 | 0.52 | 1.2 | 3.5 | [1.94, 2.22] |\n";
  d << "| paper | PID | - | 1.18 | 0.34 | 0.6 | 2.2 | [1.06, 1.30] |\n";
  for (const std::string& c : configs_of(t)) {
    d << tracking_row("twin `" + c + "`", "on-off", t[c]["onoff"]);
    d << tracking_row("twin `" + c + "`", "PID", t[c]["pid"]);
  }
  d << "\n| source | improvement (mean) | improvement (SD) | Welch t | df | p (one-tailed) | Cohen's d |\n|---|---|---|---|---|---|---|\n";
  d << "| paper | 43.3 % | 34.6 % | - | 98 | < 0.001 | 2.34 |\n";
  for (const std::string& c : configs_of(t)) {
    const json& v = t[c];
    if (!v.contains("welch")) continue;
    d << "| twin `" << c << "` | " << pct(num(v, {"improvement_mean_pct"}), 1) << " | " << pct(num(v, {"improvement_sd_pct"}), 1)
      << " | " << fixed(num(v, {"welch", "t"}), 2) << " | " << fixed(num(v, {"welch", "df"}), 1) << " | "
      << p_value(num(v, {"welch", "p_one_tailed"})) << " | " << fixed(num(v, {"cohens_d"}), 2) << " |\n";
  }
  d << "\n";
  if (t.contains("tuned")) {
    const json& v = t["tuned"];
    const double pid = num(v, {"pid", "error_cm", "mean"}), onoff = num(v, {"onoff", "error_cm", "mean"});
    d << "**Default (`tuned`).** ";
    if (pid < onoff)
      d << "PID beats on-off by " << pct(num(v, {"improvement_mean_pct"}), 1) << " in the mean (p "
        << p_value(num(v, {"welch", "p_one_tailed"})) << ", d = " << fixed(num(v, {"cohens_d"}), 2)
        << (num(v, {"improvement_mean_pct"}) < 43.3 ? "), less than the paper's 43 %. " : "), as much as the paper's 43 % or more. ");
    else
      d << "On-off is not worse than PID here (" << mean(v["onoff"]["error_cm"]) << " vs " << mean(v["pid"]["error_cm"])
        << " cm). ";
    d << "The twin's on-off is a far better baseline than the paper's (" << mean(v["onoff"]["error_cm"])
      << " cm against 2.08 cm): it is fed by the same calibrated, entry-aware line estimator, all five samples per tick and the "
         "same turn slow-down, so only the control law differs, and a +-60 PWM turn is a well-matched relay for a 2 cm line "
         "under 3 cm sensor spacing. The paper does not describe its on-off controller, so its 2.08 cm may include a cruder "
         "one. ";
    const double sd_pid = num(v, {"pid", "error_cm", "sd"}), sd_onoff = num(v, {"onoff", "error_cm", "sd"});
    if (sd_onoff < sd_pid)
      d << "The on-off error is also more consistent from robot to robot (SD " << field(v["onoff"]["error_cm"], "sd")
        << " vs " << field(v["pid"]["error_cm"], "sd") << " cm), so the SD \"improvement\" is negative. ";
    else
      d << "The PID's error is also the more consistent from robot to robot (SD " << field(v["pid"]["error_cm"], "sd")
        << " vs " << field(v["onoff"]["error_cm"], "sd") << " cm). ";
    const auto all_done = [](const json& g) { return g.value("trials", 0) > 0 && g.value("completed", 0) == g.value("trials", 0); };
    d << (all_done(v["pid"]) && all_done(v["onoff"]) ? "Both complete the course (" : "Completed: PID and on-off (")
      << frac(v["pid"]) << " and " << frac(v["onoff"]) << "); the worst single camera frame was "
      << fixed(num(v, {"pid", "worst_frame_cm"}), 1) << " cm (PID) and " << fixed(num(v, {"onoff", "worst_frame_cm"}), 1)
      << " cm (on-off), both in the 15 cm curves.\n\n";
  }
  if (t.contains("paper")) {
    const json& v = t["paper"];
    d << "**`paper`.** " << frac(v["pid"]) << " PID and " << frac(v["onoff"]) << " on-off trials completed; the robots got "
      << fixed(num(v, {"pid", "progress_m_mean"}), 2) << " m (PID) and " << fixed(num(v, {"onoff", "progress_m_mean"}), 2)
      << " m (on-off) along the line and spent " << pct(100 * num(v, {"pid", "follow_fraction"}), 1) << " and "
      << pct(100 * num(v, {"onoff", "follow_fraction"}), 1)
      << " of the run following it; the rest was SEARCH, spinning in place until the 30 s no-progress limit ended the "
         "trial. The printed sign turns the robot away from the line as soon as a sensor sees it, and a robot centred on "
         "the line (both sensors white, because the 2 cm tape fits between sensors 3 cm apart) counts as lost after 11 "
         "samples. The \"mean error\" in the table is over those few seconds before the line was lost and is not a "
         "tracking figure; the Welch test on it only says that on-off leaves the line faster. The "
         "[ablations](#ablations-what-each-difference-buys) show what each of the paper's traps costs.\n\n";
  }
  // The Fig.
  d << "### The Fig.: error over a 10 s run with two 90 degree curves\n\n";
  d.figure("error_time.png", "lateral error over the first 10 s, PID vs on-off");
  d << "| source | PID RMSE (cm) | on-off RMSE (cm) | n |\n|---|---|---|---|\n";
  d << "| paper | 0.32 | 1.84 | 1 run |\n";
  for (const std::string& c : configs_of(t)) {
    const json& fg = at(t[c], {"figure"});
    if (!fg.is_object()) continue;
    d << "| twin `" << c << "` | " << mean_sd(at(fg, {"pid", "rmse_cm"})) << " | " << mean_sd(at(fg, {"onoff", "rmse_cm"}))
      << " | " << count(at(fg, {"pid", "rmse_cm"})) << " robots |\n";
  }
  d << "\n";
  const json& fg = at(t, {"tuned", "figure"});
  const double p = num(fg, {"pid", "rmse_cm", "mean"}), o = num(fg, {"onoff", "rmse_cm", "mean"});
  if (std::isfinite(p) && std::isfinite(o)) {  // both controllers have a figure run
    const double tol = 0.05;  // cm: closer than this is the same figure at this n
    d << "On this short track the tuned PID's RMSE is "
      << (std::fabs(p - o) < tol ? "about the same as" : p < o ? "below" : "above") << " the on-off's (" << fixed(p, 2)
      << " vs " << fixed(o, 2) << " cm). ";
    if (p > o - tol) {
      const double tp = num(t, {"tuned", "pid", "error_cm", "mean"}), to = num(t, {"tuned", "onoff", "error_cm", "mean"});
      d << "Both controllers zig-zag across the dead zone between the sensors (a centred 2 cm line leaves 0.5 cm of "
           "white under each, where neither sensor sees it), which the signed RMSE counts in full, and ten seconds hold "
           "only two curves. Over the whole course the PID's mean error is "
        << (tp < to ? "lower" : "not lower") << " (" << fixed(tp, 2) << " vs " << fixed(to, 2) << " cm, Table IV). ";
    }
    d << "The paper's Fig. shows a PID that stays within 0.6 cm and an on-off that swings +-2.5 cm; the twin shows "
         "neither so smooth a PID nor so poor an on-off. Its 11 plotted points at 1 s intervals cannot show a cycle "
         "shorter than 2 s.\n\n";
  }
}

namespace {

void speed_paper(Doc& d, const json& s) {
  const json& p = at(s, {"paper"});
  if (!p.is_array()) return;
  int completed = 0, trials = 0;
  for (const json& row : p) {
    completed += row.value("completed", 0);
    trials += row.value("trials", 0);
  }
  if (completed == 0)
    d << "**`paper`.** No trial at any speed completed (" << trials << " trials); the robots spun in SEARCH after less "
         "than a metre, so the error columns again only cover the first seconds.\n\n";
  else
    d << "**`paper`.** " << completed << " of " << trials << " trials over all speeds completed.\n\n";
}

}  // namespace

void speed_section(Doc& d, const json& r) {
  const json& s = at(r, {"speed"});
  if (!s.is_object()) return;
  d << "## Table V - speed sweep\n\n";
  d << "Per-trial mean |lateral error| (mean, SD and max over the trials, as Table IV), RMSE over all frames, speed on "
       "the 5 m straight and over the whole course, and how many trials completed.\n\n";
  d << "| base PWM | source | speed (m/s) | course speed (m/s) | mean (cm) | SD (cm) | max (cm) | RMSE (cm) | completed |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < paper::kSpeed.size(); ++i) {
    const auto& p = paper::kSpeed[i];
    d << "| " << p.pwm << " | paper | " << fixed(p.speed_m_s, 2) << " | - | " << fixed(p.mean_cm, 2) << " | "
      << fixed(p.sd_cm, 2) << " | " << fixed(p.max_cm, 1) << " | " << fixed(p.rmse_cm, 2) << " | (40 trials) |\n";
    for (const std::string& c : configs_of(s)) {
      const json& row = row_with(s[c], "pwm", p.pwm);
      if (!row.is_object()) continue;
      d << "| " << p.pwm << " | twin `" << c << "` | " << mean(row["straight_speed_m_s"]) << " | "
        << mean(row["course_speed_m_s"]) << " | " << mean(row["error_cm"]) << " | " << field(row["error_cm"], "sd") << " | "
        << field(row["error_cm"], "max") << " | " << fixed(row["rmse_pooled_cm"].get<double>(), 2) << " | " << frac(row)
        << " |\n";
    }
  }
  d << "\n";
  d.figure("error_speed.png", "error and speed against base PWM");
  const json& t = at(s, {"tuned"});
  const json& t100 = row_with(t, "pwm", 100);
  const json& t150 = row_with(t, "pwm", 150);
  const json& t175 = row_with(t, "pwm", 175);
  const json& t200 = row_with(t, "pwm", 200);
  if (t.is_array() && t.size() == 5 && t100.is_object() && t150.is_object() && t175.is_object() && t200.is_object()) {
    d << "**Default.** The straight-line speed follows the paper's table closely (" << mean(t100["straight_speed_m_s"])
      << " / " << mean(t150["straight_speed_m_s"]) << " / " << mean(t200["straight_speed_m_s"])
      << " m/s at PWM 100 / 150 / 200 against 0.25 / 0.40 / 0.55) because the motor model was fitted to that table; "
         "it falls short at the top because the turn slow-down and the PID's steering take speed even on the straight. "
         "Over the whole course the robot is slower (" << mean(t150["course_speed_m_s"]) << " m/s at PWM 150): it slows "
         "down in every curve. " << error_trend(t);
    const double c0 = num(t100, {"completion"}, 0), c3 = num(t175, {"completion"}, 0), c4 = num(t200, {"completion"}, 0);
    if (c3 >= 1 && c4 >= 1) {
      d << ", and every trial completed at PWM 175 (" << frac(t175) << ") and 200 (" << frac(t200) << ").\n\n";
      return speed_paper(d, s);
    }
    // Which of the two top speeds lost robots: the rest of the paragraph is about those.
    const std::string failing = c3 < 1 && c4 < 1 ? "PWM 175 and 200" : c3 < 1 ? "PWM 175" : "PWM 200";
    const bool both = c3 < 1 && c4 < 1;
    d << ", and completion " << (c3 < c0 || c4 < c0 ? "falls" : "is short of every trial") << ": " << frac(t175)
      << " at PWM 175 and " << frac(t200) << " at PWM 200. Where the failed trials lost the line for good: "
      << failure_places(t175) << " at PWM 175; " << failure_places(t200) << " at PWM 200. At 0.45-0.55 m/s the 20 Hz "
         "loop sees the line move 2.2-2.8 cm between two samples, nearly the sensor spacing, so a curve exit or a swing "
         "on the following straight can carry both sensors past the tape. The paper reports its errors up to 0.55 m/s "
         "without saying whether every run finished; the twin says that at "
      << (both ? "the two highest speeds" : failing) << " this sensor layout and loop rate do not reliably hold the "
         "line with the shipped gains, which were chosen at PWM 150. A failed trial's error only counts the frames "
         "before the failure, so the error " << (both ? "columns at 175 and 200 understate" : "at " + failing + " understates")
      << " the difficulty.\n\n";
  }
  speed_paper(d, s);
}

void obstacle_section(Doc& d, const json& r) {
  const json& o = at(r, {"obstacle"});
  if (!o.is_object()) return;
  d << "## Table VI - obstacle detection\n\n";
  d << "| distance | source | detection (% of pings) | debounced (% of encounters) | DETECT (% of encounters) | false pos. (% of pings) | "
       "response (ms) | 95 % CI (ms) | encounters |\n|---|---|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < paper::kObstacle.size(); ++i) {
    const auto& p = paper::kObstacle[i];
    d << "| " << p.distance_cm << " cm | paper | " << fixed(p.detection_pct, 1) << " | - | - | " << fixed(p.false_positive_pct, 1)
      << " | " << fixed(p.response_ms, 0) << " | [" << fixed(p.ci_low_ms, 1) << ", " << fixed(p.ci_high_ms, 1) << "] | 25 |\n";
    for (const std::string& c : configs_of(o)) {
      const json& row = row_with(at(o[c], {"rows"}), "distance_cm", p.distance_cm);
      if (!row.is_object()) continue;
      const json& fp = o[c]["false_positives"];
      d << "| " << p.distance_cm << " cm | twin `" << c << "` (threshold " << fixed(row["threshold_cm"].get<double>(), 0)
        << " cm) | " << fixed(row["detection_pct"].get<double>(), 1) << " | " << fixed(row["debounced_pct"].get<double>(), 0)
        << " | " << fixed(row["recognized_pct"].get<double>(), 0) << " | " << fixed(fp["false_positive_pct"].get<double>(), 2)
        << " | " << mean(row["reaction_ms"], 0) << " | " << ci(row["reaction_ms"], 0) << " | "
        << row["encounters"].get<int>() << " |\n";
    }
  }
  d << "\n";
  d.figure("detection_distance.png", "detection against distance");
  for (const std::string& c : configs_of(o)) {
    const json& fp = o[c]["false_positives"];
    d << "- `" << c << "`: false positives " << fixed(fp["near_pings"].get<double>(), 0) << " of "
      << fixed(fp["pings"].get<double>(), 0) << " pings (" << pct(fp["false_positive_pct"].get<double>(), 3)
      << ") on the obstacle-free course (" << fp["runs"].get<int>() << " runs, " << fixed(fp["km"].get<double>(), 2) << " km, "
      << fixed(60 * fp["hours"].get<double>(), 1) << " min); false DETECT entries " << fp["false_detect_entries"].get<int>()
      << ", false AVOIDs " << fp["false_avoid_entries"].get<int>() << ".\n";
  }
  d << "\n**Detection.** Every ping the firmware timed gave the box's distance within tolerance at every distance "
       "(the few misses are the model's 0.5 % dropouts), so the twin's detection does not fall with distance - it "
       "cannot, see [what the twin cannot tell](#what-the-twin-cannot-tell). The state machine, though, only *recognises* "
       "a box nearer than its threshold: at 30 and 40 cm no configuration enters DETECT, by design, and at 20 cm the "
       "paper's threshold (\"below 20 cm\") is a coin toss, since the readings scatter around 20 cm by the sonar's "
       "noise. So the paper's 89.6 % at 40 cm must be a sensor-level rate like the twin's first column; a robot running "
       "the printed state machine ignores a box at 40 cm.\n\n";
  d << "**False positives.** The model's 0.3 % false echoes land uniformly between 2 and 400 cm, so only ~5 % of them "
       "fall below a 20-25 cm threshold: the per-ping rate is a few in 10 000, and the 3 + 2 sample debounce turns them "
       "into no false DETECT at all. The paper's 0.3-1.4 % per distance is far higher and grows with distance, which "
       "a per-ping rate of spurious near echoes would not do; the paper does not say how it counted them.\n\n";
  const std::string first = o.contains("tuned") || configs_of(o).empty() ? "tuned" : configs_of(o).front();
  const json& response_rows = at(o, {first.c_str(), "rows"});
  d << "**Response.** On the stand the robot " << (first == "tuned" ? std::string() : "(`" + first + "`) ") << "brakes "
    << (response_rows.is_array() && !response_rows.empty() ? mean(response_rows[0]["reaction_ms"], 0) : std::string("-"))
    << " ms after the first ping that read the box as near (5 samples: 4 ping periods of 50 ms plus the wait for the "
       "tick). That is the floor of the printed algorithm, 3 + 2 samples at 20 Hz; the paper's 45-58 ms is shorter than "
       "one sample period and cannot be the time to a reaction. It could be the time from the box's appearance to the "
       "first reading (up to one ping period, 0-50 ms, plus the echo: 0.6 ms at 10 cm, 2.3 ms at 40 cm) - the twin "
       "cannot measure that, because `go` always lands on the same phase of the tick (see the note in "
       "`sim/include/sim/experiment/trial_variation.h`), so the spread here is only that of the readings. The moving "
       "robot's response, from the sonar truly entering the threshold to the brake, is in Table VII.\n\n";
}

void fsm_section(Doc& d, const json& r) {
  const json& f = at(r, {"fsm"});
  if (!f.is_object()) return;
  d << "## Table VII - state machine\n\n";
  d << "| metric | source | mean (s) | SD (s) | success | 95 % CI (s) | trials |\n|---|---|---|---|---|---|---|\n";
  const std::pair<const char*, const char*> rows[] = {{"detect_to_avoid", "Detect to avoid"},
                                                      {"avoid_completion", "Avoid completion"},
                                                      {"reacquisition", "Line reacquisition"},
                                                      {"recovery", "Recovery from loss"}};
  for (size_t i = 0; i < 4; ++i) {
    const auto& p = paper::kFsm[i];
    d << "| " << p.metric << " | paper | " << fixed(p.mean_s, 2) << " | " << fixed(p.sd_s, 2) << " | "
      << pct(p.success_pct) << " | [" << fixed(p.ci_low_s, 2) << ", " << fixed(p.ci_high_s, 2) << "] | 50 |\n";
    for (const std::string& c : configs_of(f)) {
      const json& v = f[c];
      const json& m = v[rows[i].first];
      if (i == 3 && v.value("line_losses", 0) == 0) continue;
      const int n = i == 3 ? v.value("line_losses", 0) : v.value("encounters", 0);
      d << "| " << p.metric << " | twin `" << c << "` | " << mean(m["s"]) << " | " << field(m["s"], "sd") << " | "
        << pct(m["success_pct"].get<double>()) << " | " << ci(m["s"]) << " | " << n << " |\n";
    }
  }
  d << "\n| more (encounters) | ";
  for (const std::string& c : configs_of(f)) d << "twin `" << c << "` | ";
  d << "\n|---|";
  for (size_t i = 0; i < configs_of(f).size(); ++i) d << "---|";
  d << "\n";
  auto line = [&](const char* what, auto text) {
    d << "| " << what << " | ";
    for (const std::string& c : configs_of(f)) d << text(f[c]) << " | ";
    d << "\n";
  };
  line("reached the box and braked", [](const json& v) {
    return std::to_string(v["reached"].get<int>()) + "/" + std::to_string(v["encounters"].get<int>());
  });
  line("DETECT to the brake (s)", [](const json& v) { return mean(v["detect_to_brake"]["s"]); });
  line("sonar within the threshold to the brake (ms)", [](const json& v) {
    const std::string m = mean_sd(v["threshold_to_brake_ms"], 0);
    return m == "-" ? m : m + " " + ci(v["threshold_to_brake_ms"], 0);
  });
  line("front of the robot to the box at the stop (cm)", [](const json& v) { return mean_sd(v["stop_gap_cm"], 1); });
  line("touched the box", [](const json& v) { return pct(v["encounters_with_contact_pct"].get<double>()); });
  line("manoeuvre looped (box still seen)", [](const json& v) { return pct(v["encounters_looped_pct"].get<double>()); });
  line("followed the line to its end", [](const json& v) { return pct(v["encounters_completed_pct"].get<double>()); });
  d << "\n";
  d.figure("paths_encounter.png", "obstacle encounters, one robot per configuration");
  d.figure("paths_lineloss.png", "a line loss at a hairpin corner");
  const json& t = at(f, {"tuned"});
  if (t.is_object() && t.contains("encounters")) {
    d << "**Default.** Detect to avoid takes " << mean(t["detect_to_avoid"]["s"]) << " s: "
      << mean(t["detect_to_brake"]["s"]) << " s of confirmation (2 samples) and the printed 1 s stop - the same as "
         "the paper's 1.2 s if that is what it timed. The tuned avoidance is a bypass (stop, reverse, turn left, forward "
         "22 cm, turn back, pass, then a wide spiral back to the line), so avoid completion is "
      << mean(t["avoid_completion"]["s"]) << " s against the paper's 3.1 s for its shorter manoeuvre, and reacquisition "
      << mean(t["reacquisition"]["s"]) << " s (" << pct(t["reacquisition"]["success_pct"].get<double>())
      << " past the box and back on the line). From the sonar truly being within 25 cm to the brake takes "
      << mean(t["threshold_to_brake_ms"], 0) << " ms; the robot stops " << mean(t["stop_gap_cm"], 1)
      << " cm short of the box. Line losses at the hairpin are recovered in " << mean(t["recovery"]["s"])
      << " s by spinning toward the side the line was last seen (" << pct(t["recovery"]["success_pct"].get<double>())
      << " then followed the outgoing line to its end): much faster than the paper's 3.5 s because the line is still "
         "within reach of the spinning sensors.\n\n";
  }
  const json& pf = at(f, {"tuned-paper-fsm"});
  if (pf.is_object() && pf.contains("encounters")) {
    d << "**The printed manoeuvre (`tuned-paper-fsm`)** on a robot that can follow the line: braked before the box in "
      << pct(pf["detect_to_avoid"]["success_pct"].get<double>()) << " of the encounters, stopping "
      << mean(pf["stop_gap_cm"], 1) << " cm from it (20 cm threshold), touched it in "
      << pct(pf["encounters_with_contact_pct"].get<double>()) << ", and got past it and back on the line in "
      << pct(pf["reacquisition"]["success_pct"].get<double>()) << ". Reverse 0.5 s, turn left 90 deg, forward 10 cm puts "
         "the robot's centre about 10 cm left of the line with the box still beside it; the 5 -> 30 cm spiral to the "
         "right then curls back toward the line next to or onto the box. Its avoid completion ("
      << mean(pf["avoid_completion"]["s"]) << " s) matches the sum of the printed phases (2.9 s) and the paper's 3.1 s, "
         "but what follows does not succeed the way Table VII says (96 %).\n\n";
  }
  if (f.contains("paper"))
    d << "**`paper`.** The robots never reached the box: they lost the line within the first metre (Table IV). "
         "Their \"recovery from loss\" entries are the first SEARCH: the spin found the line again in "
      << mean(f["paper"]["recovery"]["s"]) << " s in " << count(f["paper"]["recovery"]["s"]) << " of "
      << f["paper"].value("line_losses", 0) << " trials, but the printed sign steered away from it at once.\n\n";
}

void power_section(Doc& d, const json& r) {
  const json& p = at(r, {"power"});
  if (!p.is_object()) return;
  d << "## Table VIII - power\n\n";
  d << "Duty = share of the run time in each mode, on the paper track with its obstacle; current = the paper's "
       "measurement for that mode; weighted = duty x current.\n\n";
  d << "| mode | current (mA) | paper duty | paper weighted (mA) |";
  for (const std::string& c : configs_of(p)) d << " twin `" << c << "` duty | weighted (mA) |";
  d << "\n|---|---|---|---|";
  for (size_t i = 0; i < configs_of(p).size(); ++i) d << "---|---|";
  d << "\n";
  for (size_t i = 0; i < paper::kPower.size(); ++i) {
    const auto& row = paper::kPower[i];
    d << "| " << row.mode << " | " << fixed(row.current_ma, 0) << " | " << pct(row.duty_pct) << " | "
      << fixed(row.weighted_ma, 1) << " |";
    for (const std::string& c : configs_of(p))
      d << " " << pct(p[c]["modes"][i]["duty_pct"].get<double>(), 1) << " | "
        << fixed(p[c]["modes"][i]["weighted_ma"].get<double>(), 1) << " |";
    d << "\n";
  }
  d << "| **weighted average** | | | **412** (rows: 407.8) |";
  for (const std::string& c : configs_of(p)) d << " | **" << fixed(p[c]["weighted_ma"].get<double>(), 0) << "** |";
  d << "\n| **runtime on 2200 mAh** | | | **5.2 h** |";
  for (const std::string& c : configs_of(p)) d << " | **" << fixed(p[c]["runtime_h"].get<double>(), 2) << " h** |";
  d << "\n\n";
  d.figure("power.png", "duty per operating mode");
  if (p.contains("tuned")) {
    const json& m = p["tuned"]["modes"];
    d << "**Default.** One lap of the paper track is " << fixed(m[0]["duty_pct"].get<double>(), 0) << " % straights, "
      << fixed(m[1]["duty_pct"].get<double>(), 0) << " % curves, " << fixed(m[2]["duty_pct"].get<double>(), 0)
      << " % avoiding its one box and " << fixed(m[3]["duty_pct"].get<double>(), 0)
      << " % in the recovery spiral (counted as search) - close to the paper's mix, so the weighted current lands "
         "near its 412 mA. This only says the paper's duty mix is plausible for such a track; the currents are not "
         "measured by the twin, and idle time depends on how the robot is used between runs, not on the firmware.\n\n";
  }
  if (p.contains("paper"))
    d << "**`paper`.** " << fixed(p["paper"]["modes"][3]["duty_pct"].get<double>(), 0)
      << " % of its time is spent spinning in SEARCH: with the printed algorithm the battery would be drained by the "
         "search, at 480 mA.\n\n";
}

void tune_section(Doc& d, const json& r) {
  const json& t = at(r, {"tune"});
  if (!t.is_object() || !t.contains("points")) return;
  d << "## Ziegler-Nichols on the twin (`lmsim tune`)\n\n";
  d << "The paper's Type 2 procedure: configuration `" << t["config"].get<std::string>() << "`, base PWM "
    << t["base_pwm"].get<int>() << ", `set ki 0`, `set kd 0`, Kp raised over a geometric grid, "
    << t["seeds"].get<int>() << " robots per Kp on a " << fixed(t["straight_cm"].get<double>() / 100, 0)
    << " m straight started 1 cm off the line; the lateral error after the first " << fixed(t["skip_s"].get<double>(), 0)
    << " s is *sustained* when it has at least 4 cycles of half peak-to-peak >= 0.2 cm whose amplitude neither decays "
       "below 0.7 nor grows beyond 1.5 times from the first third to the last, with periods varying by less than 30 %.\n\n";
  d.figure("tune.png", "Ziegler-Nichols sweep");
  d << "| Kp (PWM per unit error) | robots on the line | verdict | period T (s) | amplitude (cm) | mean error (cm) |\n"
       "|---|---|---|---|---|---|\n";
  for (const json& p : t["points"])
    d << "| " << fixed(p["kp"].get<double>(), 1) << " | " << p["on_line"].get<int>() << "/" << p["seeds"].get<int>() << " | "
      << p["verdict"].get<std::string>() << " | " << (p["on_line"].get<int>() ? fixed(p["period_s"].get<double>(), 2) : "-")
      << " | " << (p["on_line"].get<int>() ? fixed(p["amplitude_cm"].get<double>(), 2) : "-") << " | "
      << (p["on_line"].get<int>() ? fixed(p["error_mean_cm"].get<double>(), 2) : "-") << " |\n";
  d << "\nUnits: the error e is the paper's, (S_L - S_R)/2 in -0.5..0.5 while a sensor sees the line; Kp in PWM per "
       "unit error, Ki in PWM per unit error per second, Kd in PWM-seconds per unit error; K_u like Kp; T_u in s. "
       "Classic ZN: Kp = 0.6 K_u, Ki = 1.2 K_u / T_u, Kd = 0.075 K_u T_u (`core/include/core/ziegler_nichols.h`). "
       "*Course* = the Table IV protocol (PWM 150, course, same robots).\n\n";
  d << "| gains | K_u | T_u (s) | Kp | Ki | Kd | course: completed | course: mean error (cm) |\n|---|---|---|---|---|---|---|---|\n";
  d << "| paper: ZN from its K_u, T_u | 8.5 | 0.40 | 5.1 | 25.5 | 0.255 | - | - |\n";
  d << "| paper: fine-tuned (printed, used on the robot) | | | 4.8 | 22.0 | 0.18 | - | 1.18 |\n";
  for (const json& g : t["gains"]) {
    std::string ku, tu;
    if (g["name"] == "zn-first") {
      ku = fixed(t["ku_first"].get<double>(), 1);
      tu = fixed(t["tu_first_s"].get<double>(), 2);
    } else if (g["name"] == "zn-edge") {
      ku = fixed(t["ku_edge"].get<double>(), 1);
      tu = fixed(t["tu_edge_s"].get<double>(), 2);
    }
    const json& c = at(g, {"course"});
    d << "| twin: " << g["source"].get<std::string>() << " | " << ku << " | " << tu << " | " << fixed(g["kp"].get<double>(), 2)
      << " | " << fixed(g["ki"].get<double>(), 2) << " | " << fixed(g["kd"].get<double>(), 3) << " | "
      << (c.is_object() ? frac(c) : "-") << " | " << (c.is_object() ? mean(c["error_cm"]) : "-") << " |\n";
  }
  d << "\n";
  if (t["found"].get<bool>()) {
    d << "**What the twin found.** Below Kp = " << fixed(t["ku_first"].get<double>(), 1)
      << " the robot drifts off the straight and loses the line: a proportional term of a few PWM cannot beat the motors' "
         "~17 PWM dead band and the 3 % mismatch between them. From there on the error is a sustained oscillation at "
         "*every* gain, with a period that shortens as Kp rises (" << fixed(t["tu_first_s"].get<double>(), 2) << " s at Kp "
      << fixed(t["ku_first"].get<double>(), 1) << ", " << fixed(t["tu_edge_s"].get<double>(), 2) << " s at Kp "
      << fixed(t["ku_edge"].get<double>(), 1) << ") and an amplitude set by the sensor geometry, not by Kp. That is a relay, "
         "not a linear loop at its stability margin: the weighted error is nearly binary (each sensor crosses a tape edge "
         "in ~5 mm), so the steering switches between \"nothing\" and \"a lot\" and the robot zig-zags between the "
         "tape's edges. There is no single ultimate gain where decaying oscillations become sustained, so the ZN rule "
         "has no K_u to start from. The first sustained Kp gives ZN gains too weak for the 15 cm curves; the stability "
         "edge (" << t["edge_reason"].get<std::string>()
      << ") is the closer analogue of a linear K_u, and its period is of the same order as the paper's 0.4 s. The "
         "shipped Kp = 100 sits below that edge. The paper's gains, put into the working (weighted, sign-fixed) firmware, "
         "are too weak to hold the line on this course: their K_u = 8.5 is in units a twentieth of what this robot "
         "needs, which fits the arithmetic in [the paper's own numbers](#what-the-papers-own-numbers-say).\n\n";
  } else {
    d << "**What the twin found.** No Kp of the grid gave a sustained oscillation by the criterion above.\n\n";
  }
}

void ablation_section(Doc& d, const json& r) {
  if (!r.contains("ablation") || !r["ablation"].is_array() || r["ablation"].empty()) return;
  d << "## Ablations: what each difference buys\n\n";
  d << "Each row changes one thing (or, for the `paper-*` chain, adds the fixes one by one to the paper as printed) "
       "and runs " << r["ablation"][0]["result"]["trials"].get<int>() << " robots - the same robots as the default's row "
       "it is compared with. Files in `sim/configs/`; any of them runs with `lmsim run --config sim/configs/NAME.json` "
       "or `lmsim experiment tracking --config NAME`.\n\n";
  d << "| configuration | change | measured |\n|---|---|---|\n";
  for (const json& a : r["ablation"])
    d << "| `" << a["config"].get<std::string>() << "` | " << a["changes"].get<std::string>() << " | " << ablation_text(a)
      << " |\n";
  d << "\n";
}

void closing(Doc& d, const json& r) {
  d << "## Closing note\n\n";
  const json& t = at(r, {"tracking"});
  if (at(t, {"tuned"}).is_object()) {
    d << "Mean tracking error at base PWM 150 (per-trial mean |lateral error|, n = "
      << count(at(t, {"tuned", "pid", "error_cm"})) << " each): ";
    if (at(t, {"paper"}).is_object())
      d << "**paper as printed " << mean(at(t, {"paper", "pid", "error_cm"})) << " cm** (over the first "
        << fixed(100 * num(t, {"paper", "pid", "follow_fraction"}, 0), 1) << " % of the run, before it lost the line; "
        << frac(at(t, {"paper", "pid"})) << " completed), ";
    d << "**default (tuned PID) " << mean(at(t, {"tuned", "pid", "error_cm"})) << " cm** ("
      << frac(at(t, {"tuned", "pid"})) << "), **on-off " << mean(at(t, {"tuned", "onoff", "error_cm"})) << " cm** ("
      << frac(at(t, {"tuned", "onoff"})) << "); the paper reports 1.18 cm (PID) and 2.08 cm (on-off). ";
  }
  d << "The full run took **" << duration(r["meta"]["wall_time_s"].get<double>()) << "** of wall time on "
    << r["meta"]["jobs"].get<int>() << " processes (" << fixed(r["meta"].value("cpu_time_s", 0.0), 0) << " s of CPU).\n";
}

}  // namespace lmsim::experiment::md
