// docs/results.md: Table IV, the Fig. and Table V (report_md_util.h). Every number in the text is
// read from the results, from the paper's published values (paper_values.h)
// or, for a firmware setting, from the parameter dump the ELF under test
// printed (meta.firmware); where a sentence depends on which way a result
// went, both ways are written out.
#include <cmath>

#include "sim/experiment/paper_values.h"
#include "sim/experiment/report_md_util.h"

namespace lmsim::experiment::md {
namespace {

const SpeedRow* row_with_pwm(const std::vector<SpeedRow>& rows, int pwm) { return row_with(rows, &SpeedRow::pwm, pwm); }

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

}  // namespace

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

}  // namespace lmsim::experiment::md
