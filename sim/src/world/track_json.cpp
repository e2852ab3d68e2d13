// JSON <-> TrackSpec. Types and presence are checked here, ranges in validate().
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>

#include "sim/error.h"
#include "sim/suggest.h"
#include "sim/world/track_spec.h"

namespace lmsim::world {

namespace {

using nlohmann::json;

std::string key_path(const std::string& base, const std::string& k);

std::string show(const json& v) {
  std::string s = v.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw SimError(source_ + ": " + (path.empty() ? "" : path + ": ") + message);
  }
  [[noreturn]] void wrong(const std::string& path, const std::string& expected, const json& got) const {
    fail(path, "expected " + expected + ", got " + show(got));
  }

  // Every key of obj must be one of `known` (or a comment: "description", "note").
  void only(const json& obj, const std::string& path, const std::vector<std::string>& known) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      const std::string& k = it.key();
      if (k == "description" || k == "note" || std::find(known.begin(), known.end(), k) != known.end()) continue;
      std::string list;
      for (const std::string& n : known) list += (list.empty() ? "" : ", ") + n;
      const std::string near = closest(k, known);
      fail(key_path(path, k), "unknown key" + (near.empty() ? "" : " (did you mean " + near + "?)") + "; expected " +
                                  list + " (or description, note)");
    }
  }

  // A number under `key`; `fallback` when absent, else the key is required.
  double number(const json& obj, const char* key, const std::string& path, const std::string& expected,
                std::optional<double> fallback) const {
    const auto it = obj.find(key);
    if (it == obj.end()) {
      if (fallback) return *fallback;
      fail(path, "missing, expected " + expected);
    }
    if (!it->is_number()) wrong(path, expected, *it);
    const double v = it->get<double>();
    if (!std::isfinite(v)) wrong(path, expected, *it);
    return v;
  }

 private:
  std::string source_;
};

std::string key_path(const std::string& base, const std::string& k) { return base.empty() ? k : base + "." + k; }
std::string key(const std::string& base, const char* k) { return key_path(base, k); }
std::string item(const char* array, size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

[[noreturn]] void not_json(const std::string& source, const json::parse_error& e) {
  // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 7: <what>"
  const std::string what = e.what();
  int line = 0, column = 0;
  const size_t at = what.find("at line ");
  std::string message = what;
  if (at != std::string::npos && std::sscanf(what.c_str() + at, "at line %d, column %d", &line, &column) == 2) {
    const size_t colon = what.find(": ", at);
    if (colon != std::string::npos) message = what.substr(colon + 2);
  }
  throw SimError(source + ": not valid JSON at line " + std::to_string(line) + ", column " + std::to_string(column) +
                 ": " + message);
}

SegmentSpec read_segment(const Reader& r, const json& j, const std::string& path) {
  if (!j.is_object()) r.wrong(path, "an object", j);
  const auto type = j.find("type");
  const std::string type_path = key(path, "type");
  if (type == j.end()) r.fail(type_path, "missing, expected \"straight\" or \"arc\"");
  if (type->is_string() && type->get<std::string>() == "straight") {
    r.only(j, path, {"type", "length_cm"});
    return SegmentSpec::straight(r.number(j, "length_cm", key(path, "length_cm"), "a number > 0", std::nullopt));
  }
  if (type->is_string() && type->get<std::string>() == "arc") {
    r.only(j, path, {"type", "radius_cm", "angle_deg"});
    const double radius = r.number(j, "radius_cm", key(path, "radius_cm"), "a number > 0", std::nullopt);
    const double angle =
        r.number(j, "angle_deg", key(path, "angle_deg"), "a non-zero number in [-360, 360]", std::nullopt);
    return SegmentSpec::arc(radius, angle);
  }
  r.wrong(type_path, "\"straight\" or \"arc\"", *type);
}

ObstaclePlacement read_obstacle(const Reader& r, const json& j, const std::string& path) {
  if (!j.is_object()) r.wrong(path, "an object", j);
  r.only(j, path, {"at_cm", "offset_cm", "width_cm", "depth_cm"});
  ObstaclePlacement o;
  o.at_cm = r.number(j, "at_cm", key(path, "at_cm"), "a number >= 0", std::nullopt);
  o.offset_cm = r.number(j, "offset_cm", key(path, "offset_cm"), "a number", o.offset_cm);
  o.width_cm = r.number(j, "width_cm", key(path, "width_cm"), "a number > 0", o.width_cm);
  o.depth_cm = r.number(j, "depth_cm", key(path, "depth_cm"), "a number > 0", o.depth_cm);
  return o;
}

// nlohmann's parser nests without limit, but dump() and the messages recurse:
// 80 000 '[' overflowed the stack. Track files nest 4 deep; refuse beyond kMaxDepth.
constexpr int kMaxDepth = 32;

void check_depth(const std::string& source, const std::string& text) {
  int depth = 0, line = 1, column = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    ++column;
    if (c == '\n') {
      ++line;
      column = 0;
    }
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth)
        throw SimError(source + ": not valid JSON at line " + std::to_string(line) + ", column " +
                       std::to_string(column) + ": nested more than " + std::to_string(kMaxDepth) + " levels deep");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

// Degrees as written: whole numbers stay whole after the trip through radians.
double clean_deg(double rad) {
  const double deg = rad_to_deg(rad);
  return std::round(deg * 1e9) / 1e9;
}

}  // namespace

