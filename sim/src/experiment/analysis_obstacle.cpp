// Tables VI and VII (analysis.h).
#include <algorithm>

#include "sim/experiment/analysis.h"

namespace lmsim::experiment {
namespace {

constexpr int kDebounceRun = 3;       // the paper's three-sample debounce

double pct(double k, double n) { return n > 0 ? 100.0 * k / n : 0.0; }

// Summary of after - before (s) over trials where both happened, and the count.
Summary interval(const std::vector<TrialRecord>& r, double FsmEvents::*from, double FsmEvents::*to) {
  std::vector<double> v;
  for (const TrialRecord& t : r)
    if (t.ok && t.events.*from >= 0 && t.events.*to >= 0) v.push_back(t.events.*to - t.events.*from);
  return stats::summarize(v);
}

}  // namespace

BenchRow analyze_bench(double distance_cm, const std::vector<TrialRecord>& r) {
  double pings = 0, correct = 0, near = 0;
  int n = 0, debounced = 0, recognized = 0, braked = 0;
  std::vector<double> per_encounter, reaction_ms, truth;
  for (const TrialRecord& t : r) {
    if (!t.ok) continue;
    ++n;
    const PingStats& p = t.window_pings;
    pings += p.pings;
    correct += p.correct;
    near += p.near;
    if (p.pings > 0) per_encounter.push_back(pct(p.correct, p.pings));
    debounced += p.longest_correct_run >= kDebounceRun;
    recognized += t.events.detect_s >= 0;
    braked += t.events.avoid_s >= 0;
    if (t.events.avoid_s >= 0 && p.first_near_t_s >= 0) reaction_ms.push_back(1000 * (t.events.avoid_s - p.first_near_t_s));
    if (t.truth_cm >= 0) truth.push_back(t.truth_cm);
  }
  BenchRow j;
  j.distance_cm = distance_cm;
  j.encounters = n;
  j.pings = pings;
  j.detection_pct = pct(correct, pings);
  j.detection_per_encounter_pct = stats::summarize(per_encounter);
  j.debounced_pct = pct(debounced, n);
  j.near_pct = pct(near, pings);
  j.recognized_pct = pct(recognized, n);
  j.braked_pct = pct(braked, n);
  j.reaction_ms = stats::summarize(reaction_ms);
  j.truth_cm = stats::summarize(truth);
  j.threshold_cm = r.empty() ? 0.0 : r.front().obstacle_mm / 10.0;
  return j;
}

FalsePositives analyze_false_positives(const std::vector<TrialRecord>& clear) {
  double pings = 0, near = 0, km = 0, run_s = 0;
  int detects = 0, avoids = 0;
  for (const TrialRecord& t : clear) {
    if (!t.ok) continue;
    pings += t.run_pings;
    near += t.run_near_pings;
    km += t.progress_cm / 1e5;
    run_s += t.run_time_s;
    detects += t.events.detect_entries;
    avoids += t.events.avoid_entries;
  }
  FalsePositives j;
  j.runs = static_cast<int>(clear.size());
  j.pings = pings;
  j.near_pings = near;
  j.false_positive_pct = pct(near, pings);
  j.false_detect_entries = detects;
  j.false_avoid_entries = avoids;
  j.km = km;
  j.hours = run_s / 3600;
  return j;
}

Fsm analyze_fsm(const std::vector<TrialRecord>& enc, const std::vector<TrialRecord>& loss) {
  int n = 0, reached = 0, stopped_clear = 0, completed_avoid = 0, reacquired = 0, finished = 0, collided = 0,
      loops = 0;
  std::vector<double> reaction_ms, gap_cm;
  for (const TrialRecord& t : enc) {
    if (!t.ok) continue;
    ++n;
    const FsmEvents& e = t.events;
    reached += e.avoid_s >= 0;
    stopped_clear += e.avoid_s >= 0 && t.stop_gap_cm > 0;  // braked without touching
    completed_avoid += e.recover_s >= 0 && t.collisions == 0;
    reacquired += e.reacquire_s >= 0 && !e.reacquired_via_search && t.obstacle_avoided;
    finished += t.completed;
    collided += t.collisions > 0;
    loops += e.avoid_entries > 1;
    if (e.avoid_s >= 0 && t.threshold_cross_s >= 0) reaction_ms.push_back(1000 * (e.avoid_s - t.threshold_cross_s));
    if (e.avoid_s >= 0 && t.stop_gap_cm >= 0) gap_cm.push_back(t.stop_gap_cm);
  }
  int lost = 0, found = 0, m = 0;
  for (const TrialRecord& t : loss) {
    if (!t.ok) continue;
    ++m;
    lost += t.events.search_s >= 0;
    found += t.events.found_s >= 0 && t.completed;
  }
  Fsm j;
  j.encounters = n;
  j.reached = reached;
  j.detect_to_avoid = {interval(enc, &FsmEvents::detect_s, &FsmEvents::reverse_s), pct(stopped_clear, n)};
  j.detect_to_brake = {interval(enc, &FsmEvents::detect_s, &FsmEvents::avoid_s), pct(reached, n)};
  j.avoid_completion = {interval(enc, &FsmEvents::avoid_s, &FsmEvents::recover_s), pct(completed_avoid, n)};
  j.reacquisition = {interval(enc, &FsmEvents::recover_s, &FsmEvents::reacquire_s), pct(reacquired, n)};
  j.threshold_to_brake_ms = stats::summarize(reaction_ms);
  j.stop_gap_cm = stats::summarize(gap_cm);
  j.encounters_completed_pct = pct(finished, n);
  j.encounters_with_contact_pct = pct(collided, n);
  j.encounters_looped_pct = pct(loops, n);
  j.line_losses = m;
  j.lost = lost;
  j.recovery = {interval(loss, &FsmEvents::search_s, &FsmEvents::found_s), pct(found, m)};
  return j;
}

}  // namespace lmsim::experiment
