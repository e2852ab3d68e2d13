#include "sim/world/track.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/error.h"
#include "sim/world/builtin_tracks.h"
#include "sim/world/disc_coverage.h"

namespace lmsim::world {

Track::Track(TrackSpec spec) : spec_(std::move(spec)) {
  Pose pose = spec_.start;
  double s0 = 0;
  for (const SegmentSpec& s : spec_.segments) {
    segments_.push_back(TrackSegment::place(s, pose, s0));
    pose = segments_.back().end();
    s0 += segments_.back().length_cm;
  }
  length_cm_ = s0;
  bounds_ = segments_.front().box;
  for (const TrackSegment& t : segments_) {
    bounds_.include({t.box.min_x, t.box.min_y});
    bounds_.include({t.box.max_x, t.box.max_y});
  }
  for (const ObstaclePlacement& o : spec_.obstacles) {
    const Pose on_line = point_at(o.at_cm);
    const Vec2 c = on_line.at(0, o.offset_cm);
    Obstacle ob = make_obstacle({c.x_cm, c.y_cm, on_line.heading_rad}, o.width_cm, o.depth_cm);
    ob.at_cm = o.at_cm;
    ob.offset_cm = o.offset_cm;
    obstacles_.push_back(ob);
  }
}

Track Track::from_spec(const TrackSpec& spec, const std::string& source_name) {
  validate(spec, source_name);
  return Track(spec);
}

Track Track::from_json_text(const std::string& text, const std::string& source_name) {
  return Track(parse_track_json(text, source_name, "track"));
}

Track Track::from_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw SimError(path + ": a folder, not a track file (built-in tracks: " + [] {
      std::string list;
      for (const std::string& n : builtin_track_names()) list += (list.empty() ? "" : ", ") + n;
      return list;
    }() + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SimError(path + ": cannot open track file (" + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  return Track(parse_track_json(text.str(), path, std::filesystem::path(path).stem().string()));
}

Track Track::builtin(const std::string& name) {
  return from_spec(builtin_track_spec(name), "built-in track " + name);
}

std::vector<std::string> Track::builtin_names() { return builtin_track_names(); }

Track Track::load(const std::string& name_or_path) {
  const std::vector<std::string> names = builtin_track_names();
  if (std::find(names.begin(), names.end(), name_or_path) != names.end()) return builtin(name_or_path);
  const bool looks_like_path = name_or_path.find('/') != std::string::npos ||
                               std::filesystem::path(name_or_path).extension() == ".json";
  if (looks_like_path || std::filesystem::exists(name_or_path)) return from_file(name_or_path);
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw SimError("track \"" + name_or_path + "\": neither a built-in track (" + list + ") nor a file");
}

Pose Track::point_at(double s_cm) const {
  const double s = std::clamp(s_cm, 0.0, length_cm_);
  // The last segment starting at or before s.
  auto it = std::upper_bound(segments_.begin(), segments_.end(), s,
                             [](double v, const TrackSegment& t) { return v < t.s0_cm; });
  const TrackSegment& seg = it == segments_.begin() ? segments_.front() : *(it - 1);
  return seg.point_at(s - seg.s0_cm);
}

bool Track::closed() const {
  const Pose a = start(), b = point_at(length_cm_);
  const double turn = std::remainder(b.heading_rad - a.heading_rad, 2 * kPi);
  return std::hypot(b.x_cm - a.x_cm, b.y_cm - a.y_cm) < 1.0 && std::fabs(turn) < kPi / 180;
}

Track::Projection Track::nearest_in(Vec2 p, double lo_cm, double hi_cm) const {
  Projection best{0, 0, -1};
  for (const TrackSegment& t : segments_) {
    const double lo = std::max(lo_cm, t.s0_cm) - t.s0_cm;
    const double hi = std::min(hi_cm, t.s0_cm + t.length_cm) - t.s0_cm;
    if (lo > hi) continue;
    const TrackSegment::Nearest n = t.nearest(p, lo, hi);
    if (best.distance_cm < 0 || n.distance_cm < best.distance_cm) best = {t.s0_cm + n.local_s_cm, n.lateral_cm, n.distance_cm};
  }
  return best;
}

Track::Projection Track::project(Vec2 p) const { return nearest_in(p, 0, length_cm_); }

Track::Projection Track::project_near(Vec2 p, double s_hint_cm, double window_cm) const {
  const double w = std::fabs(window_cm);
  const double hint = std::clamp(s_hint_cm, 0.0, length_cm_);
  return nearest_in(p, std::max(0.0, hint - w), std::min(length_cm_, hint + w));
}

double Track::black_fraction(Vec2 centre, double spot_radius_cm) const {
  const double half = spec_.line_width_cm / 2;
  const double reach = half + std::max(0.0, spot_radius_cm);
  if (!bounds_.contains(centre, reach)) return 0.0;
  double best = 0;
  for (const TrackSegment& t : segments_) {
    if (!t.box.contains(centre, reach)) continue;
    const double d = t.nearest(centre, 0, t.length_cm).distance_cm;
    if (d > reach) continue;
    best = std::max(best, disc_fraction_in_strip(d, half, spot_radius_cm));
    if (best >= 1.0) break;
  }
  return best;
}

std::vector<Vec2> Track::polyline(double step_cm) const {
  const double step = step_cm > 0 ? step_cm : 1.0;
  std::vector<Vec2> out;
  for (const TrackSegment& t : segments_) {
    const int n = std::max(1, static_cast<int>(std::ceil(t.length_cm / step)));
    for (int i = 0; i < n; ++i) out.push_back(t.point_at(t.length_cm * i / n).position());
  }
  out.push_back(segments_.back().end().position());
  return out;
}

}  // namespace lmsim::world
