// The tracks the experiments run on, as JSON text for TwinOptions::track_json
// (schema in docs/twin.md). Lengths in cm, angles in degrees.
//
//   course     the built-in `paper` track without its obstacle (18.1 m: the 5 m
//              straight, radii 15..50 cm both ways, the S-turn): Tables IV, V
//   figure     the paper's Fig. "10 s run with two 90 degree curves": straight
//              100, R30 left 90, straight 100, R30 right 90, straight 100 (3.9 m)
//   bench      a 150 cm straight with a 10 x 10 cm box whose near face is d cm
//              ahead of the sonar of a robot placed at the start (Table VI)
//   paper      the built-in `paper` track as it is, obstacle included (Table VIII)
//   encounter  the built-in `obstacle` track: 4 m straight, box at 2 m (Table VII)
//   hairpin    straight 100, a corner of radius 1 cm turning angle_deg, straight
//              150: sharper than the robot can follow, so it loses the line
//   long straight   for the Ziegler-Nichols sweep (no curves to disturb the cycle)
//
//   opt.track_json = lmsim::experiment::bench_track_json(20);
#pragma once
#include <string>

namespace lmsim::experiment {

std::string course_track_json();
std::string paper_track_json();
std::string figure_track_json();
// The box's near face distance_cm ahead of a sonar sonar_ahead_cm ahead of the start (the robot's axle).
std::string bench_track_json(double distance_cm, double sonar_ahead_cm);
std::string bench_track_json(double distance_cm);  // the nominal robot's sonar
std::string encounter_track_json();
std::string hairpin_track_json(double angle_deg);
std::string long_straight_track_json(double length_cm);

// Where the course's 5 m straight is, well clear of its curves: speed on it
// is the robot's straight-line speed (Table V's "speed").
constexpr double kCourseStraightFromCm = 870;
constexpr double kCourseStraightToCm = 1270;

// The nominal sonar's distance ahead of the axle (the robot's pose), from RobotParams.
double sonar_ahead_of_axle_cm();

}  // namespace lmsim::experiment
