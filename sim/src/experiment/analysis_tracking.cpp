// Tables IV and V and the Fig. (analysis.h).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/experiment/analysis.h"
#include "sim/world/track.h"

namespace lmsim::experiment {
namespace {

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

ErrorTrace error_trace(const std::vector<twin::Sample>& trace, double until_s) {
  ErrorTrace out;
  for (const twin::Sample& f : trace) {
    if (f.t_s < 0 || f.t_s > until_s) continue;
    out.t_s.push_back(std::round(f.t_s * 1000) / 1000);
    out.lateral_cm.push_back(std::round(f.lateral_cm * 1000) / 1000);
    out.state.push_back(lm::run_state_text(f.state));
  }
  return out;
}

}  // namespace

CourseGroup analyze_course(const std::vector<TrialRecord>& r) {
  CourseGroup g;
  double frames = 0, sq = 0, progress = 0, follow = 0, run = 0;
  int lost = 0;
  std::vector<double> done_means;
  for (const TrialRecord& t : r) {
    if (!t.ok) continue;
    ++g.ran;
    g.completed += t.completed;
    lost += t.line_lost_events;
    frames += static_cast<double>(t.error_frames);
    sq += static_cast<double>(t.error_frames) * t.error_rmse_cm * t.error_rmse_cm;
    g.worst_frame_cm = std::max(g.worst_frame_cm, t.error_max_cm);
    progress += t.progress_cm / 100.0;
    follow += t.follow_s;
    run += t.run_time_s;
    if (t.completed && t.error_frames > 0) done_means.push_back(t.error_mean_cm);
    if (!t.completed) ++g.failure_places[failure_place(t.progress_cm)];
  }
  g.trials = static_cast<int>(r.size());
  g.completion = g.ran ? static_cast<double>(g.completed) / g.ran : 0.0;
  g.error_cm = stats::summarize(trial_means(r));
  g.rmse_pooled_cm = frames > 0 ? std::sqrt(sq / frames) : 0.0;
  g.progress_m_mean = g.ran ? progress / g.ran : 0.0;
  g.follow_fraction = run > 0 ? follow / run : 0.0;
  g.line_lost_per_run = g.ran ? static_cast<double>(lost) / g.ran : 0.0;
  g.error_completed_cm = stats::summarize(done_means);
  return g;
}

Tracking analyze_tracking(const std::vector<TrialRecord>& pid, const std::vector<TrialRecord>& onoff) {
  Tracking j;
  j.pid = analyze_course(pid);
  j.onoff = analyze_course(onoff);
  const std::vector<double> a = trial_means(onoff), b = trial_means(pid);
  if (a.size() >= 2 && b.size() >= 2) {
    const stats::WelchResult w = stats::welch_t_test(a, b);
    j.welch = Welch{w.t, w.df, w.p_one_tailed, w.p_two_tailed};
    j.cohens_d = stats::cohens_d(a, b);
    const stats::Summary sa = stats::summarize(a), sb = stats::summarize(b);
    if (sa.mean > 0) j.improvement_mean_pct = stats::improvement_percent(sa.mean, sb.mean);
    if (sa.stddev > 0) j.improvement_sd_pct = stats::improvement_percent(sa.stddev, sb.stddev);
  }
  return j;
}

Figure analyze_figure(const std::vector<TrialRecord>& pid, const std::vector<TrialRecord>& onoff) {
  Figure j;
  const std::pair<FigureRuns*, const std::vector<TrialRecord>*> groups[] = {{&j.pid, &pid}, {&j.onoff, &onoff}};
  for (const auto& [g, r] : groups) {
    std::vector<double> rmse;
    for (const TrialRecord& t : *r) {
      if (!t.ok) continue;
      rmse.push_back(t.window_rmse_cm);
      g->completed += t.completed;
    }
    g->rmse_cm = stats::summarize(rmse);
    if (!r->empty() && r->front().ok) {
      g->trace = error_trace(r->front().trace, 12);
      g->trace_rmse_cm = r->front().window_rmse_cm;
    }
  }
  return j;
}

SpeedRow analyze_speed(int pwm, const std::vector<TrialRecord>& r) {
  SpeedRow j;
  static_cast<CourseGroup&>(j) = analyze_course(r);
  j.pwm = pwm;
  std::vector<double> speed, straight;
  for (const TrialRecord& t : r) {
    if (!t.ok) continue;
    speed.push_back(t.mean_speed_m_s);
    if (t.straight_speed_m_s >= 0) straight.push_back(t.straight_speed_m_s);
  }
  j.course_speed_m_s = stats::summarize(speed);
  j.straight_speed_m_s = stats::summarize(straight);
  return j;
}

}  // namespace lmsim::experiment
