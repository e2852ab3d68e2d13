// docs/results.md: Tables VI (detection) and VII (the state machine) (report_md_util.h). Every number in the text is
// read from the results, from the paper's published values (paper_values.h)
// or, for a firmware setting, from the parameter dump the ELF under test
// printed (meta.firmware); where a sentence depends on which way a result
// went, both ways are written out.
#include <algorithm>
#include <cmath>

#include "sim/experiment/paper_values.h"
#include "sim/experiment/report_md_util.h"
#include "sim/world/sonar_model.h"

namespace lmsim::experiment::md {
namespace {

const BenchRow* row_with_distance(const std::vector<BenchRow>& rows, double distance_cm) {
  return row_with(rows, &BenchRow::distance_cm, distance_cm);
}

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
      << " s if that is what it timed. The tuned avoidance is a bypass (stop, reverse "
      << param_cm(shipped, "reverse_mm") << ", turn left " << param_value(shipped, "turn_deg") << " deg, forward "
      << param_cm(shipped, "aside_mm") << ", turn back " << param_value(shipped, "return_deg") << " deg, pass "
      << param_cm(shipped, "pass_mm") << ", then a wide spiral back to the line), so avoid completion is "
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
    const double phases_s = manoeuvre_s(m);
    d << "**The printed manoeuvre (`tuned-paper-fsm`)** on a robot that can follow the line: braked before the box in "
      << pct(pf->detect_to_avoid.success_pct) << " of the encounters, stopping " << mean(pf->stop_gap_cm, 1)
      << " cm from it (" << param_cm(m, "obstacle_mm") << " threshold), touched it in "
      << pct(pf->encounters_with_contact_pct) << ", and got past it and back on the line in "
      << pct(pf->reacquisition.success_pct) << ". Reverse " << param_cm(m, "reverse_mm") << ", turn left " << param_value(m, "turn_deg")
      << " deg, forward " << param_cm(m, "aside_mm") << " puts the robot's centre about " << param_cm(m, "aside_mm")
      << " left of the line with the box still beside it; the " << param_cm_range(m, "spiral0_mm", "spiral_mm")
      << " spiral to the right then curls back toward the line next to or onto the box. "
      << "Its avoid completion (" << mean(pf->avoid_completion.s) << " s) matches the sum of the printed phases ("
      << fixed(phases_s, 1) << " s on the nominal robot) and the paper's " << num(kFsm[1].mean_s)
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

}  // namespace lmsim::experiment::md
