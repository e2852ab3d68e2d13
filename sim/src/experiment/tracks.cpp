#include "sim/experiment/tracks.h"

#include "sim/world/robot.h"
#include "sim/world/track.h"
#include "sim/world/track_spec.h"

namespace lmsim::experiment {
namespace {

using world::SegmentSpec;
using world::TrackSpec;

TrackSpec named(const std::string& name) {
  TrackSpec t;
  t.name = name;
  return t;
}

}  // namespace

std::string course_track_json() {
  TrackSpec t = world::Track::builtin("paper").spec();
  t.name = "paper-course";
  t.obstacles.clear();
  return world::track_json_text(t);
}

std::string paper_track_json() { return world::Track::builtin("paper").to_json_text(); }

std::string figure_track_json() {
  TrackSpec t = named("two-curves");
  t.segments = {SegmentSpec::straight(100), SegmentSpec::arc(30, 90), SegmentSpec::straight(100),
                SegmentSpec::arc(30, -90), SegmentSpec::straight(100)};
  return world::track_json_text(t);
}

double sonar_ahead_of_axle_cm() { return world::RobotParams{}.sonar_ahead_cm; }

std::string bench_track_json(double distance_cm) { return bench_track_json(distance_cm, sonar_ahead_of_axle_cm()); }

std::string bench_track_json(double distance_cm, double sonar_ahead_cm) {
  TrackSpec t = named("bench-" + world::format_number(distance_cm) + "cm");
  t.segments = {SegmentSpec::straight(150)};
  world::ObstaclePlacement box;
  box.at_cm = sonar_ahead_cm + distance_cm + box.depth_cm / 2;
  t.obstacles = {box};
  return world::track_json_text(t);
}

std::string encounter_track_json() { return world::Track::builtin("obstacle").to_json_text(); }

std::string hairpin_track_json(double angle_deg) {
  TrackSpec t = named("hairpin");
  t.segments = {SegmentSpec::straight(100), SegmentSpec::arc(1.0, angle_deg), SegmentSpec::straight(150)};
  return world::track_json_text(t);
}

std::string long_straight_track_json(double length_cm) {
  TrackSpec t = named("straight-" + world::format_number(length_cm) + "cm");
  t.segments = {SegmentSpec::straight(length_cm)};
  return world::track_json_text(t);
}

}  // namespace lmsim::experiment
