// JSON <-> RobotSpec (robot_spec.h). Types, presence and unknown keys are
// checked here, ranges in validate().
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "sim/error.h"
#include "sim/world/robot_spec.h"

namespace lmsim::world {
namespace {

using nlohmann::json;
using ojson = nlohmann::ordered_json;


std::string show(const json& v) {
  std::string s = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

class Reader {
 public:
  Reader(const std::string& source, const json& root) : source_(source), root_(root) {}

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw SimError(source_ + ": " + (path.empty() ? "" : path + ": ") + message);
  }
  [[noreturn]] void wrong(const std::string& path, const std::string& expected, const json& got) const {
    fail(path, "expected " + expected + ", got " + show(got));
  }

  double number(const json& v, const std::string& path) const {
    if (!v.is_number()) wrong(path, "a number", v);
    const double d = v.get<double>();
    if (!std::isfinite(d)) wrong(path, "a finite number", v);
    return d;
  }
  void number(const char* key, double& out) const {
    if (const auto it = root_.find(key); it != root_.end()) out = number(*it, key);
  }
  void text(const char* key, std::string& out) const {
    if (const auto it = root_.find(key); it != root_.end()) {
      if (!it->is_string()) wrong(key, "a string", *it);
      out = it->get<std::string>();
    }
  }
  // A number for both sides, or {"left": .., "right": ..} (either may be left out).
  void sides(const char* key, std::array<double, 2>& out) const {
    const auto it = root_.find(key);
    if (it == root_.end()) return;
    if (it->is_number()) {
      out[0] = out[1] = number(*it, key);
      return;
    }
    if (!it->is_object()) wrong(key, "a number or {\"left\": .., \"right\": ..}", *it);
    for (auto s = it->begin(); s != it->end(); ++s)
      if (s.key() != kSideName[0] && s.key() != kSideName[1])
        fail(std::string(key) + "." + s.key(), "unknown key (expected left, right)");
    for (int s = 0; s < 2; ++s)
      if (const auto v = it->find(kSideName[s]); v != it->end()) out[s] = number(*v, std::string(key) + "." + kSideName[s]);
  }

 private:
  std::string source_;
  const json& root_;
};

[[noreturn]] void not_json(const std::string& source, const std::string& what) {
  // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 7: <what>"
  int line = 0, column = 0;
  const size_t at = what.find("at line ");
  if (at != std::string::npos && std::sscanf(what.c_str() + at, "at line %d, column %d", &line, &column) == 2) {
    const size_t colon = what.find(": ", at);
    throw SimError(source + ": not valid JSON at line " + std::to_string(line) + ", column " + std::to_string(column) +
                   ": " + (colon == std::string::npos ? what : what.substr(colon + 2)));
  }
  const size_t end = what.find("] ");
  throw SimError(source + ": not valid JSON: " + (end == std::string::npos ? what : what.substr(end + 2)));
}

// Text that is not UTF-8 comes out with U+FFFD instead of throwing.
std::string dump(const ojson& v) { return v.dump(-1, ' ', false, ojson::error_handler_t::replace); }

bool is_key(const std::string& k) {
  for (const std::string& known : robot_keys())
    if (k == known) return true;
  return false;
}

ojson sides_json(const std::array<double, 2>& v, bool always_object) {
  if (!always_object && v[0] == v[1]) return v[0];
  return ojson{{kSideName[0], v[0]}, {kSideName[1], v[1]}};
}

}  // namespace

const std::vector<std::string>& robot_keys() {
  static const std::vector<std::string> keys = {
      "name",           "description",       "note",          "wheel_track_cm",     "wheel_diameter_cm",
      "chassis_length_cm", "chassis_width_cm", "axle_from_front_cm", "sensor_ahead_cm", "sensor_spacing_cm",
      "sonar_ahead_cm", "sonar_offset_cm",   "motor_gain",    "battery_v",          "bridge_drop_v",
      "dead_band_v",    "motor_lag_s",       "ir_white_mv",   "ir_black_mv",        "ir_noise_mv",
      "sonar_noise_cm"};
  return keys;
}

RobotSpec parse_robot_json(const std::string& text, const std::string& source, const std::string& default_name) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {  // parse errors, and e.g. 406 "number overflow" for 1e999
    not_json(source, e.what());
  }
  const Reader r(source, root);
  if (!root.is_object()) r.wrong("", "a JSON object at the top level", root);
  for (auto it = root.begin(); it != root.end(); ++it) {
    if (is_key(it.key())) continue;
    std::string list;
    for (const std::string& k : robot_keys()) list += (list.empty() ? "" : ", ") + k;
    r.fail("", "unknown key '" + it.key() + "' (expected one of " + list + ")");
  }
  RobotSpec s;
  s.name = default_name.empty() ? "robot" : default_name;
  r.text("name", s.name);
  r.text("description", s.description);
  r.text("note", s.note);
  r.number("wheel_track_cm", s.wheel_track_cm);
  r.number("wheel_diameter_cm", s.wheel_diameter_cm);
  r.number("chassis_length_cm", s.chassis_length_cm);
  r.number("chassis_width_cm", s.chassis_width_cm);
  r.number("axle_from_front_cm", s.axle_from_front_cm);
  r.number("sensor_ahead_cm", s.sensor_ahead_cm);
  r.number("sensor_spacing_cm", s.sensor_spacing_cm);
  r.number("sonar_ahead_cm", s.sonar_ahead_cm);
  r.number("sonar_offset_cm", s.sonar_offset_cm);
  r.sides("motor_gain", s.motor_gain);
  r.number("battery_v", s.battery_v);
  r.number("bridge_drop_v", s.bridge_drop_v);
  r.number("dead_band_v", s.dead_band_v);
  r.number("motor_lag_s", s.motor_lag_s);
  r.sides("ir_white_mv", s.ir_white_mv);
  r.sides("ir_black_mv", s.ir_black_mv);
  r.number("ir_noise_mv", s.ir_noise_mv);
  r.number("sonar_noise_cm", s.sonar_noise_cm);
  validate(s, source);
  return s;
}

