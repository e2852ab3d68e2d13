#include "sim/twin/report.h"

#include <sys/stat.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "sim/error.h"
#include "sim/world/track.h"

#ifndef LM_SOURCE_DIR
#error "LM_SOURCE_DIR must name the source tree (for sim/plot)"
#endif

namespace lmsim::twin {
namespace {

// Seconds in the i-th FSM state (contract/states.h order); 0 if never entered.
double state_time(const TwinResult& r, uint8_t i) {
  const auto it = r.state_time_s.find(lm::run_state(static_cast<lm::State>(i), true));
  return it == r.state_time_s.end() ? 0.0 : it->second;
}

}  // namespace

nlohmann::json twin_json(const TwinResult& r) {
  nlohmann::json states = nlohmann::json::object();
  for (uint8_t i = 0; i < lm::kStateCount; ++i) states[lm::state_text(static_cast<lm::State>(i))] = state_time(r, i);
  int met = 0, detected = 0, avoided = 0;
  nlohmann::json obstacles = nlohmann::json::array();
  for (const auto& o : r.obstacles) {
    met += o.met;
    detected += o.detected;
    avoided += o.avoided;
    obstacles.push_back({{"at_cm", o.at_cm}, {"met", o.met}, {"detected", o.detected}, {"avoided", o.avoided},
                         {"met_t_s", o.met_t_s}, {"detect_t_s", o.detect_t_s}, {"avoid_t_s", o.avoid_t_s},
                         {"passed_t_s", o.passed_t_s}});
  }
  nlohmann::json modes = nlohmann::json::object();
  for (int i = 0; i < kModes; ++i) modes[mode_name(static_cast<Mode>(i))] = r.modes.s[i];
  return {
      {"track", r.track},
      {"config", r.config},
      {"completed", r.completed},
      {"end_reason", r.end_reason},
      {"track_length_cm", r.track_length_cm},
      {"progress_cm", r.progress_cm},
      {"sim_time_s", r.sim_time_s},
      {"run_time_s", r.run_time_s},
      {"wall_time_s", r.wall_time_s},
      {"realtime_factor", r.realtime_factor},
      {"mean_speed_m_s", r.mean_speed_m_s},
      {"tracking_error_cm",
       {{"mean", r.tracking.mean}, {"std", r.tracking.stddev}, {"max", r.tracking.max},
        {"rmse", r.tracking.rmse_about_zero}, {"samples", r.tracking.n}, {"signed_mean", r.tracking_signed_mean_cm}}},
      {"state_time_s", states},
      {"obstacles", {{"met", met}, {"detected", detected}, {"avoided", avoided}, {"each", obstacles}}},
      {"line_lost_events", r.line_lost_events},
      {"collisions", r.collisions},
      {"resets", r.resets},
      {"mode_time_s", modes},
      {"avg_current_ma", r.avg_current_ma},
      {"battery_runtime_h", r.battery_runtime_h},
      {"laps", [&r] {
         nlohmann::json laps = nlohmann::json::array();
         for (const LapReport& l : r.laps) laps.push_back({{"time_s", l.time_s}, {"mean_cm", l.mean_cm}, {"max_cm", l.max_cm}});
         return laps;
       }()},
  };
}

void print_twin_table(std::ostream& out, const TwinResult& r) {
  char b[256];
  auto row = [&](const char* k, const std::string& v) {  // no buffer: an end reason may be long
    std::snprintf(b, sizeof b, "  %-34s ", k);
    out << b << v << '\n';
  };
  auto f = [&](const char* fmt, double x, double y = 0, double z = 0, double w = 0) {
    std::snprintf(b, sizeof b, fmt, x, y, z, w);
    return std::string(b);
  };
  int met = 0, detected = 0, avoided = 0;
  for (const auto& o : r.obstacles) {
    met += o.met;
    detected += o.detected;
    avoided += o.avoided;
  }
  out << "LineMaster digital twin: track '" << r.track << "', configuration '" << r.config << "'\n";
  row("result", (r.completed ? std::string("completed") : std::string("NOT completed")) + " (" + r.end_reason + ")");
  row("progress [cm]", f("%.0f of %.0f (%.0f %%)", r.progress_cm, r.track_length_cm,
                         100.0 * r.progress_cm / std::max(1.0, r.track_length_cm)));
  row("run time [s]", f("%.1f (mean speed %.2f m/s)", r.run_time_s, r.mean_speed_m_s));
  row("tracking error [cm] mean/std/max", f("%.2f / %.2f / %.2f", r.tracking.mean, r.tracking.stddev, r.tracking.max));
  row("tracking error RMSE [cm]", f("%.2f  (%.0f camera frames at 240 Hz)", r.tracking.rmse_about_zero,
                                    static_cast<double>(r.tracking.n)));
  std::string st;
  for (uint8_t i = 0; i < lm::kStateCount; ++i) {
    std::snprintf(b, sizeof b, "%s %.1f  ", lm::state_text(static_cast<lm::State>(i)), state_time(r, i));
    st += b;
  }
  row("time in state [s]", st);
  row("obstacles met/detected/avoided", f("%.0f / %.0f / %.0f", met, detected, avoided));
  row("line lost (entries into SEARCH)", std::to_string(r.line_lost_events));
  row("collisions", std::to_string(r.collisions));
  for (size_t i = 0; i < r.laps.size(); ++i) {
    std::snprintf(b, sizeof b, "lap %zu [s, cm mean/max]", i + 1);
    const std::string name = b;
    row(name.c_str(), f("%.2f  %.2f / %.2f", r.laps[i].time_s, r.laps[i].mean_cm, r.laps[i].max_cm));
  }
  // Not measured: the paper's current per mode (Table VIII) weighted by the time in each mode.
  row("average current, modelled [mA]",
      f("%.0f  -> %.1f h on 2200 mAh (paper's mA per mode x time in it)", r.avg_current_ma, r.battery_runtime_h));
  row("simulation", f("%.1f s simulated in %.2f s: %.1fx real time", r.sim_time_s, r.wall_time_s, r.realtime_factor));
}

std::string plot_python() {
  struct stat st;
  if (stat("/usr/bin/python3", &st) == 0) return "/usr/bin/python3";
  return "python3";
}

bool run_plot_script(const std::string& script, const std::string& args) {
  const std::string cmd = plot_python() + " '" + std::string(LM_SOURCE_DIR) + "/sim/plot/" + script + "' " + args;
  const int status = std::system(cmd.c_str());
  if (status != 0) {
    const int rc = status > 0 && WIFEXITED(status) ? WEXITSTATUS(status) : status;
    std::cerr << "lmsim: warning: pictures not drawn (" << cmd << " exited " << rc
              << "); python3-matplotlib is installed by toolchain/install-deps.sh\n";
    return false;
  }
  return true;
}

bool write_twin_outputs(const std::string& dir, const TwinResult& r, const std::string& track_name) {
  if (mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) throw SimError(dir + ": cannot create the output directory");
  auto open = [&](const std::string& name) {
    std::ofstream f(dir + "/" + name);
    if (!f) throw SimError(dir + "/" + name + ": cannot write");
    return f;
  };
  {
    std::ofstream f = open("summary.json");
    f << twin_json(r).dump(2) << "\n";
  }
  {
    std::ofstream f = open("telemetry.log");
    for (const auto& l : r.serial) f << l.text << "\n";
  }
  {
    std::ofstream f = open("path.csv");
    f << "t_s,x_cm,y_cm,heading_rad,s_cm,lateral_cm,state\n";
    char b[160];
    for (const auto& s : r.samples) {
      std::snprintf(b, sizeof b, "%.4f,%.2f,%.2f,%.4f,%.2f,%.3f,", s.t_s, s.x_cm, s.y_cm, s.heading_rad, s.s_cm,
                    s.lateral_cm);
      f << b << lm::run_state_text(s.state) << "\n";
    }
  }
  const world::Track track = world::Track::load(track_name);
  {
    std::ofstream f = open("track_line.csv");
    f << "x_cm,y_cm\n";
    for (const auto& p : track.polyline(1.0)) f << p.x_cm << "," << p.y_cm << "\n";
  }
  {
    std::ofstream f = open("obstacles.csv");
    f << "x0,y0,x1,y1,x2,y2,x3,y3\n";
    for (const auto& o : track.obstacles()) {
      for (int i = 0; i < 4; ++i) f << (i ? "," : "") << o.corners[i].x_cm << "," << o.corners[i].y_cm;
      f << "\n";
    }
  }
  return run_plot_script("plot_run.py", "'" + dir + "'");
}

}  // namespace lmsim::twin
