#include "sim/world/track_spec.h"

#include <cmath>
#include <sstream>

#include "sim/error.h"

namespace lmsim::world {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& path, const std::string& expected, double got) {
  throw SimError(source + ": " + path + ": expected " + expected + ", got " + format_number(got));
}

// What a length or radius must be; inf is > 0 too, so say "finite" when it is the problem.
std::string positive(double got) { return std::isfinite(got) ? "a number > 0" : "a finite number > 0"; }

// "a number in [-100000, 100000]"
std::string within(double lo, double hi) { return "a number in [" + format_number(lo) + ", " + format_number(hi) + "]"; }

void check_limit(const std::string& source, const std::string& path, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi)) fail(source, path, within(lo, hi), v);
}

std::string index_path(const char* array, size_t i, const char* key) {
  return std::string(array) + "[" + std::to_string(i) + "]." + key;
}

}  // namespace

double SegmentSpec::arc_length_cm() const {
  return kind == Kind::Straight ? length_cm : radius_cm * std::fabs(angle_rad);
}

double total_length_cm(const TrackSpec& spec) {
  double total = 0;
  for (const SegmentSpec& s : spec.segments) total += s.arc_length_cm();
  return total;
}

std::string format_number(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

void validate(const TrackSpec& spec, const std::string& source) {
  const double w = spec.line_width_cm;
  if (!(w > 0 && w <= kMaxLineWidthCm)) fail(source, "line_width_cm", "a number in (0, 10]", w);
  check_limit(source, "start.x_cm", spec.start.x_cm, -kMaxCoordinateCm, kMaxCoordinateCm);
  check_limit(source, "start.y_cm", spec.start.y_cm, -kMaxCoordinateCm, kMaxCoordinateCm);
  check_limit(source, "start.heading_deg", rad_to_deg(spec.start.heading_rad), -kMaxHeadingDeg - 1e-9,
              kMaxHeadingDeg + 1e-9);
  if (spec.segments.empty()) throw SimError(source + ": segments: expected a non-empty array of segments, got []");
  if (spec.segments.size() > kMaxSegments)
    throw SimError(source + ": segments: " + std::to_string(spec.segments.size()) + " segments, at most " +
                   std::to_string(kMaxSegments));
  if (spec.obstacles.size() > kMaxObstacles)
    throw SimError(source + ": obstacles: " + std::to_string(spec.obstacles.size()) + " obstacles, at most " +
                   std::to_string(kMaxObstacles));
  double length = 0;
  for (size_t i = 0; i < spec.segments.size(); ++i) {
    const SegmentSpec& s = spec.segments[i];
    if (s.kind == SegmentSpec::Kind::Straight) {
      if (!(s.length_cm > 0 && std::isfinite(s.length_cm)))
        fail(source, index_path("segments", i, "length_cm"), positive(s.length_cm), s.length_cm);
      if (s.length_cm > kMaxTrackLengthCm)
        fail(source, index_path("segments", i, "length_cm"), "a number <= " + format_number(kMaxTrackLengthCm) + " (1 km)",
             s.length_cm);
      length += s.length_cm;
      continue;
    }
    const std::string radius = index_path("segments", i, "radius_cm");
    if (!(s.radius_cm > 0 && std::isfinite(s.radius_cm))) fail(source, radius, positive(s.radius_cm), s.radius_cm);
    if (s.radius_cm > kMaxRadiusCm) fail(source, radius, "a number <= " + format_number(kMaxRadiusCm) + " (1 km)", s.radius_cm);
    // Tighter than half the tape, the inner edge of the tape folds over itself.
    if (s.radius_cm < w / 2)
      fail(source, radius, "a number >= " + format_number(w / 2) + " (half of line_width_cm)", s.radius_cm);
    const double deg = rad_to_deg(s.angle_rad);
    if (!(deg != 0 && std::fabs(deg) <= kMaxArcAngleDeg + 1e-9))
      fail(source, index_path("segments", i, "angle_deg"), "a non-zero number in [-360, 360]", deg);
    length += s.arc_length_cm();
  }
  if (length > kMaxTrackLengthCm)
    throw SimError(source + ": segments: " + format_number(length) + " cm of track, at most " +
                   format_number(kMaxTrackLengthCm) + " (1 km)");
  for (size_t i = 0; i < spec.obstacles.size(); ++i) {
    const ObstaclePlacement& o = spec.obstacles[i];
    const std::string at = index_path("obstacles", i, "at_cm");
    if (!(o.at_cm >= 0 && std::isfinite(o.at_cm))) fail(source, at, "a number >= 0", o.at_cm);
    if (o.at_cm > length) {
      std::ostringstream len;
      len.setf(std::ios::fixed);
      len.precision(1);
      len << length;
      throw SimError(source + ": " + at + ": " + format_number(o.at_cm) + " is beyond the end of the track (" +
                     len.str() + " cm)");
    }
    check_limit(source, index_path("obstacles", i, "offset_cm"), o.offset_cm, -kMaxObstacleCm, kMaxObstacleCm);
    if (!(o.width_cm > 0)) fail(source, index_path("obstacles", i, "width_cm"), "a number > 0", o.width_cm);
    check_limit(source, index_path("obstacles", i, "width_cm"), o.width_cm, 0, kMaxObstacleCm);
    if (!(o.depth_cm > 0)) fail(source, index_path("obstacles", i, "depth_cm"), "a number > 0", o.depth_cm);
    check_limit(source, index_path("obstacles", i, "depth_cm"), o.depth_cm, 0, kMaxObstacleCm);
  }
}

}  // namespace lmsim::world