TrackSpec parse_track_json(const std::string& text, const std::string& source, const std::string& default_name) {
  check_depth(source, text);
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    not_json(source, e);
  } catch (const json::exception& e) {  // e.g. 406 "number overflow" for 1e999
    const std::string what = e.what();
    const size_t end = what.find("] ");
    throw SimError(source + ": not valid JSON: " + (end == std::string::npos ? what : what.substr(end + 2)));
  }
  const Reader r(source);
  if (!root.is_object()) r.wrong("", "a JSON object at the top level", root);
  r.only(root, "", {"name", "line_width_cm", "start", "segments", "obstacles"});

  TrackSpec spec;
  spec.name = default_name.empty() ? "track" : default_name;
  if (const auto it = root.find("name"); it != root.end()) {
    if (!it->is_string()) r.wrong("name", "a string", *it);
    spec.name = it->get<std::string>();
  }
  spec.line_width_cm = r.number(root, "line_width_cm", "line_width_cm", "a number in (0, 10]", spec.line_width_cm);
  if (const auto it = root.find("start"); it != root.end()) {
    if (!it->is_object()) r.wrong("start", "an object with x_cm, y_cm and heading_deg", *it);
    r.only(*it, "start", {"x_cm", "y_cm", "heading_deg"});
    spec.start.x_cm = r.number(*it, "x_cm", "start.x_cm", "a number", std::nullopt);
    spec.start.y_cm = r.number(*it, "y_cm", "start.y_cm", "a number", std::nullopt);
    spec.start.heading_rad = deg_to_rad(r.number(*it, "heading_deg", "start.heading_deg", "a number", std::nullopt));
  }
  const auto segments = root.find("segments");
  if (segments == root.end()) r.fail("segments", "missing, expected a non-empty array of segments");
  if (!segments->is_array() || segments->empty()) r.wrong("segments", "a non-empty array of segments", *segments);
  for (size_t i = 0; i < segments->size(); ++i)
    spec.segments.push_back(read_segment(r, (*segments)[i], item("segments", i)));
  if (const auto it = root.find("obstacles"); it != root.end()) {
    if (!it->is_array()) r.wrong("obstacles", "an array", *it);
    for (size_t i = 0; i < it->size(); ++i) spec.obstacles.push_back(read_obstacle(r, (*it)[i], item("obstacles", i)));
  }
  validate(spec, source);
  return spec;
}

std::string track_json_text(const TrackSpec& spec) {
  using ojson = nlohmann::ordered_json;
  ojson start = {{"x_cm", spec.start.x_cm}, {"y_cm", spec.start.y_cm}, {"heading_deg", clean_deg(spec.start.heading_rad)}};
  std::string out = "{\n";
  out += "  \"name\": " + ojson(spec.name).dump() + ",\n";
  out += "  \"line_width_cm\": " + ojson(spec.line_width_cm).dump() + ",\n";
  out += "  \"start\": " + start.dump() + ",\n";
  out += "  \"segments\": [\n";
  for (size_t i = 0; i < spec.segments.size(); ++i) {
    const SegmentSpec& s = spec.segments[i];
    const ojson seg = s.kind == SegmentSpec::Kind::Straight
                          ? ojson{{"type", "straight"}, {"length_cm", s.length_cm}}
                          : ojson{{"type", "arc"}, {"radius_cm", s.radius_cm}, {"angle_deg", clean_deg(s.angle_rad)}};
    out += "    " + seg.dump() + (i + 1 < spec.segments.size() ? ",\n" : "\n");
  }
  out += "  ],\n";
  out += "  \"obstacles\": [";
  for (size_t i = 0; i < spec.obstacles.size(); ++i) {
    const ObstaclePlacement& o = spec.obstacles[i];
    const ojson ob = {{"at_cm", o.at_cm}, {"offset_cm", o.offset_cm}, {"width_cm", o.width_cm}, {"depth_cm", o.depth_cm}};
    out += (i == 0 ? "\n    " : ",\n    ") + ob.dump();
  }
  out += spec.obstacles.empty() ? "]\n" : "\n  ]\n";
  out += "}\n";
  return out;
}

}  // namespace lmsim::world
