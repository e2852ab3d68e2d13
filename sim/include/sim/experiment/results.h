// What an experiment session found, section by section, as typed structs: the
// analysis (analysis.h) fills them, the report writers (report_md.h,
// report_text.h) read them, and results_json.h alone turns them into
// results.json and back. Member names are the JSON keys.
//
// A section that did not run is explicit: an empty map (no configuration ran
// that experiment), an empty list (no ablations), std::nullopt (no tuning
// run, no Welch test with fewer than two trials a side).
//
//   ExperimentResults r = analyze_results(plan, trials, protocol);
//   if (const auto it = r.tracking.find("tuned"); it != r.tracking.end())
//     use(it->second.pid.error_cm.mean, it->second.pid.completed);
//   r.meta.firmware.at("tuned").at("obstacle_mm");   // "300": what the ELF printed
//   ExperimentResults again = load_results("docs/results/results.json");
#pragma once
#include <stdint.h>

#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/experiment/runner.h"
#include "sim/stats.h"

namespace lmsim::experiment {

// {n, mean, sd, min, max, ci95: [lo, hi], rmse} in JSON; only {n: 0} when empty.
using Summary = stats::Summary;
using Interval = std::array<double, 2>;

struct Welch {
  double t = 0, df = 0, p_one_tailed = 0, p_two_tailed = 0;
};

// Everything Tables IV and V say about one group of course runs.
struct CourseGroup {
  int trials = 0, ran = 0, completed = 0;
  double completion = 0;          // completed / ran
  Summary error_cm;               // over the trials' mean |lateral error|
  double rmse_pooled_cm = 0;      // over every frame of every trial
  double worst_frame_cm = 0;
  double progress_m_mean = 0;
  double follow_fraction = 0;     // time in FOLLOW/DETECT over run time
  double line_lost_per_run = 0;
  Summary error_completed_cm;     // the completed trials only
  std::map<std::string, int> failure_places;  // "R15 right 135 deg at s = 13.2 m" -> trials that ended there
};

// Trial 0's lateral error over the Fig.'s window.
struct ErrorTrace {
  std::vector<double> t_s, lateral_cm;
  std::vector<std::string> state;
};

struct FigureRuns {
  Summary rmse_cm;
  int completed = 0;
  std::optional<ErrorTrace> trace;       // absent when trial 0 could not run
  std::optional<double> trace_rmse_cm;
};

struct Figure {
  FigureRuns pid, onoff;
};

// Table IV for one configuration.
struct Tracking {
  CourseGroup pid, onoff;
  std::optional<Welch> welch;             // both sides need two trials
  std::optional<double> cohens_d;
  std::optional<double> improvement_mean_pct, improvement_sd_pct;
  std::optional<Figure> figure;
};

// Table V, one base PWM.
struct SpeedRow : CourseGroup {
  int pwm = 0;
  Summary course_speed_m_s, straight_speed_m_s;
};

// Table VI, one distance on the stand.
struct BenchRow {
  double distance_cm = 0;
  int encounters = 0;
  double pings = 0;
  double detection_pct = 0;               // pings that ranged the box correctly
  Summary detection_per_encounter_pct;
  double debounced_pct = 0, near_pct = 0, recognized_pct = 0, braked_pct = 0;
  Summary reaction_ms, truth_cm;
  double threshold_cm = 0;                // the firmware's obstacle_mm, as it printed it
};

struct FalsePositives {
  int runs = 0;
  double pings = 0, near_pings = 0, false_positive_pct = 0;
  int false_detect_entries = 0, false_avoid_entries = 0;
  double km = 0, hours = 0;
};

struct Obstacle {
  std::vector<BenchRow> rows;
  FalsePositives false_positives;
};

// One row of Table VII: the interval's summary and its success rate.
struct FsmTiming {
  Summary s;
  double success_pct = 0;
};

struct Fsm {
  int encounters = 0, reached = 0;
  FsmTiming detect_to_avoid, detect_to_brake, avoid_completion, reacquisition;
  Summary threshold_to_brake_ms, stop_gap_cm;
  double encounters_completed_pct = 0, encounters_with_contact_pct = 0, encounters_looped_pct = 0;
  int line_losses = 0, lost = 0;
  FsmTiming recovery;
};

struct PowerMode {
  std::string mode;
  double current_ma = 0, duty_pct = 0, weighted_ma = 0, time_s = 0;
};

// Table VIII for one configuration.
struct Power {
  int runs = 0;
  std::vector<PowerMode> modes;           // in twin::Mode order
  double weighted_ma = 0, runtime_h = 0, total_s = 0;
};

// One ablation group by its protocol; only that protocol's figures are in the JSON.
struct AblationResult {
  std::string protocol;                   // "tracking", "encounter", "lineloss-unrecoverable"
  int trials = 0, completed = 0;
  double error_mean_cm = 0, progress_m_mean = 0, line_lost_per_run = 0;  // tracking
  int avoided = 0, contact = 0;                                           // encounter
  double stop_gap_cm_mean = -1;                                           //   -1: never braked
  int gave_up = 0;                                                        // lineloss
  double search_s_mean = 0, search_mah_mean = 0;
};

struct AblationRow {
  std::string config, protocol, changes;  // changes: quoted from the firmware's parameter dumps
  AblationResult result, baseline;
};

// Robustness (robustness.h): robots on one track at one base PWM.
struct RobustnessCell {
  std::string track;              // "paper" (with its box) or "curves15"
  int pwm = 0;
  int trials = 0, ran = 0, completed = 0;
  int met_box = 0, passed_box = 0;  // came to the box; got past it without touching it
  Summary error_cm;               // per-trial mean |lateral error|
  Summary lap_s;                  // the completed trials' time from go to the end
  double progress_m_mean = 0;
  std::map<std::string, int> end_reasons;  // "timeout", "stuck", "gave up", ... -> trials (completed left out)
};

// One robot of the sweep: an envelope parameter at one value, the rest nominal.
struct RobustnessRobot {
  std::string param;
  double value = 0;
  std::vector<RobustnessCell> cells;  // track-major, then base PWM
};

struct Robustness {
  std::vector<int> pwms;
  std::vector<std::string> tracks;
  int nominal_n = 0, sweep_n = 0, joint_n = 0;
  std::vector<RobustnessCell> nominal, joint;  // track-major, then base PWM
  std::vector<RobustnessRobot> sweep;
};

using Point = std::array<double, 2>;  // x_cm, y_cm

struct TrackGeometry {
  std::string name;
  std::vector<Point> line;
  std::vector<std::vector<Point>> obstacles;  // each box's corners
};

// One traced run for the path pictures.
struct Picture {
  std::vector<double> t_s, x_cm, y_cm;
  std::vector<std::string> state;
  bool completed = false;
  std::string end_reason;
  int collisions = 0;
  ParamDump params;
  TrackGeometry track;
};

// One Kp of the Ziegler-Nichols sweep (tune.h).
struct TunePoint {
  double kp = 0;
  int seeds = 0, on_line = 0;  // robots that stayed on the line to the end
  std::string verdict;         // "sustained", "decaying", ..., or "lost the line"
  double period_s = 0, amplitude_cm = 0, error_mean_cm = 0;  // means over the robots on the line
};

struct TunedGains {
  std::string name;
  double kp = 0, ki = 0, kd = 0;
  std::string source;
  std::optional<CourseGroup> course;      // the gains on the course, when verified
};

struct TunePaper {
  double ku = 0, tu_s = 0;
};

struct Tune {
  std::string config;
  int base_pwm = 0;
  double straight_cm = 0;
  int seeds = 0;
  double skip_s = 0;
  std::vector<TunePoint> points;
  bool found = false;
  double ku_first = 0, tu_first_s = 0;
  bool edge_found = false;
  double ku_edge = 0, tu_edge_s = 0;
  std::string edge_reason;
  TunePaper paper;
  std::vector<TunedGains> gains;
};

struct TTest {
  double t = 0, df = 0, p_one_tailed = 0;
};

struct FsmCiCheck {
  std::string metric;
  Interval printed{}, implied{};
};

// What the paper's own published numbers imply.
struct PaperChecks {
  Interval pid_ci_implied{}, pid_ci_printed{}, onoff_ci_implied{}, onoff_ci_printed{};
  TTest welch, pooled;
  double cohens_d_implied = 0, cohens_d_printed = 0;
  double improvement_mean_pct_implied = 0, improvement_sd_pct_implied = 0;
  std::vector<FsmCiCheck> fsm_ci;
  double power_weighted_ma_implied = 0, power_duty_sum_pct = 0;
  double power_runtime_h_at_printed_ma = 0, power_runtime_h_at_implied_ma = 0;
  double detection_mean_of_rows_pct = 0;
};

// The run itself.
struct Meta {
  std::string experiment;
  bool quick = false;
  std::string command;
  uint32_t base_seed = 1;
  std::string seeds;
  int jobs = 1;
  std::string elf, elf_fingerprint;
  std::vector<std::string> configs;
  std::string robot = "nominal";            // the robot file's name (--robot)
  double wall_time_s = 0, cpu_time_s = 0;
  std::optional<double> load_average_1min;  // absent where the system does not say
  RunStats run;
  std::optional<RunStats> tune_run;
  std::map<std::string, ParamDump> firmware;  // configuration -> what the ELF printed under it
};

struct ExperimentResults {
  Meta meta;
  std::map<std::string, Tracking> tracking;  // configuration -> Table IV and the Fig.
  std::map<std::string, std::vector<SpeedRow>> speed;
  std::map<std::string, Obstacle> obstacle;
  std::map<std::string, Fsm> fsm;
  std::map<std::string, Power> power;
  std::map<std::string, Picture> pictures;   // "<config>/<variant>"
  std::vector<AblationRow> ablation;
  std::optional<Tune> tune;
  std::map<std::string, Robustness> robustness;  // configuration -> robots across the envelope
  PaperChecks paper_checks;
};

// The one place that knows results.json's layout (results.cpp). Reading needs
// every key a struct has (except the std::optional ones): a missing or renamed
// key throws SimError "<source>: missing key 'tracking.tuned.pid.error_cm'".
nlohmann::json results_to_json(const ExperimentResults& r);
ExperimentResults results_from_json(const nlohmann::json& j, const std::string& source);
ExperimentResults load_results(const std::string& path);  // also throws for an unreadable file or bad JSON
// A JSON file; throws SimError "<path>: cannot read" or "<path>: not <what>: <why>".
nlohmann::json read_json_file(const std::string& path, const std::string& what);
// The same for one run's statistics (meta.run), as shard parts keep them.
nlohmann::json run_stats_to_json(const RunStats& s);
RunStats run_stats_from_json(const nlohmann::json& j, const std::string& source);

}  // namespace lmsim::experiment
