#include "dashboard/session.h"

#include <chrono>
#include <ctime>
#include <regex>
#include <thread>

#include "dashboard/board_link.h"
#include "dashboard/twin_link.h"
#include "sim/error.h"
#include "sim/world/robot.h"
#include "sim/world/track.h"

namespace lmsim::dashboard {
namespace {

using nlohmann::json;

json xy(world::Vec2 v) { return json::array({std::round(v.x_cm * 10) / 10, std::round(v.y_cm * 10) / 10}); }

// The track from above, for the page: the line every 2 cm, the boxes' corners.
std::string twin_scene(const TwinLink& t) {
  const world::Track& track = t.track();
  json line = json::array();
  for (const world::Vec2& p : track.polyline(2)) line.push_back(xy(p));
  json boxes = json::array();
  for (const world::Obstacle& o : track.obstacles()) {
    json q = json::array();
    for (const world::Vec2& c : o.corners) q.push_back(xy(c));
    boxes.push_back(q);
  }
  return json{{"track", track.name()},
              {"length_cm", track.length_cm()},
              {"line_width_cm", track.line_width_cm()},
              {"line", line},
              {"boxes", boxes}}
      .dump();
}

// "value" of a telemetry row's distance for the plot: mm, "<20" as 20, else none.
json distance_mm(const TelemetryRow& r) {
  const std::string& d = r.dists.empty() ? r.dist : r.dists.back();
  if (d == "<20") return 20;
  if (d.empty() || !std::isdigit(static_cast<unsigned char>(d[0]))) return nullptr;
  return std::stoi(d);
}

bool printable(const std::string& s) {
  for (char c : s)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7E) return false;
  return true;
}

std::string timestamped_name() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char buf[40];
  std::strftime(buf, sizeof buf, "linemaster-%Y%m%d-%H%M%S.log", &tm);
  return buf;
}

}  // namespace

Session::Session(std::unique_ptr<RobotLink> link, Hub& hub, SessionOptions opt)
    : link_(std::move(link)), hub_(hub), opt_(std::move(opt)) {
  twin_ = dynamic_cast<TwinLink*>(link_.get());
  board_ = dynamic_cast<BoardLink*>(link_.get());
  kind_ = twin_ ? "twin" : board_ ? "board" : "serial";
  scene_ = twin_ ? twin_scene(*twin_) : "null";
  if (board_) bench_state_ = json{{"ir_mv", {700, 700}}, {"distance_cm", nullptr}, {"button", "up"}};
  if (!opt_.record_file.empty()) {
    const std::string why = start_recording(opt_.record_file);
    if (!why.empty()) throw SimError("--record " + why);
  }
}

Session::~Session() {
  std::lock_guard<std::mutex> lock(mu_);
  recorder_.stop();
}

std::string Session::hello() const {
  std::lock_guard<std::mutex> lock(mu_);
  json params = json::array();
  for (const std::string& n : param_order_)
    params.push_back(json{{"name", n}, {"value", params_.at(n).value}, {"range", params_.at(n).range}});
  json j{{"k", "hello"},
         {"kind", kind_},
         {"source", link_->describe()},
         {"ready", ready_},
         {"condition", condition_},
         {"recording", recorder_.active() ? json(recorder_.path()) : json(nullptr)},
         {"params", params},
         {"bench", bench_state_}};
  j["scene"] = json::parse(scene_);
  return j.dump();
}

std::string Session::command(const std::string& line) {
  if (line.empty()) return "empty command";
  if (line.size() > kMaxCommand) return "command longer than " + std::to_string(kMaxCommand) + " characters";
  if (!printable(line)) return "command holds a line end or another control character; send one line";
  std::lock_guard<std::mutex> lock(mu_);
  if (!ready_) return "the robot does not take commands yet: " + condition_;
  queued_commands_.push_back(line);
  return "";
}

std::string Session::place_at_start() {
  if (!twin_) return "only the twin can be put back at the start";
  std::lock_guard<std::mutex> lock(mu_);
  queued_place_ = true;
  return "";
}

