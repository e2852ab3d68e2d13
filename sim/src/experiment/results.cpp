// results.json <-> ExperimentResults (results.h). Each struct's keys are
// listed once, in fields(); the same list writes and reads, so the two
// directions cannot disagree.
#include "sim/experiment/results.h"

#include <cmath>
#include <fstream>
#include <type_traits>

#include "sim/error.h"

namespace lmsim::experiment {
namespace {

using nlohmann::json;

// ---- every struct's keys (a member's name is its key)

template <class F>
void fields(Welch& w, F& f) {
  f("t", w.t), f("df", w.df), f("p_one_tailed", w.p_one_tailed), f("p_two_tailed", w.p_two_tailed);
}
template <class F>
void fields(TTest& w, F& f) {
  f("t", w.t), f("df", w.df), f("p_one_tailed", w.p_one_tailed);
}
template <class F>
void fields(CourseGroup& g, F& f) {
  f("trials", g.trials), f("ran", g.ran), f("completed", g.completed), f("completion", g.completion);
  f("error_cm", g.error_cm), f("rmse_pooled_cm", g.rmse_pooled_cm), f("worst_frame_cm", g.worst_frame_cm);
  f("progress_m_mean", g.progress_m_mean), f("follow_fraction", g.follow_fraction);
  f("line_lost_per_run", g.line_lost_per_run), f("error_completed_cm", g.error_completed_cm);
  f("failure_places", g.failure_places);
}
template <class F>
void fields(ErrorTrace& t, F& f) {
  f("t_s", t.t_s), f("lateral_cm", t.lateral_cm), f("state", t.state);
}
template <class F>
void fields(FigureRuns& g, F& f) {
  f("rmse_cm", g.rmse_cm), f("completed", g.completed), f("trace", g.trace), f("trace_rmse_cm", g.trace_rmse_cm);
}
template <class F>
void fields(Figure& g, F& f) {
  f("pid", g.pid), f("onoff", g.onoff);
}
template <class F>
void fields(Tracking& t, F& f) {
  f("pid", t.pid), f("onoff", t.onoff), f("welch", t.welch), f("cohens_d", t.cohens_d);
  f("improvement_mean_pct", t.improvement_mean_pct), f("improvement_sd_pct", t.improvement_sd_pct);
  f("figure", t.figure);
}
template <class F>
void fields(SpeedRow& r, F& f) {
  fields(static_cast<CourseGroup&>(r), f);
  f("pwm", r.pwm), f("course_speed_m_s", r.course_speed_m_s), f("straight_speed_m_s", r.straight_speed_m_s);
}
template <class F>
void fields(BenchRow& r, F& f) {
  f("distance_cm", r.distance_cm), f("encounters", r.encounters), f("pings", r.pings);
  f("detection_pct", r.detection_pct), f("detection_per_encounter_pct", r.detection_per_encounter_pct);
  f("debounced_pct", r.debounced_pct), f("near_pct", r.near_pct), f("recognized_pct", r.recognized_pct);
  f("braked_pct", r.braked_pct), f("reaction_ms", r.reaction_ms), f("truth_cm", r.truth_cm);
  f("threshold_cm", r.threshold_cm);
}
template <class F>
void fields(FalsePositives& p, F& f) {
  f("runs", p.runs), f("pings", p.pings), f("near_pings", p.near_pings), f("false_positive_pct", p.false_positive_pct);
  f("false_detect_entries", p.false_detect_entries), f("false_avoid_entries", p.false_avoid_entries);
  f("km", p.km), f("hours", p.hours);
}
template <class F>
void fields(Obstacle& o, F& f) {
  f("rows", o.rows), f("false_positives", o.false_positives);
}
template <class F>
void fields(FsmTiming& t, F& f) {
  f("s", t.s), f("success_pct", t.success_pct);
}
template <class F>
void fields(Fsm& s, F& f) {
  f("encounters", s.encounters), f("reached", s.reached), f("detect_to_avoid", s.detect_to_avoid);
  f("detect_to_brake", s.detect_to_brake), f("avoid_completion", s.avoid_completion);
  f("reacquisition", s.reacquisition), f("threshold_to_brake_ms", s.threshold_to_brake_ms);
  f("stop_gap_cm", s.stop_gap_cm), f("encounters_completed_pct", s.encounters_completed_pct);
  f("encounters_with_contact_pct", s.encounters_with_contact_pct);
  f("encounters_looped_pct", s.encounters_looped_pct), f("line_losses", s.line_losses), f("lost", s.lost);
  f("recovery", s.recovery);
}
template <class F>
void fields(PowerMode& m, F& f) {
  f("mode", m.mode), f("current_ma", m.current_ma), f("duty_pct", m.duty_pct), f("weighted_ma", m.weighted_ma);
  f("time_s", m.time_s);
}
template <class F>
void fields(Power& p, F& f) {
  f("runs", p.runs), f("modes", p.modes), f("weighted_ma", p.weighted_ma), f("runtime_h", p.runtime_h);
  f("total_s", p.total_s);
}
template <class F>
void fields(AblationResult& a, F& f) {
  f("protocol", a.protocol), f("trials", a.trials), f("completed", a.completed);  // protocol first: it decides the rest
  if (a.protocol == "tracking") {
    f("error_mean_cm", a.error_mean_cm), f("progress_m_mean", a.progress_m_mean);
    f("line_lost_per_run", a.line_lost_per_run);
  } else if (a.protocol == "encounter") {
    f("avoided", a.avoided), f("contact", a.contact), f("stop_gap_cm_mean", a.stop_gap_cm_mean);
  } else {
    f("gave_up", a.gave_up), f("search_s_mean", a.search_s_mean), f("search_mah_mean", a.search_mah_mean);
  }
}
template <class F>
void fields(AblationRow& a, F& f) {
  f("config", a.config), f("protocol", a.protocol), f("changes", a.changes), f("result", a.result);
  f("baseline", a.baseline);
}
template <class F>
void fields(RobustnessCell& c, F& f) {
  f("track", c.track), f("pwm", c.pwm), f("trials", c.trials), f("ran", c.ran), f("completed", c.completed);
  f("met_box", c.met_box), f("passed_box", c.passed_box), f("error_cm", c.error_cm), f("lap_s", c.lap_s);
  f("progress_m_mean", c.progress_m_mean), f("end_reasons", c.end_reasons);
}
template <class F>
void fields(RobustnessRobot& r, F& f) {
  f("param", r.param), f("value", r.value), f("cells", r.cells);
}
template <class F>
void fields(Robustness& r, F& f) {
  f("pwms", r.pwms), f("tracks", r.tracks), f("nominal_n", r.nominal_n), f("sweep_n", r.sweep_n);
  f("joint_n", r.joint_n), f("nominal", r.nominal), f("joint", r.joint), f("sweep", r.sweep);
}
template <class F>
void fields(TrackGeometry& t, F& f) {
  f("name", t.name), f("line", t.line), f("obstacles", t.obstacles);
}
template <class F>
void fields(Picture& p, F& f) {
  f("t_s", p.t_s), f("x_cm", p.x_cm), f("y_cm", p.y_cm), f("state", p.state), f("completed", p.completed);
  f("end_reason", p.end_reason), f("collisions", p.collisions), f("params", p.params), f("track", p.track);
}
template <class F>
void fields(TunePoint& p, F& f) {
  f("kp", p.kp), f("seeds", p.seeds), f("on_line", p.on_line), f("verdict", p.verdict), f("period_s", p.period_s);
  f("amplitude_cm", p.amplitude_cm), f("error_mean_cm", p.error_mean_cm);
}
template <class F>
void fields(TunedGains& g, F& f) {
  f("name", g.name), f("kp", g.kp), f("ki", g.ki), f("kd", g.kd), f("source", g.source), f("course", g.course);
}
template <class F>
void fields(TunePaper& p, F& f) {
  f("ku", p.ku), f("tu_s", p.tu_s);
}
template <class F>
void fields(Tune& t, F& f) {
  f("config", t.config), f("base_pwm", t.base_pwm), f("straight_cm", t.straight_cm), f("seeds", t.seeds);
  f("skip_s", t.skip_s), f("points", t.points), f("found", t.found), f("ku_first", t.ku_first);
  f("tu_first_s", t.tu_first_s), f("edge_found", t.edge_found), f("ku_edge", t.ku_edge), f("tu_edge_s", t.tu_edge_s);
  f("edge_reason", t.edge_reason), f("paper", t.paper), f("gains", t.gains);
}
template <class F>
void fields(FsmCiCheck& c, F& f) {
  f("metric", c.metric), f("printed", c.printed), f("implied", c.implied);
}
template <class F>
void fields(PaperChecks& c, F& f) {
  f("pid_ci_implied", c.pid_ci_implied), f("pid_ci_printed", c.pid_ci_printed);
  f("onoff_ci_implied", c.onoff_ci_implied), f("onoff_ci_printed", c.onoff_ci_printed);
  f("welch", c.welch), f("pooled", c.pooled), f("cohens_d_implied", c.cohens_d_implied);
  f("cohens_d_printed", c.cohens_d_printed), f("improvement_mean_pct_implied", c.improvement_mean_pct_implied);
  f("improvement_sd_pct_implied", c.improvement_sd_pct_implied), f("fsm_ci", c.fsm_ci);
  f("power_weighted_ma_implied", c.power_weighted_ma_implied), f("power_duty_sum_pct", c.power_duty_sum_pct);
  f("power_runtime_h_at_printed_ma", c.power_runtime_h_at_printed_ma);
  f("power_runtime_h_at_implied_ma", c.power_runtime_h_at_implied_ma);
  f("detection_mean_of_rows_pct", c.detection_mean_of_rows_pct);
}
template <class F>
void fields(RunStats& s, F& f) {
  f("trials_requested", s.trials_requested), f("trials_run", s.trials_run), f("trials_failed", s.trials_failed);
  f("calibrations", s.calibrations), f("wall_s", s.wall_s), f("simulated_s", s.simulated_s);
  f("calibration_simulated_s", s.calibration_simulated_s), f("worker_wall_s", s.worker_wall_s);
  f("failures", s.failures);
}
template <class F>
void fields(Meta& m, F& f) {
  f("experiment", m.experiment), f("quick", m.quick), f("command", m.command), f("base_seed", m.base_seed);
  f("seeds", m.seeds), f("jobs", m.jobs), f("elf", m.elf), f("elf_fingerprint", m.elf_fingerprint);
  f("configs", m.configs), f("robot", m.robot), f("wall_time_s", m.wall_time_s), f("cpu_time_s", m.cpu_time_s);
  f("load_average_1min", m.load_average_1min), f("run", m.run), f("tune_run", m.tune_run);
  f("firmware", m.firmware);
}
template <class F>
void fields(ExperimentResults& r, F& f) {
  f("meta", r.meta), f("tracking", r.tracking), f("speed", r.speed), f("obstacle", r.obstacle), f("fsm", r.fsm);
  f("power", r.power), f("pictures", r.pictures), f("ablation", r.ablation), f("tune", r.tune);
  f("robustness", r.robustness), f("paper_checks", r.paper_checks);
}

// ---- values

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
template <class T>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};
template <class T>
struct is_map : std::false_type {};
template <class T>
struct is_map<std::map<std::string, T>> : std::true_type {};

// Where reading failed: the key's path ("tracking.tuned.pid.error_cm") and what was wrong.
struct KeyError {
  std::string path, problem;
};

template <class T>
json write(const T& v);
template <class T>
void read(const json& j, const std::string& path, T& v);

struct Writer {
  json& out;
  template <class T>
  void operator()(const char* key, const T& v) {
    if constexpr (is_optional<T>::value) {
      if (v) out[key] = write(*v);  // absent stays absent
    } else {
      out[key] = write(v);
    }
  }
};

struct Reader {
  const json& in;
  const std::string& path;
  template <class T>
  void operator()(const char* key, T& v) {
    const std::string p = path.empty() ? key : path + "." + key;
    const auto it = in.find(key);
    if constexpr (is_optional<T>::value) {
      if (it == in.end() || it->is_null()) return v.reset();
      v.emplace();
      read(*it, p, *v);
    } else {
      if (it == in.end()) throw KeyError{p, "missing key"};
      read(*it, p, v);
    }
  }
};

json write_summary(const Summary& s) {
  if (s.n == 0) return {{"n", 0}};
  return {{"n", s.n},     {"mean", s.mean}, {"sd", s.stddev}, {"min", s.min},
          {"max", s.max}, {"ci95", {s.ci95_low, s.ci95_high}}, {"rmse", s.rmse_about_zero}};
}

void read_summary(const json& j, const std::string& path, Summary& s) {
  Reader r{j, path};
  s = Summary{};
  r("n", s.n);
  if (s.n == 0) return;  // an empty summary has nothing else
  Interval ci{};
  r("mean", s.mean), r("sd", s.stddev), r("min", s.min), r("max", s.max), r("ci95", ci), r("rmse", s.rmse_about_zero);
  s.ci95_low = ci[0];
  s.ci95_high = ci[1];
}

template <class T>
json write(const T& v) {
  if constexpr (std::is_same_v<T, Summary>) {
    return write_summary(v);
  } else if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) {
    return v;
  } else if constexpr (is_vector<T>::value || std::is_same_v<T, Interval>) {
    json a = json::array();
    for (const auto& x : v) a.push_back(write(x));
    return a;
  } else if constexpr (is_map<T>::value) {
    json o = json::object();
    for (const auto& [k, x] : v) o[k] = write(x);
    return o;
  } else {
    json o = json::object();
    Writer w{o};
    fields(const_cast<T&>(v), w);  // fields() only reads through a Writer
    return o;
  }
}

