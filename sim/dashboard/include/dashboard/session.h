// One dashboard session: the robot's link, pumped from one thread, turned
// into events for the browser tabs (hub.h), with what the tabs ask for
// (commands, the twin's "put it back at the start", the bench's inputs,
// recording) queued to that thread. What the browser gets, one JSON object
// per event, "k" its kind:
//   row     a telemetry row: t (wall ms when it arrived), tm (the firmware's
//           t_ms), err, u, pl, pr (PWM signed by direction), d (sonar mm or
//           null), fl, fr (filtered IR, ADC counts), s (state number,
//           contract/states.h), st (its name)
//   line    any other line the firmware printed: text
//   sent    a command sent to the robot: text
//   param   a parameter's value as the firmware said it: name, value, range
//   status  ready (writes allowed), condition (why not, in words), recording (path or null)
//   pose    the twin only, ~20 per second: x, y, h (cm, rad), q (chassis
//           corners), ir (sensor positions), touch
//   bench   the bench board only: ir_mv, distance_cm, button
// hello() is what a tab gets first: the source and, for the twin, its track.
//
//   lmsim::dashboard::Hub hub;
//   lmsim::dashboard::Session s(std::move(link), hub, {});
//   std::thread pump([&] { s.run(stop_flag); });
//   std::string why = s.command("set kp 120");   // "" when queued
#pragma once
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dashboard/hub.h"
#include "dashboard/recorder.h"
#include "dashboard/robot_link.h"
#include "sim/telemetry_csv.h"

namespace lmsim::dashboard {

class TwinLink;
class BoardLink;

struct SessionOptions {
  std::string record_dir = ".";  // where the page's Record button writes
  std::string record_file;       // non-empty: record from the start, to this file
  bool stream_at_start = true;   // `stream on` and `params` once the firmware takes commands
};

class Session {
 public:
  static constexpr size_t kMaxCommand = 200;
  static constexpr int64_t kSliceUs = 5000;
  static constexpr int64_t kPoseEveryMs = 50;

  Session(std::unique_ptr<RobotLink> link, Hub& hub, SessionOptions opt);
  ~Session();

  // The pump: until stop is set. Publishes every line as it comes.
  void run(const std::atomic<bool>& stop);

  // From any thread. "" when accepted (acted on within a slice), else why not.
  std::string command(const std::string& line);
  std::string place_at_start();
  std::string bench(const nlohmann::json& request);
  // Starts (writes to record_dir/linemaster-YYYYmmdd-HHMMSS.log) or stops
  // recording; the reply names the file (and, stopping, its rows), or the error.
  nlohmann::json record(bool on);

  std::string hello() const;
  const std::string& kind() const { return kind_; }

 private:
  struct Param {
    std::string value, range;
  };
  void take_line(const LinkLine& l);
  void publish_status();
  void publish_pose(int64_t now_ms);
  void note_param(const std::string& name, const std::string& value, const std::string& range);
  void apply_queued();
  std::string start_recording(const std::string& path);

  std::unique_ptr<RobotLink> link_;
  TwinLink* twin_ = nullptr;
  BoardLink* board_ = nullptr;
  Hub& hub_;
  SessionOptions opt_;
  std::string kind_, scene_;

  mutable std::mutex mu_;  // everything below
  std::vector<std::string> queued_commands_;
  bool queued_place_ = false;
  std::vector<nlohmann::json> queued_bench_;
  nlohmann::json bench_state_;
  Recorder recorder_;
  std::vector<std::string> param_order_;
  std::map<std::string, Param> params_;
  bool ready_ = false;
  std::string condition_;

  TelemetryLayout layout_;  // the pump thread's own
  bool started_ = false;
  int64_t last_pose_ms_ = 0;
};

}  // namespace lmsim::dashboard