std::string Session::bench(const json& r) {
  if (!board_) return "bench inputs are for --board only";
  if (!r.is_object() || r.empty()) return "expected an object with ir_mv, distance_cm or button";
  for (const auto& [key, v] : r.items()) {
    if (key == "ir_mv") {
      if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() || v[0] < 0 || v[0] > 5000 ||
          v[1] < 0 || v[1] > 5000)
        return "ir_mv: expected [left, right], each 0..5000 mV";
    } else if (key == "distance_cm") {
      if (!v.is_null() && (!v.is_number() || v < 2 || v > 400)) return "distance_cm: expected 2..400 cm, or null (no echo)";
    } else if (key == "button") {
      if (v != "down" && v != "up") return "button: expected \"down\" or \"up\"";
    } else {
      return "unknown bench input '" + key + "' (ir_mv, distance_cm, button)";
    }
  }
  std::lock_guard<std::mutex> lock(mu_);
  queued_bench_.push_back(r);
  return "";
}

std::string Session::start_recording(const std::string& path) {
  std::string why;
  if (!recorder_.start(path, &why)) return why;
  queued_commands_.push_back("stream on");  // the file begins with its dump and header
  return "";
}

json Session::record(bool on) {
  std::lock_guard<std::mutex> lock(mu_);
  if (on) {
    if (recorder_.active()) return json{{"ok", false}, {"error", "already recording to " + recorder_.path()}};
    if (!ready_) return json{{"ok", false}, {"error", "the robot does not take commands yet: " + condition_}};
    const std::string path = opt_.record_dir + "/" + timestamped_name();
    const std::string why = start_recording(path);
    if (!why.empty()) return json{{"ok", false}, {"error", why}};
    hub_.publish(json{{"k", "status"}, {"ready", ready_}, {"condition", condition_}, {"recording", path}}.dump());
    return json{{"ok", true}, {"path", path}};
  }
  if (!recorder_.active()) return json{{"ok", false}, {"error", "not recording"}};
  const Recorder::Summary s = recorder_.stop();
  hub_.publish(json{{"k", "status"}, {"ready", ready_}, {"condition", condition_}, {"recording", nullptr}}.dump());
  return json{{"ok", true}, {"path", s.path}, {"lines", s.lines}, {"rows", s.rows}};
}

void Session::note_param(const std::string& name, const std::string& value, const std::string& range) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = params_.find(name);
    if (it == params_.end()) {
      param_order_.push_back(name);
      it = params_.emplace(name, Param{}).first;
    }
    it->second.value = value;
    if (!range.empty()) it->second.range = range;
  }
  hub_.publish(json{{"k", "param"}, {"name", name}, {"value", value}, {"range", range}}.dump());
}

void Session::take_line(const LinkLine& l) {
  if (l.text.rfind("# LineMaster", 0) == 0) started_ = false;  // it reset: stream again
  {
    std::lock_guard<std::mutex> lock(mu_);
    recorder_.line(l.text);
  }
  if (is_telemetry_header(l.text)) TelemetryLayout::from_header(l.text, &layout_);
  if (looks_like_telemetry_row(l.text, layout_)) {
    TelemetryRow r;
    if (parse_telemetry_row(l.text, &r, nullptr, nullptr, layout_)) {
      hub_.publish(json{{"k", "row"},
                        {"t", l.wall_ms},
                        {"tm", r.t_ms},
                        {"err", r.err},
                        {"u", r.u},
                        {"pl", r.signed_left()},
                        {"pr", r.signed_right()},
                        {"d", distance_mm(r)},
                        {"fl", r.filt_l},
                        {"fr", r.filt_r},
                        {"s", static_cast<int>(r.state)},
                        {"st", lm::run_state_text(r.state)}}
                       .dump());
      return;
    }
  }
  // A parameter: "# name=value [lo..hi]" (params), "# name=value" (the
  // stream's dump), "OK name=value" (set, get).
  static const std::regex listed(R"(# ([a-z][a-z0-9_]*)=(\S+)(?: \[([^\]]*)\])?)");
  static const std::regex reply(R"(OK ([a-z][a-z0-9_]*)=(\S+))");
  std::smatch m;
  if (std::regex_match(l.text, m, listed) || std::regex_match(l.text, m, reply))
    note_param(m[1].str(), m[2].str(), m.size() > 3 ? m[3].str() : "");
  hub_.publish(json{{"k", "line"}, {"t", l.wall_ms}, {"text", l.text}}.dump());
}

