// Tables IV and V and the Fig. (analysis.h).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/experiment/analysis.h"
#include "sim/world/track.h"

namespace lmsim::experiment {
namespace {

using nlohmann::json;

std::vector<double> trial_means(const std::vector<TrialRecord>& r) {
  std::vector<double> v;
  for (const TrialRecord& t : r)
    if (t.ok && t.error_frames > 0) v.push_back(t.error_mean_cm);
  return v;
}

// Where on the course a robot that did not finish lost the line: the curve
// its progress ended in or next to (20 cm either side), else "straight".
std::string failure_place(double progress_cm) {
  static const world::Track course = world::Track::builtin("paper");
  for (const world::TrackSegment& seg : course.segments()) {
    if (!seg.is_arc()) continue;
    if (progress_cm < seg.s0_cm - 20 || progress_cm > seg.s0_cm + seg.length_cm + 20) continue;
    char b[96];
    std::snprintf(b, sizeof b, "R%.0f %s %.0f deg at s = %.1f m", seg.spec.radius_cm, seg.turn > 0 ? "left" : "right",
                  std::fabs(seg.spec.angle_rad) * 180 / world::kPi, seg.s0_cm / 100);
    return b;
  }
  return "a straight";
}

// Everything both tables say about one group of course runs.
json course_group(const std::vector<TrialRecord>& r) {
  int ran = 0, completed = 0, lost = 0;
  double frames = 0, sq = 0, worst = 0, progress = 0, follow = 0, run = 0;
  for (const TrialRecord& t : r) {
    if (!t.ok) continue;
    ++ran;
    completed += t.completed;
    lost += t.line_lost_events;
    frames += static_cast<double>(t.error_frames);
    sq += static_cast<double>(t.error_frames) * t.error_rmse_cm * t.error_rmse_cm;
    worst = std::max(worst, t.error_max_cm);
    progress += t.progress_cm / 100.0;
    follow += t.follow_s;
    run += t.run_time_s;
  }
  json j;
  j["trials"] = r.size();
  j["ran"] = ran;
  j["completed"] = completed;
  j["completion"] = ran ? static_cast<double>(completed) / ran : 0.0;
  j["error_cm"] = summary_of(trial_means(r));
  j["rmse_pooled_cm"] = frames > 0 ? std::sqrt(sq / frames) : 0.0;
  j["worst_frame_cm"] = worst;
  j["progress_m_mean"] = ran ? progress / ran : 0.0;
  j["follow_fraction"] = run > 0 ? follow / run : 0.0;
  j["line_lost_per_run"] = ran ? static_cast<double>(lost) / ran : 0.0;
  std::vector<double> done_means;
  json places = json::object();
  for (const TrialRecord& t : r) {
    if (!t.ok) continue;
    if (t.completed && t.error_frames > 0) done_means.push_back(t.error_mean_cm);
    if (!t.completed) {
      const std::string p = failure_place(t.progress_cm);
      places[p] = places.value(p, 0) + 1;
    }
  }
  j["error_completed_cm"] = summary_of(done_means);
  j["failure_places"] = places;
  return j;
}

json trace_json(const std::vector<twin::Sample>& trace, double until_s) {
  json t = json::array(), e = json::array(), st = json::array();
  for (const twin::Sample& f : trace) {
    if (f.t_s < 0 || f.t_s > until_s) continue;
    t.push_back(std::round(f.t_s * 1000) / 1000);
    e.push_back(std::round(f.lateral_cm * 1000) / 1000);
    st.push_back(lm::run_state_text(f.state));
  }
  return {{"t_s", t}, {"lateral_cm", e}, {"state", st}};
}

}  // namespace

json analyze_tracking(const std::vector<TrialRecord>& pid, const std::vector<TrialRecord>& onoff) {
  json j;
  j["pid"] = course_group(pid);
  j["onoff"] = course_group(onoff);
  const std::vector<double> a = trial_means(onoff), b = trial_means(pid);
  if (a.size() >= 2 && b.size() >= 2) {
    const stats::WelchResult w = stats::welch_t_test(a, b);
    j["welch"] = {{"t", w.t}, {"df", w.df}, {"p_one_tailed", w.p_one_tailed}, {"p_two_tailed", w.p_two_tailed}};
    j["cohens_d"] = stats::cohens_d(a, b);
    const stats::Summary sa = stats::summarize(a), sb = stats::summarize(b);
    if (sa.mean > 0) j["improvement_mean_pct"] = stats::improvement_percent(sa.mean, sb.mean);
    if (sa.stddev > 0) j["improvement_sd_pct"] = stats::improvement_percent(sa.stddev, sb.stddev);
  }
  return j;
}

json analyze_figure(const std::vector<TrialRecord>& pid, const std::vector<TrialRecord>& onoff) {
  json j;
  const std::pair<const char*, const std::vector<TrialRecord>*> groups[] = {{"pid", &pid}, {"onoff", &onoff}};
  for (const auto& [name, r] : groups) {
    std::vector<double> rmse;
    int completed = 0;
    for (const TrialRecord& t : *r) {
      if (!t.ok) continue;
      rmse.push_back(t.window_rmse_cm);
      completed += t.completed;
    }
    json g;
    g["rmse_cm"] = summary_of(rmse);
    g["completed"] = completed;
    if (!r->empty() && r->front().ok) {
      g["trace"] = trace_json(r->front().trace, 12);
      g["trace_rmse_cm"] = r->front().window_rmse_cm;
    }
    j[name] = g;
  }
  return j;
}

json analyze_speed(int pwm, const std::vector<TrialRecord>& r) {
  json j = course_group(r);
  j["pwm"] = pwm;
  std::vector<double> speed, straight;
  for (const TrialRecord& t : r) {
    if (!t.ok) continue;
    speed.push_back(t.mean_speed_m_s);
    if (t.straight_speed_m_s >= 0) straight.push_back(t.straight_speed_m_s);
  }
  j["course_speed_m_s"] = summary_of(speed);
  j["straight_speed_m_s"] = summary_of(straight);
  return j;
}

}  // namespace lmsim::experiment
