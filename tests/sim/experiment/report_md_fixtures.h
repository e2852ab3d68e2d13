// What the report tests share: the run's meta (with both presets' parameter
// dumps), Table IV of the paper as printed and of the tuned firmware, the
// smallest results every report has, and helpers to cut the report into its
// sections and lines.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "sim/experiment/analysis.h"
#include "sim/experiment/report_md.h"
#include "results_fixtures.h"

namespace lmsim::experiment::test {

inline Meta meta() {
  Meta m;
  m.command = "lmsim experiment all --out docs/results";
  m.run.trials_run = 1450;
  m.run.simulated_s = 46800;
  m.elf = std::string(LM_SOURCE_DIR) + "/build/avr/bin/linemaster.elf";
  m.elf_fingerprint = "42572 B, fnv1a64 1c76";
  m.base_seed = 7;
  m.quick = false;
  m.wall_time_s = 344.2;
  m.jobs = 2;
  m.cpu_time_s = 683.4;
  m.load_average_1min = 1.96;
  m.firmware = {{"paper", paper_dump()}, {"tuned", tuned_dump()}, {"tuned-paper-fsm", paper_dump()}};
  m.firmware["tuned-paper-fsm"]["kp"] = "100.000";  // the tuned line following, the printed manoeuvre
  return m;
}

inline CourseGroup course_group(int trials, int completed, const Summary& error_cm, double progress_m, double follow,
                         double worst) {
  CourseGroup g = lmsim::experiment::test::course(trials, completed, error_cm);
  g.progress_m_mean = progress_m;
  g.follow_fraction = follow;
  g.worst_frame_cm = worst;
  return g;
}

inline Figure figure(double pid_rmse, double onoff_rmse) {
  Figure f;
  f.pid.rmse_cm = summary(10, pid_rmse, 0.19, 0.6, 1.3, 0.8, 1.1);
  f.onoff.rmse_cm = summary(10, onoff_rmse, 0.08, 0.8, 1.1, 0.9, 1.0);
  return f;
}

inline Tracking comparison(const CourseGroup& pid, const CourseGroup& onoff, const Welch& w, double d, double mean_pct,
                    double sd_pct) {
  Tracking t;
  t.pid = pid;
  t.onoff = onoff;
  t.welch = w;
  t.cohens_d = d;
  t.improvement_mean_pct = mean_pct;
  t.improvement_sd_pct = sd_pct;
  return t;
}

// The tracking section as the analysis writes it: the paper as printed and the tuned firmware.
inline std::map<std::string, Tracking> tracking(double pid_cm = 0.552, double onoff_cm = 0.829, double fig_pid = 0.941,
                                         double fig_onoff = 0.938) {
  Tracking tuned = comparison(course_group(50, 50, summary(50, pid_cm, 0.091, 0.36, 0.79, 0.53, 0.57), 18.1, 0.99, 4.61),
                              course_group(50, 49, summary(50, onoff_cm, 0.031, 0.74, 0.87, 0.82, 0.834), 18.1, 0.99, 5.38),
                              Welch{21.634, 59.92, 1e-12, 2e-12}, 4.331, 33.41, -198.3);
  tuned.figure = figure(fig_pid, fig_onoff);
  const Tracking paper = comparison(course_group(50, 0, summary(50, 4.22, 1.62, 0.16, 5.71, 3.76, 4.68), 0.46, 0.051, 9.1),
                                    course_group(50, 0, summary(50, 6.62, 2.51, 0.16, 8.51, 5.91, 7.33), 0.29, 0.023, 9.9),
                                    Welch{5.67, 83.7, 9.9e-8, 2e-7}, 1.13, 36.2, 35.5);
  return {{"paper", paper}, {"tuned", tuned}};
}

// One speed row, enough for a report without tracking.
inline std::vector<SpeedRow> speed_rows_for_closing() {
  SpeedRow r;
  r.pwm = 100;
  r.trials = 2;
  r.completed = 2;
  r.completion = 1;
  r.error_cm = summary(2, 0.5, 0, 0.5, 0.5, 0.5, 0.5);
  r.straight_speed_m_s = summary(2, 0.25, 0, 0.25, 0.25, 0.25, 0.25);
  r.course_speed_m_s = summary(2, 0.24, 0, 0.24, 0.24, 0.24, 0.24);
  r.rmse_pooled_cm = 0.7;
  return {r};
}

// The smallest results every report has: the run and Table IV.
inline ExperimentResults base() {
  ExperimentResults r;
  r.meta = meta();
  r.tracking = tracking();
  r.paper_checks = paper_consistency();
  return r;
}

inline std::string report(const ExperimentResults& r, bool figures = false) {
  return results_markdown(r, "results", figures);
}

inline bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// From the heading `title` ("## ..." or "### ...") to the next heading of its level or above.
inline std::string section(const std::string& md, const std::string& title) {
  const size_t level = title.find_first_not_of('#');
  const size_t b = md.find(title);
  if (b == std::string::npos) return "";
  for (size_t e = md.find("\n#", b + 1); e != std::string::npos; e = md.find("\n#", e + 1)) {
    const size_t hashes = md.find_first_not_of('#', e + 1) - (e + 1);
    if (hashes <= level && md[e + 1 + hashes] == ' ') return md.substr(b, e - b);
  }
  return md.substr(b);
}

// The line that starts with `prefix`, without its newline.
inline std::string line(const std::string& md, const std::string& prefix) {
  const std::string text = "\n" + md;
  const size_t b = text.find("\n" + prefix);
  if (b == std::string::npos) return "no line starting with " + prefix;
  const size_t e = text.find('\n', b + 1);
  return text.substr(b + 1, e == std::string::npos ? std::string::npos : e - b - 1);
}

}  // namespace lmsim::experiment::test