std::string robot_json_text(const RobotSpec& r) {
  ojson j;
  j["name"] = r.name;
  if (!r.description.empty()) j["description"] = r.description;
  if (!r.note.empty()) j["note"] = r.note;
  j["wheel_track_cm"] = r.wheel_track_cm;
  j["wheel_diameter_cm"] = r.wheel_diameter_cm;
  j["chassis_length_cm"] = r.chassis_length_cm;
  j["chassis_width_cm"] = r.chassis_width_cm;
  j["axle_from_front_cm"] = r.axle_from_front_cm;
  j["sensor_ahead_cm"] = r.sensor_ahead_cm;
  j["sensor_spacing_cm"] = r.sensor_spacing_cm;
  j["sonar_ahead_cm"] = r.sonar_ahead_cm;
  j["sonar_offset_cm"] = r.sonar_offset_cm;
  j["motor_gain"] = sides_json(r.motor_gain, true);
  j["battery_v"] = r.battery_v;
  j["bridge_drop_v"] = r.bridge_drop_v;
  j["dead_band_v"] = r.dead_band_v;
  j["motor_lag_s"] = r.motor_lag_s;
  j["ir_white_mv"] = sides_json(r.ir_white_mv, false);
  j["ir_black_mv"] = sides_json(r.ir_black_mv, false);
  j["ir_noise_mv"] = r.ir_noise_mv;
  j["sonar_noise_cm"] = r.sonar_noise_cm;
  // One key per line, as the shipped robot files are laid out.
  std::string out = "{\n";
  bool first = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    out += std::string(first ? "" : ",\n") + "  " + dump(ojson(it.key())) + ": " + dump(it.value());
    first = false;
  }
  return out + "\n}\n";
}

}  // namespace lmsim::world
