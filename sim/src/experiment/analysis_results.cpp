// Table VIII, the ablations, the paper's own arithmetic, and the results as a whole (analysis.h).
#include <algorithm>
#include <cmath>

#include "sim/error.h"
#include "sim/experiment/analysis.h"
#include "sim/experiment/paper_values.h"
#include "sim/experiment/robustness.h"
#include "sim/twin/power.h"
#include "sim/world/track.h"

namespace lmsim::experiment {
namespace {

Interval ci_from(double mean, double sd, size_t n) {
  const double h = stats::student_t_quantile(0.975, static_cast<double>(n - 1)) * sd / std::sqrt(n);
  return {mean - h, mean + h};
}

TrackGeometry track_geometry(const std::string& track_json) {
  const world::Track t = world::Track::from_json_text(track_json, "track_json");
  TrackGeometry g;
  g.name = t.name();
  for (const world::Vec2& p : t.polyline(2.0)) g.line.push_back({p.x_cm, p.y_cm});
  for (const world::Obstacle& o : t.obstacles()) {
    std::vector<Point> c;
    for (const world::Vec2& p : o.corners) c.push_back({p.x_cm, p.y_cm});
    g.obstacles.push_back(c);
  }
  return g;
}

Picture picture(const TrialRecord& r, const std::string& track_json) {
  Picture p;
  for (const twin::Sample& f : r.trace) {
    if (f.t_s < 0) continue;
    p.t_s.push_back(std::round(f.t_s * 100) / 100);
    p.x_cm.push_back(std::round(f.x_cm * 10) / 10);
    p.y_cm.push_back(std::round(f.y_cm * 10) / 10);
    p.state.push_back(lm::run_state_text(f.state));
  }
  p.completed = r.completed;
  p.end_reason = r.end_reason;
  p.collisions = r.collisions;
  p.params = r.params;
  p.track = track_geometry(track_json);
  return p;
}

const std::vector<TrialRecord>& group(const Results& res, const std::string& name) {
  static const std::vector<TrialRecord> none;
  const auto it = res.find(name);
  return it == res.end() ? none : it->second;
}

const ParamDump& dump_of(const std::map<std::string, ParamDump>& firmware, const std::string& config) {
  const auto it = firmware.find(config);
  if (it == firmware.end()) throw SimError("no parameter dump of the firmware under configuration '" + config + "'");
  return it->second;
}

}  // namespace

Power analyze_power(const std::vector<TrialRecord>& r) {
  twin::ModeTimes t;
  Power p;
  for (const TrialRecord& rec : r) {
    if (!rec.ok) continue;
    ++p.runs;
    for (int m = 0; m < twin::kModes; ++m) t.s[m] += rec.mode_s[m];
  }
  for (int m = 0; m < twin::kModes; ++m) {
    const twin::Mode mode = static_cast<twin::Mode>(m);
    p.modes.push_back(PowerMode{twin::mode_name(mode), twin::kModeCurrentMa[m], 100 * t.duty(mode),
                                t.duty(mode) * twin::kModeCurrentMa[m], t.s[m]});
  }
  p.weighted_ma = t.average_current_ma();
  p.runtime_h = twin::runtime_h(p.weighted_ma);
  p.total_s = t.total_s();
  return p;
}

AblationResult analyze_ablation(const std::string& protocol, const std::vector<TrialRecord>& r) {
  AblationResult j;
  j.protocol = protocol;
  int lost = 0, error_n = 0, gap_n = 0;
  double error = 0, progress = 0, gap = 0, search_s = 0;
  for (const TrialRecord& t : r) {
    if (!t.ok) continue;
    ++j.trials;
    j.completed += t.completed;
    j.avoided += t.obstacle_avoided;
    j.contact += t.collisions > 0;
    lost += t.line_lost_events;
    j.gave_up += t.end_reason.rfind("gave up", 0) == 0;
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
  const int n = j.trials;
  j.error_mean_cm = error_n ? error / error_n : 0.0;
  j.progress_m_mean = n ? progress / n : 0.0;
  j.line_lost_per_run = n ? static_cast<double>(lost) / n : 0.0;
  j.stop_gap_cm_mean = gap_n ? gap / gap_n : -1.0;
  j.search_s_mean = n ? search_s / n : 0.0;
  // charge spent spinning (Table VIII's current for search)
  j.search_mah_mean = j.search_s_mean * twin::kModeCurrentMa[static_cast<int>(twin::Mode::Search)] / 3600;
  return j;
}

PaperChecks paper_consistency() {
  using namespace paper;
  const size_t n = kTrackingN;
  PaperChecks c;
  const stats::WelchResult w = stats::welch_from_summary(kOnOff.mean_cm, kOnOff.sd_cm, n, kPid.mean_cm, kPid.sd_cm, n);
  // Student's pooled test (equal variances), the df = 98 the paper reports.
  const double sp = std::sqrt(((n - 1) * kOnOff.sd_cm * kOnOff.sd_cm + (n - 1) * kPid.sd_cm * kPid.sd_cm) / (2 * n - 2));
  const double t_pooled = (kOnOff.mean_cm - kPid.mean_cm) / (sp * std::sqrt(2.0 / n));
  for (const FsmRow& r : kFsm) c.fsm_ci.push_back({r.metric, {r.ci_low_s, r.ci_high_s}, ci_from(r.mean_s, r.sd_s, r.trials)});
  double weighted = 0, duty = 0;
  for (const PowerRow& r : kPower) {
    weighted += r.current_ma * r.duty_pct / 100;
    duty += r.duty_pct;
  }
  double det = 0;
  for (const ObstacleRow& r : kObstacle) det += r.detection_pct;
  c.pid_ci_implied = ci_from(kPid.mean_cm, kPid.sd_cm, n);
  c.pid_ci_printed = {kPid.ci_low_cm, kPid.ci_high_cm};
  c.onoff_ci_implied = ci_from(kOnOff.mean_cm, kOnOff.sd_cm, n);
  c.onoff_ci_printed = {kOnOff.ci_low_cm, kOnOff.ci_high_cm};
  c.welch = TTest{w.t, w.df, w.p_one_tailed};
  const double df = static_cast<double>(2 * n - 2);
  c.pooled = TTest{t_pooled, df, 1 - stats::student_t_cdf(t_pooled, df)};
  c.cohens_d_implied = stats::cohens_d_from_summary(kOnOff.mean_cm, kOnOff.sd_cm, n, kPid.mean_cm, kPid.sd_cm, n);
  c.cohens_d_printed = kCohensD;
  c.improvement_mean_pct_implied = stats::improvement_percent(kOnOff.mean_cm, kPid.mean_cm);
  c.improvement_sd_pct_implied = stats::improvement_percent(kOnOff.sd_cm, kPid.sd_cm);
  c.power_weighted_ma_implied = weighted;
  c.power_duty_sum_pct = duty;
  c.power_runtime_h_at_printed_ma = kBatteryMah / kWeightedMa;
  c.power_runtime_h_at_implied_ma = kBatteryMah / weighted;
  c.detection_mean_of_rows_pct = det / kObstacle.size();
  return c;
}

ExperimentResults analyze_results(const Plan& plan, const Results& res, const Protocol& p,
                                  const std::map<std::string, ParamDump>& firmware) {
  ExperimentResults out;
  out.meta.firmware = firmware;
  std::vector<std::string> configs;  // in plan order
  for (const Group& g : plan.groups)
    if (g.experiment != "ablation" && std::find(configs.begin(), configs.end(), g.config) == configs.end())
      configs.push_back(g.config);
  auto has = [&](const std::string& name) { return plan.find(name) != nullptr; };
  for (const std::string& c : configs) {
    const std::string tr = "tracking/" + c + "/";
    if (has(tr + "pid")) {
      Tracking& t = out.tracking[c] = analyze_tracking(group(res, tr + "pid"), group(res, tr + "onoff"));
      t.figure = analyze_figure(group(res, tr + "fig-pid"), group(res, tr + "fig-onoff"));
    }
    for (int pwm : p.speed_pwms) {
      const std::string g = "speed/" + c + "/pwm" + std::to_string(pwm);
      if (has(g)) out.speed[c].push_back(analyze_speed(pwm, group(res, g)));
    }
    if (has("obstacle/" + c + "/clear")) {
      Obstacle& o = out.obstacle[c];
      for (double d : p.bench_distances_cm)
        o.rows.push_back(analyze_bench(d, group(res, "obstacle/" + c + "/d" + std::to_string(static_cast<int>(d)))));
      o.false_positives = analyze_false_positives(group(res, "obstacle/" + c + "/clear"));
    }
    if (has("fsm/" + c + "/encounter"))
      out.fsm[c] = analyze_fsm(group(res, "fsm/" + c + "/encounter"), group(res, "fsm/" + c + "/lineloss"));
    if (has("power/" + c + "/paper-track")) out.power[c] = analyze_power(group(res, "power/" + c + "/paper-track"));
  }
  for (const Group& g : plan.groups) {
    if (g.experiment == "pictures" && !g.trials.empty()) {
      const std::vector<TrialRecord>& r = group(res, g.name);
      if (r.empty() || !r.front().ok) continue;
      out.pictures[g.config + "/" + g.variant] = picture(r.front(), g.trials.front().track_json);
    }
  }
  if (has("ablation/tuned/tracking")) {
    for (const Ablation& a : ablations()) {
      out.ablation.push_back({a.config, a.protocol, a.changes(dump_of(firmware, a.config), dump_of(firmware, "tuned")),
                              analyze_ablation(a.protocol, group(res, "ablation/" + a.config + "/" + a.protocol)),
                              analyze_ablation(a.protocol, group(res, "ablation/tuned/" + a.protocol))});
    }
  }
  for (const std::string& c : configs)
    if (has("robustness/" + c + "/nominal/paper/pwm" + std::to_string(p.robustness_pwms.front())))
      out.robustness[c] = analyze_robustness(p, c, res);
  out.paper_checks = paper_consistency();
  return out;
}

}  // namespace lmsim::experiment
