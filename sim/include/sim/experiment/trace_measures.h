// Measures taken from a trial's 240 Hz camera frames (twin::Sample): speed
// over a stretch of the line, RMS lateral error in a time window, and where
// the obstacles are as the sonar would truly see them (the geometry the
// world model uses, with the nominal RobotParams).
//
//   double v = stretch_speed_m_s(r.samples, 870, 1270);            // -1: never covered it
//   double rmse = window_rmse_cm(r.samples, go_s, go_s + 10);
//   double t = first_within_s(r.samples, track.obstacles(), 25.0);  // sonar within 25 cm
//   double gap = min_gap_cm(r.samples, track.obstacles(), t, t + 1);  // how close the chassis came
#pragma once
#include <string>
#include <vector>

#include "sim/twin/twin.h"
#include "sim/world/obstacle.h"

namespace lmsim::experiment {

// Time from the first frame at or past from_cm along the line (within 15 cm of
// it) to the first at or past to_cm, as a speed; -1 if to_cm was never reached.
double stretch_speed_m_s(const std::vector<twin::Sample>& s, double from_cm, double to_cm);

// sqrt(mean(lateral^2)) over FOLLOW/DETECT frames with t in [t0, t1]; 0 if none.
double window_rmse_cm(const std::vector<twin::Sample>& s, double t0_s, double t1_s);

// The true distance from the sonar to the nearest obstacle in its cone, cm,
// blind zone included (0 when touching); -1 if none is in the cone.
double sonar_truth_cm(const twin::Sample& frame, const std::vector<world::Obstacle>& obstacles);

// First frame time at or after from_s with the sonar truly closer than
// threshold_cm to an obstacle; -1 if never.
double first_within_s(const std::vector<twin::Sample>& s, const std::vector<world::Obstacle>& obstacles,
                      double threshold_cm, double from_s = 0);

// The gap between the chassis (RobotParams' 20 x 15 cm rectangle) and the
// nearest obstacle, cm; 0 when they touch; -1 without obstacles.
double chassis_gap_cm(const twin::Sample& frame, const std::vector<world::Obstacle>& obstacles);
// Its smallest value over frames with t in [t0, t1]; -1 if there are none.
double min_gap_cm(const std::vector<twin::Sample>& s, const std::vector<world::Obstacle>& obstacles, double t0_s,
                  double t1_s);

// Every frame at least every_s apart (the first included), for pictures.
std::vector<twin::Sample> decimate(const std::vector<twin::Sample>& s, double every_s);

}  // namespace lmsim::experiment