template <class T>
void read(const json& j, const std::string& path, T& v) {
  if constexpr (std::is_same_v<T, Summary>) {
    if (!j.is_object()) throw KeyError{path, "expected a summary object"};
    read_summary(j, path, v);
  } else if constexpr (std::is_same_v<T, bool>) {
    if (!j.is_boolean()) throw KeyError{path, "expected true or false"};
    v = j.get<bool>();
  } else if constexpr (std::is_integral_v<T>) {
    if (!j.is_number_integer()) throw KeyError{path, "expected an integer"};
    v = j.get<T>();
  } else if constexpr (std::is_floating_point_v<T>) {
    if (j.is_null()) return void(v = NAN);  // how the JSON writer spells a non-finite value
    if (!j.is_number()) throw KeyError{path, "expected a number"};
    v = j.get<T>();
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!j.is_string()) throw KeyError{path, "expected a string"};
    v = j.get<std::string>();
  } else if constexpr (std::is_same_v<T, Interval> || std::is_same_v<T, Point>) {
    if (!j.is_array() || j.size() != 2) throw KeyError{path, "expected a pair of numbers"};
    read(j[0], path + "[0]", v[0]);
    read(j[1], path + "[1]", v[1]);
  } else if constexpr (is_vector<T>::value) {
    if (!j.is_array()) throw KeyError{path, "expected a list"};
    v.assign(j.size(), {});
    for (size_t i = 0; i < j.size(); ++i) read(j[i], path + "[" + std::to_string(i) + "]", v[i]);
  } else if constexpr (is_map<T>::value) {
    if (!j.is_object()) throw KeyError{path, "expected an object"};
    v.clear();
    for (auto it = j.begin(); it != j.end(); ++it) read(it.value(), path + "." + it.key(), v[it.key()]);
  } else {
    if (!j.is_object()) throw KeyError{path, "expected an object"};
    Reader r{j, path};
    fields(v, r);
  }
}

}  // namespace

json results_to_json(const ExperimentResults& r) { return write(r); }

namespace {

template <class T>
T read_or_throw(const json& j, const std::string& source) {
  T r;
  try {
    read(j, "", r);
  } catch (const KeyError& e) {
    if (e.problem == "missing key") throw SimError(source + ": missing key '" + e.path + "'");
    throw SimError(source + ": '" + (e.path.empty() ? std::string("(the top)") : e.path) + "': " + e.problem);
  }
  return r;
}

}  // namespace

ExperimentResults results_from_json(const json& j, const std::string& source) {
  return read_or_throw<ExperimentResults>(j, source);
}

json run_stats_to_json(const RunStats& s) { return write(s); }

RunStats run_stats_from_json(const json& j, const std::string& source) { return read_or_throw<RunStats>(j, source); }

json read_json_file(const std::string& path, const std::string& what) {
  std::ifstream f(path);
  if (!f) throw SimError(path + ": cannot read");
  try {
    return json::parse(f);
  } catch (const json::exception& e) {
    throw SimError(path + ": not " + what + ": " + e.what());
  }
}

ExperimentResults load_results(const std::string& path) {
  return results_from_json(read_json_file(path, "a results.json"), path);
}

}  // namespace lmsim::experiment
