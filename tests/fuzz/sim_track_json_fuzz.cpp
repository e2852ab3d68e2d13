// libFuzzer: the track JSON reader (sim/world/track_spec.h) and the geometry
// built from what it accepts (sim/world/track.h).
//
// Checked: every refusal is a SimError naming the source, quickly (nesting,
// sizes and counts are bounded before anything is built); an accepted track
// stays within the documented limits, every point along it and every
// projection onto it is finite, the tape's coverage is within 0..1, and the
// JSON it writes back (track_json_text) reads again as the same track.
#include <stddef.h>
#include <stdint.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim/error.h"
#include "sim/world/track.h"

namespace {

using namespace lmsim::world;

[[noreturn]] void fail(const char* what, const std::string& detail = "") {
  std::fprintf(stderr, "sim_track_json_fuzz: %s %s\n", what, detail.c_str());
  std::abort();
}

bool finite(const Pose& p) { return std::isfinite(p.x_cm) && std::isfinite(p.y_cm) && std::isfinite(p.heading_rad); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  TrackSpec spec;
  try {
    spec = parse_track_json(text, "fuzz", "track");
  } catch (const lmsim::SimError& e) {
    if (std::string(e.what()).rfind("fuzz:", 0) != 0) fail("message does not name the file:", e.what());
    return 0;
  }
  const Track t = Track::from_spec(spec, "fuzz");
  const double length = t.length_cm();
  if (!(length > 0 && length <= kMaxTrackLengthCm)) fail("length outside the limits");
  if (spec.segments.size() > kMaxSegments || spec.obstacles.size() > kMaxObstacles) fail("too many parts");
  for (int i = 0; i <= 16; ++i) {
    const Pose p = t.point_at(length * i / 16);
    if (!finite(p)) fail("point_at is not finite");
    const Track::Projection pr = t.project(p.at(3, 2));
    if (!std::isfinite(pr.s_cm) || !std::isfinite(pr.lateral_cm) || !(pr.distance_cm >= 0)) fail("projection");
    const double f = t.black_fraction(p.position(), 0.25);
    if (!(f >= 0 && f <= 1)) fail("black fraction outside 0..1");
  }
  if (t.polyline(length / 64).size() > 64 * 2 + spec.segments.size() + 1) fail("polyline too long");

  TrackSpec again;
  try {
    again = parse_track_json(track_json_text(spec), "written", "track");
  } catch (const lmsim::SimError& e) {
    fail("cannot read back what track_json_text wrote:", e.what());
  }
  if (again.segments.size() != spec.segments.size() || again.obstacles.size() != spec.obstacles.size() ||
      again.name != spec.name || std::fabs(total_length_cm(again) - length) > 1e-6 * length)
    fail("track_json_text then parse_track_json changed the track");
  return 0;
}
