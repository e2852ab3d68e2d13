// Table VIII, the ablations, the paper's own arithmetic, and results.json as a whole (analysis.h).
#include <algorithm>
#include <cmath>

#include "sim/experiment/analysis.h"
#include "sim/experiment/paper_values.h"
#include "sim/twin/power.h"
#include "sim/world/track.h"

namespace lmsim::experiment {
namespace {

using nlohmann::json;

json ci_from(double mean, double sd, size_t n) {
  const double h = stats::student_t_quantile(0.975, static_cast<double>(n - 1)) * sd / std::sqrt(n);
  return json::array({mean - h, mean + h});
}

json track_geometry(const std::string& track_json) {
  const world::Track t = world::Track::from_json_text(track_json, "track_json");
  json line = json::array(), boxes = json::array();
  for (const world::Vec2& p : t.polyline(2.0)) line.push_back({p.x_cm, p.y_cm});
  for (const world::Obstacle& o : t.obstacles()) {
    json c = json::array();
    for (const world::Vec2& p : o.corners) c.push_back({p.x_cm, p.y_cm});
    boxes.push_back(c);
  }
  return {{"name", t.name()}, {"line", line}, {"obstacles", boxes}};
}

json path_json(const TrialRecord& r) {
  json x = json::array(), y = json::array(), st = json::array(), t = json::array();
  for (const twin::Sample& f : r.trace) {
    if (f.t_s < 0) continue;
    t.push_back(std::round(f.t_s * 100) / 100);
    x.push_back(std::round(f.x_cm * 10) / 10);
    y.push_back(std::round(f.y_cm * 10) / 10);
    st.push_back(lm::run_state_text(f.state));
  }
  return {{"t_s", t}, {"x_cm", x}, {"y_cm", y}, {"state", st}, {"completed", r.completed},
          {"end_reason", r.end_reason}, {"collisions", r.collisions}, {"params", r.params}};
}

const std::vector<TrialRecord>& group(const Results& res, const std::string& name) {
  static const std::vector<TrialRecord> none;
  const auto it = res.find(name);
  return it == res.end() ? none : it->second;
}

}  // namespace

json summary_json(const stats::Summary& s) {
  if (s.n == 0) return {{"n", 0}};
  return {{"n", s.n},         {"mean", s.mean}, {"sd", s.stddev}, {"min", s.min},
          {"max", s.max},     {"ci95", {s.ci95_low, s.ci95_high}}, {"rmse", s.rmse_about_zero}};
}

json summary_of(const std::vector<double>& x) { return summary_json(stats::summarize(x)); }

json analyze_power(const std::vector<TrialRecord>& r) {
  twin::ModeTimes t;
  int runs = 0;
  for (const TrialRecord& rec : r) {
    if (!rec.ok) continue;
    ++runs;
    for (int m = 0; m < twin::kModes; ++m) t.s[m] += rec.mode_s[m];
  }
  json modes = json::array();
  for (int m = 0; m < twin::kModes; ++m) {
    const twin::Mode mode = static_cast<twin::Mode>(m);
    modes.push_back({{"mode", twin::mode_name(mode)},
                     {"current_ma", twin::kModeCurrentMa[m]},
                     {"duty_pct", 100 * t.duty(mode)},
                     {"weighted_ma", t.duty(mode) * twin::kModeCurrentMa[m]},
                     {"time_s", t.s[m]}});
  }
  const double ma = t.average_current_ma();
  return {{"runs", runs}, {"modes", modes}, {"weighted_ma", ma}, {"runtime_h", twin::runtime_h(ma)},
          {"total_s", t.total_s()}};
}

json analyze_ablation(const std::string& protocol, const std::vector<TrialRecord>& r) {
  int n = 0, completed = 0, avoided = 0, contact = 0, gave_up = 0, lost = 0;
  double error = 0, progress = 0, gap = 0, search_s = 0;
  int error_n = 0, gap_n = 0;
  for (const TrialRecord& t : r) {
    if (!t.ok) continue;
    ++n;
    completed += t.completed;
    avoided += t.obstacle_avoided;
    contact += t.collisions > 0;
    lost += t.line_lost_events;
    gave_up += t.end_reason.rfind("gave up", 0) == 0;
    progress += t.progress_cm / 100;
    search_s += t.mode_s[static_cast<int>(twin::Mode::Search)];
    if (t.error_frames > 0) {
      error += t.error_mean_cm;
      ++error_n;
    }
    if (t.stop_gap_cm >= 0) {
      gap += t.stop_gap_cm;
      ++gap_n;
    }
  }
  json j = {{"protocol", protocol}, {"trials", n}, {"completed", completed}};
  if (protocol == "tracking") {
    j["error_mean_cm"] = error_n ? error / error_n : 0.0;
    j["progress_m_mean"] = n ? progress / n : 0.0;
    j["line_lost_per_run"] = n ? static_cast<double>(lost) / n : 0.0;
  } else if (protocol == "encounter") {
    j["avoided"] = avoided;
    j["contact"] = contact;
    j["stop_gap_cm_mean"] = gap_n ? gap / gap_n : -1.0;
  } else {
    j["gave_up"] = gave_up;
    j["search_s_mean"] = n ? search_s / n : 0.0;
    // charge spent spinning (Table VIII's 480 mA for search)
    j["search_mah_mean"] = n ? search_s / n * twin::kModeCurrentMa[static_cast<int>(twin::Mode::Search)] / 3600 : 0.0;
  }
  return j;
}

json paper_consistency() {
  using namespace paper;
  const size_t n = kTrackingN;
  const stats::WelchResult w = stats::welch_from_summary(kOnOff.mean_cm, kOnOff.sd_cm, n, kPid.mean_cm, kPid.sd_cm, n);
  // Student's pooled test (equal variances), the df = 98 the paper reports.
  const double sp = std::sqrt(((n - 1) * kOnOff.sd_cm * kOnOff.sd_cm + (n - 1) * kPid.sd_cm * kPid.sd_cm) / (2 * n - 2));
  const double t_pooled = (kOnOff.mean_cm - kPid.mean_cm) / (sp * std::sqrt(2.0 / n));
  json fsm = json::array();
  for (const FsmRow& r : kFsm)
    fsm.push_back({{"metric", r.metric}, {"printed", {r.ci_low_s, r.ci_high_s}}, {"implied", ci_from(r.mean_s, r.sd_s, r.trials)}});
  double weighted = 0, duty = 0;
  for (const PowerRow& r : kPower) {
    weighted += r.current_ma * r.duty_pct / 100;
    duty += r.duty_pct;
  }
  double det = 0;
  for (const ObstacleRow& r : kObstacle) det += r.detection_pct;
  return {
      {"pid_ci_implied", ci_from(kPid.mean_cm, kPid.sd_cm, n)},
      {"pid_ci_printed", {kPid.ci_low_cm, kPid.ci_high_cm}},
      {"onoff_ci_implied", ci_from(kOnOff.mean_cm, kOnOff.sd_cm, n)},
      {"onoff_ci_printed", {kOnOff.ci_low_cm, kOnOff.ci_high_cm}},
      {"welch", {{"t", w.t}, {"df", w.df}, {"p_one_tailed", w.p_one_tailed}}},
      {"pooled", {{"t", t_pooled}, {"df", 2 * n - 2},
                  {"p_one_tailed", 1 - stats::student_t_cdf(t_pooled, static_cast<double>(2 * n - 2))}}},
      {"cohens_d_implied", stats::cohens_d_from_summary(kOnOff.mean_cm, kOnOff.sd_cm, n, kPid.mean_cm, kPid.sd_cm, n)},
      {"cohens_d_printed", kCohensD},
      {"improvement_mean_pct_implied", stats::improvement_percent(kOnOff.mean_cm, kPid.mean_cm)},
      {"improvement_sd_pct_implied", stats::improvement_percent(kOnOff.sd_cm, kPid.sd_cm)},
      {"fsm_ci", fsm},
      {"power_weighted_ma_implied", weighted},
      {"power_duty_sum_pct", duty},
      {"power_runtime_h_at_printed_ma", kBatteryMah / kWeightedMa},
      {"power_runtime_h_at_implied_ma", kBatteryMah / weighted},
      {"detection_mean_of_rows_pct", det / kObstacle.size()},
  };
}

json analyze_results(const Plan& plan, const Results& res, const Protocol& p) {
  json out = json::object();
  std::vector<std::string> configs;  // in plan order
  for (const Group& g : plan.groups)
    if (g.experiment != "ablation" && std::find(configs.begin(), configs.end(), g.config) == configs.end())
      configs.push_back(g.config);
  auto has = [&](const std::string& name) { return plan.find(name) != nullptr; };
  for (const std::string& c : configs) {
    const std::string tr = "tracking/" + c + "/";
    if (has(tr + "pid")) {
      out["tracking"][c] = analyze_tracking(group(res, tr + "pid"), group(res, tr + "onoff"));
      out["tracking"][c]["figure"] = analyze_figure(group(res, tr + "fig-pid"), group(res, tr + "fig-onoff"));
    }
    for (int pwm : p.speed_pwms) {
      const std::string g = "speed/" + c + "/pwm" + std::to_string(pwm);
      if (has(g)) out["speed"][c].push_back(analyze_speed(pwm, group(res, g)));
    }
    if (has("obstacle/" + c + "/clear")) {
      for (double d : p.bench_distances_cm)
        out["obstacle"][c]["rows"].push_back(
            analyze_bench(d, group(res, "obstacle/" + c + "/d" + std::to_string(static_cast<int>(d)))));
      out["obstacle"][c]["false_positives"] = analyze_false_positives(group(res, "obstacle/" + c + "/clear"));
    }
    if (has("fsm/" + c + "/encounter"))
      out["fsm"][c] = analyze_fsm(group(res, "fsm/" + c + "/encounter"), group(res, "fsm/" + c + "/lineloss"));
    if (has("power/" + c + "/paper-track")) out["power"][c] = analyze_power(group(res, "power/" + c + "/paper-track"));
  }
  for (const Group& g : plan.groups) {
    if (g.experiment == "pictures" && !g.trials.empty()) {
      const std::vector<TrialRecord>& r = group(res, g.name);
      if (r.empty() || !r.front().ok) continue;
      json pic = path_json(r.front());
      pic["track"] = track_geometry(g.trials.front().track_json);
      out["pictures"][g.config + "/" + g.variant] = pic;
    }
  }
  if (has("ablation/tuned/tracking")) {
    json rows = json::array();
    for (const Ablation& a : ablations()) {
      rows.push_back({{"config", a.config},
                      {"protocol", a.protocol},
                      {"changes", a.changes},
                      {"result", analyze_ablation(a.protocol, group(res, "ablation/" + a.config + "/" + a.protocol))},
                      {"baseline", analyze_ablation(a.protocol, group(res, "ablation/tuned/" + a.protocol))}});
    }
    out["ablation"] = rows;
  }
  out["paper_checks"] = paper_consistency();
  return out;
}

}  // namespace lmsim::experiment
