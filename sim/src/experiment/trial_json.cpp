#include "sim/experiment/trial_json.h"

namespace lmsim::experiment {
namespace {

using nlohmann::json;

// A frame's state: its name in JSON ("FOLLOW" ..), as the firmware prints it.
lm::RunState state_from_json(const json& j) {
  lm::RunState s;
  if (!lm::parse_run_state(j.get<std::string>().c_str(), &s))
    throw json::other_error::create(501, "unknown state '" + j.get<std::string>() + "'", &j);
  return s;
}

// One table of fields per struct, used both ways.
template <class F>
void spec_fields(TrialSpec& s, F&& f) {
  f("elf", s.elf);
  f("config", s.config);
  f("controller", s.controller);
  f("commands", s.commands);
  f("track_json", s.track_json);
  f("robot_json", s.robot_json);
  f("base_pwm", s.base_pwm);
  f("seed", s.seed);
  f("randomize", s.randomize);
  f("start_lateral_cm", s.start_lateral_cm);
  f("start_heading_deg", s.start_heading_deg);
  f("held", s.held);
  f("max_time_s", s.max_time_s);
  f("window_s", s.window_s);
  f("straight_from_cm", s.straight_from_cm);
  f("straight_to_cm", s.straight_to_cm);
  f("rmse_window_s", s.rmse_window_s);
  f("oscillation_skip_s", s.oscillation_skip_s);
  f("trace_every_s", s.trace_every_s);
}

template <class F>
void ping_fields(PingStats& p, F&& f) {
  f("pings", p.pings);
  f("ranged", p.ranged);
  f("correct", p.correct);
  f("near", p.near);
  f("longest_correct_run", p.longest_correct_run);
  f("first_correct_t_s", p.first_correct_t_s);
  f("first_near_t_s", p.first_near_t_s);
}

template <class F>
void event_fields(FsmEvents& e, F&& f) {
  f("detect_s", e.detect_s);
  f("avoid_s", e.avoid_s);
  f("reverse_s", e.reverse_s);
  f("recover_s", e.recover_s);
  f("reacquire_s", e.reacquire_s);
  f("reacquired_via_search", e.reacquired_via_search);
  f("search_s", e.search_s);
  f("found_s", e.found_s);
  f("detect_entries", e.detect_entries);
  f("avoid_entries", e.avoid_entries);
}

template <class F>
void record_fields(TrialRecord& r, F&& f) {
  f("ok", r.ok);
  f("error", r.error);
  f("completed", r.completed);
  f("end_reason", r.end_reason);
  f("track_length_cm", r.track_length_cm);
  f("progress_cm", r.progress_cm);
  f("run_time_s", r.run_time_s);
  f("sim_time_s", r.sim_time_s);
  f("wall_time_s", r.wall_time_s);
  f("mean_speed_m_s", r.mean_speed_m_s);
  f("straight_speed_m_s", r.straight_speed_m_s);
  f("error_frames", r.error_frames);
  f("error_mean_cm", r.error_mean_cm);
  f("error_sd_cm", r.error_sd_cm);
  f("error_max_cm", r.error_max_cm);
  f("error_rmse_cm", r.error_rmse_cm);
  f("window_rmse_cm", r.window_rmse_cm);
  f("follow_s", r.follow_s);
  f("line_lost_events", r.line_lost_events);
  f("collisions", r.collisions);
  f("resets", r.resets);
  f("mode_s", r.mode_s);
  f("avg_current_ma", r.avg_current_ma);
  f("obstacle_mm", r.obstacle_mm);
  f("truth_cm", r.truth_cm);
  f("run_pings", r.run_pings);
  f("run_near_pings", r.run_near_pings);
  f("threshold_cross_s", r.threshold_cross_s);
  f("stop_gap_cm", r.stop_gap_cm);
  f("obstacle_met", r.obstacle_met);
  f("obstacle_detected", r.obstacle_detected);
  f("obstacle_avoided", r.obstacle_avoided);
}

struct Writer {
  json& j;
  template <class T>
  void operator()(const char* k, const T& v) const { j[k] = v; }
};

struct Reader {
  const json& j;
  template <class T>
  void operator()(const char* k, T& v) const { j.at(k).get_to(v); }
};

template <class T, class Fields>
json write(T value, Fields fields) {
  json j = json::object();
  fields(value, Writer{j});
  return j;
}

}  // namespace

json spec_to_json(const TrialSpec& s) { return write(s, [](TrialSpec& v, Writer w) { spec_fields(v, w); }); }

TrialSpec spec_from_json(const json& j) {
  TrialSpec s;
  spec_fields(s, Reader{j});
  return s;
}

json record_to_json(const TrialRecord& r) {
  json j = write(r, [](TrialRecord& v, Writer w) { record_fields(v, w); });
  j["window_pings"] = write(r.window_pings, [](PingStats& v, Writer w) { ping_fields(v, w); });
  j["events"] = write(r.events, [](FsmEvents& v, Writer w) { event_fields(v, w); });
  const Oscillation& o = r.oscillation;
  j["oscillation"] = {{"verdict", static_cast<int>(o.verdict)}, {"cycles", o.cycles}, {"period_s", o.period_s},
                      {"period_cv", o.period_cv}, {"amplitude_cm", o.amplitude_cm}, {"trend", o.trend}};
  json trace = json::array();
  for (const twin::Sample& f : r.trace)
    trace.push_back({f.t_s, f.x_cm, f.y_cm, f.heading_rad, f.s_cm, f.lateral_cm, lm::run_state_text(f.state)});
  j["trace"] = trace;
  j["params"] = r.params;
  return j;
}

TrialRecord record_from_json(const json& j) {
  TrialRecord r;
  record_fields(r, Reader{j});
  ping_fields(r.window_pings, Reader{j.at("window_pings")});
  event_fields(r.events, Reader{j.at("events")});
  const json& o = j.at("oscillation");
  r.oscillation.verdict = static_cast<Verdict>(o.at("verdict").get<int>());
  o.at("cycles").get_to(r.oscillation.cycles);
  o.at("period_s").get_to(r.oscillation.period_s);
  o.at("period_cv").get_to(r.oscillation.period_cv);
  o.at("amplitude_cm").get_to(r.oscillation.amplitude_cm);
  o.at("trend").get_to(r.oscillation.trend);
  j.at("params").get_to(r.params);
  for (const json& f : j.at("trace"))
    r.trace.push_back(twin::Sample{f.at(0).get<double>(), f.at(1).get<double>(), f.at(2).get<double>(),
                                   f.at(3).get<double>(), f.at(4).get<double>(), f.at(5).get<double>(),
                                   state_from_json(f.at(6))});
  return r;
}

json calibrated_to_json(const twin::Calibrated& c) {
  static const char kHex[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(2 * c.eeprom.size());
  for (uint8_t b : c.eeprom) {
    hex += kHex[b >> 4];
    hex += kHex[b & 15];
  }
  return {{"eeprom", hex}, {"procedure_replies", c.procedure_replies}, {"sim_time_s", c.sim_time_s},
          {"wall_time_s", c.wall_time_s}};
}

twin::Calibrated calibrated_from_json(const json& j) {
  twin::Calibrated c;
  const std::string hex = j.at("eeprom").get<std::string>();
  auto nibble = [&j](char h) -> uint8_t {
    if (h >= '0' && h <= '9') return static_cast<uint8_t>(h - '0');
    if (h >= 'a' && h <= 'f') return static_cast<uint8_t>(h - 'a' + 10);
    throw json::other_error::create(501, "eeprom: not hex", &j);
  };
  if (hex.size() % 2) throw json::other_error::create(501, "eeprom: odd length", &j);
  for (size_t i = 0; i < hex.size(); i += 2)
    c.eeprom.push_back(static_cast<uint8_t>(nibble(hex[i]) << 4 | nibble(hex[i + 1])));
  j.at("procedure_replies").get_to(c.procedure_replies);
  j.at("sim_time_s").get_to(c.sim_time_s);
  j.at("wall_time_s").get_to(c.wall_time_s);
  return c;
}

}  // namespace lmsim::experiment
