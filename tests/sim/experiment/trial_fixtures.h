// Hand-made trial records shared by the analysis and report tests.
#pragma once
#include <vector>

#include "sim/experiment/trial.h"

namespace lmsim::experiment::test {

// One course trial per mean error: completed (or not), 1000 frames, RMSE =
// mean, max twice the mean, the whole 18.1 m course in 50 s, all of it following.
inline std::vector<TrialRecord> course_trials(const std::vector<double>& means, bool completed = true) {
  std::vector<TrialRecord> r;
  for (double m : means) {
    TrialRecord t;
    t.completed = completed;
    t.error_frames = 1000;
    t.error_mean_cm = m;
    t.error_rmse_cm = m;
    t.error_max_cm = 2 * m;
    t.progress_cm = 1810;
    t.run_time_s = 50;
    t.follow_s = 50;
    r.push_back(t);
  }
  return r;
}

// Two box encounters with the same timeline (detect 5.0 s, avoid 5.1, reverse
// 6.1, recover 8.0, back on the line 9.0; sonar within the threshold at
// 4.85 s, stopped 12 cm short); the second touched the box and did not get past.
inline std::vector<TrialRecord> two_encounters() {
  std::vector<TrialRecord> enc(2);
  for (TrialRecord& t : enc) {
    t.events.detect_s = 5.0;
    t.events.avoid_s = 5.1;
    t.events.reverse_s = 6.1;
    t.events.recover_s = 8.0;
    t.events.reacquire_s = 9.0;
    t.threshold_cross_s = 4.85;
    t.stop_gap_cm = 12;
    t.obstacle_avoided = true;
    t.completed = true;
  }
  enc[1].collisions = 1;
  enc[1].obstacle_avoided = false;
  return enc;
}

}  // namespace lmsim::experiment::test
