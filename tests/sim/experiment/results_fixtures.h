// Hand-made pieces of the results shared by the report tests: a summary as
// stats.cpp makes it, the firmware's parameter dumps of both presets, and a
// tuning run (lmsim tune) with or without a sustained oscillation.
#pragma once
#include "sim/experiment/results.h"

namespace lmsim::experiment::test {

inline Summary summary(int n, double mean, double sd, double lo, double hi, double ci_lo, double ci_hi) {
  Summary s;
  s.n = static_cast<size_t>(n);
  s.mean = mean;
  s.stddev = sd;
  s.min = lo;
  s.max = hi;
  s.ci95_low = ci_lo;
  s.ci95_high = ci_hi;
  s.rmse_about_zero = mean;
  return s;
}

// What linemaster.elf prints under `defaults paper` (calibration included).
inline ParamDump paper_dump() {
  return {{"aside_mm", "100"}, {"avoid_pwm", "100"}, {"base_pwm", "150"}, {"black_l", "752"},
          {"black_r", "767"}, {"cal_fast_pwm", "140"}, {"cal_pwm", "70"}, {"cond_int", "0"},
          {"confirm", "2"}, {"controller", "pid"}, {"detect", "3"}, {"forgive", "0"},
          {"gain_ref", "0"}, {"i_limit", "50.000"}, {"kd", "0.180"}, {"ki", "22.000"},
          {"kp", "4.800"}, {"line_mode", "binary"}, {"lost", "10"}, {"obstacle_mm", "200"},
          {"onoff_pwm", "60"}, {"pass_mm", "0"}, {"ping_ms", "50"}, {"recover_dir", "right"},
          {"recover_ms", "5000"}, {"recover_pwm", "100"}, {"return_deg", "0"}, {"reverse_mm", "124"},
          {"robot_measured", "0"}, {"samples", "1"}, {"search_dir", "last"}, {"search_ms", "0"},
          {"search_pwm", "100"}, {"spin_fast_ms", "1195"}, {"spin_ms", "2781"}, {"spiral0_mm", "50"},
          {"spiral_mm", "300"}, {"steer", "0"}, {"stop_ms", "1000"}, {"temp_c", "20.0"},
          {"tick_ms", "50"}, {"track_mm", "140"}, {"tries", "0"}, {"trim", "0"},
          {"turn_deg", "90"}, {"turn_pwm", "54"}, {"turn_slow", "0"}, {"watch", "0"},
          {"white_l", "83"}, {"white_r", "87"}, {"window", "0"}};
}

// ... and as shipped (no command).
inline ParamDump tuned_dump() {
  ParamDump d = paper_dump();
  for (const auto& [k, v] : ParamDump{{"aside_mm", "220"}, {"cond_int", "1"}, {"confirm", "1"}, {"detect", "1"},
                                      {"gain_ref", "150"}, {"kd", "10.000"}, {"ki", "10.000"}, {"kp", "100.000"},
                                      {"line_mode", "weighted"}, {"lost", "25"}, {"obstacle_mm", "250"}, {"pass_mm", "450"},
                                      {"ping_ms", "30"}, {"return_deg", "90"}, {"reverse_mm", "80"}, {"samples", "5"},
                                      {"search_ms", "20000"}, {"spiral0_mm", "700"}, {"spiral_mm", "1200"}, {"steer", "1"},
                                      {"stop_ms", "300"}, {"tick_ms", "20"}, {"tries", "2"}, {"turn_slow", "60"},
                                      {"watch", "1"}, {"window", "3"}})
    d[k] = v;
  return d;
}

inline CourseGroup course(int trials, int completed, const Summary& error_cm) {
  CourseGroup g;
  g.trials = trials;
  g.ran = trials;
  g.completed = completed;
  g.completion = trials ? static_cast<double>(completed) / trials : 0;
  g.error_cm = error_cm;
  return g;
}

// One ablation group's figures: (a, b, x, y) are (completed, -, error, progress) for
// "tracking", (avoided, contact, stop gap, -) for "encounter", else (gave up, -, search s, search mAh).
inline AblationResult ablation_result(const std::string& protocol, int trials, int a, int b, double x, double y) {
  AblationResult r;
  r.protocol = protocol;
  r.trials = trials;
  if (protocol == "tracking") {
    r.completed = a;
    r.error_mean_cm = x;
    r.progress_m_mean = y;
  } else if (protocol == "encounter") {
    r.avoided = a;
    r.contact = b;
    r.stop_gap_cm_mean = x;
  } else {
    r.gave_up = a;
    r.search_s_mean = x;
    r.search_mah_mean = y;
  }
  return r;
}

inline Tune tune_results(bool found) {
  Tune t;
  t.config = "tuned";
  t.base_pwm = 150;
  t.straight_cm = 1000;
  t.seeds = 3;
  t.skip_s = 4;
  t.points = {TunePoint{4.8, 3, 0, "lost the line", 0, 0, 0}, TunePoint{19.03, 3, 3, "sustained", 1.789, 1.804, 1.181}};
  t.found = found;
  t.ku_first = 19.03;
  t.tu_first_s = 1.789;
  t.edge_found = true;
  t.ku_edge = 215.27;
  t.tu_edge_s = 0.5712;
  t.edge_reason = "at Kp 256.0: lost the line";
  t.paper = TunePaper{8.5, 0.4};
  t.gains = {TunedGains{"zn-first", 11.418, 12.74, 2.5489, "ZN first", course(10, 0, summary(10, 2.186, 0.3, 1.8, 2.6, 2.0, 2.4))},
             TunedGains{"zn-edge", 129.16, 453.3, 9.2041, "ZN edge", std::nullopt},
             TunedGains{"shipped", 100, 10, 10, "shipped", std::nullopt}};
  return t;
}

}  // namespace lmsim::experiment::test