void Session::publish_status() {
  const bool ready = link_->ready();
  const std::string condition = link_->condition();
  json j;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (ready == ready_ && condition == condition_) return;
    ready_ = ready;
    condition_ = condition;
    j = json{{"k", "status"},
             {"ready", ready},
             {"condition", condition},
             {"recording", recorder_.active() ? json(recorder_.path()) : json(nullptr)}};
  }
  hub_.publish(j.dump());
}

void Session::publish_pose(int64_t now_ms) {
  if (!twin_ || now_ms - last_pose_ms_ < kPoseEveryMs) return;
  last_pose_ms_ = now_ms;
  const world::Robot& r = twin_->robot();
  json q = json::array();
  for (const world::Vec2& c : r.footprint()) q.push_back(xy(c));
  hub_.publish(json{{"k", "pose"},
                    {"t", now_ms},
                    {"sim_s", std::round(twin_->time_s() * 1000) / 1000},
                    {"x", r.pose().x_cm},
                    {"y", r.pose().y_cm},
                    {"h", r.pose().heading_rad},
                    {"q", q},
                    {"ir", json::array({xy(r.ir_sensor_position(0)), xy(r.ir_sensor_position(1))})},
                    {"touch", r.touching()}}
                   .dump());
}

void Session::apply_queued() {
  std::vector<std::string> commands;
  std::vector<json> bench;
  bool place;
  {
    std::lock_guard<std::mutex> lock(mu_);
    commands.swap(queued_commands_);
    bench.swap(queued_bench_);
    place = queued_place_;
    queued_place_ = false;
  }
  for (const std::string& c : commands) {
    if (!link_->ready()) {
      hub_.publish(json{{"k", "line"}, {"t", wall_ms_now()}, {"text", "# dashboard: not sent, the robot went away: " + c}}.dump());
      continue;
    }
    link_->send(c);
    hub_.publish(json{{"k", "sent"}, {"t", wall_ms_now()}, {"text", c}}.dump());
  }
  if (place && twin_) {
    twin_->place_at_start();
    hub_.publish(json{{"k", "line"}, {"t", wall_ms_now()}, {"text", "# dashboard: the robot is back at the start"}}.dump());
  }
  for (const json& b : bench) {
    if (b.contains("ir_mv")) board_->set_ir_mv(b["ir_mv"][0].get<int>(), b["ir_mv"][1].get<int>());
    if (b.contains("distance_cm")) board_->set_distance_cm(b["distance_cm"].is_null() ? -1.0 : b["distance_cm"].get<double>());
    if (b.contains("button")) board_->set_button(b["button"] == "down");
    json state;
    {
      std::lock_guard<std::mutex> lock(mu_);
      for (const auto& [key, v] : b.items()) bench_state_[key] = v;
      state = bench_state_;
    }
    state["k"] = "bench";
    hub_.publish(state.dump());
  }
}

void Session::run(const std::atomic<bool>& stop) {
  std::vector<LinkLine> lines;
  while (!stop) {
    lines.clear();
    link_->pump(kSliceUs, &lines);
    for (const LinkLine& l : lines) take_line(l);
    publish_pose(wall_ms_now());
    publish_status();
    if (!started_ && ready_ && opt_.stream_at_start) {  // at start and after every reset
      started_ = true;
      std::lock_guard<std::mutex> lock(mu_);
      // The ranges first, while no rows stream: a listing during the stream costs rows (drops).
      queued_commands_.insert(queued_commands_.begin(), {"params", "stream on"});
    }
    apply_queued();
  }
}

}  // namespace lmsim::dashboard
