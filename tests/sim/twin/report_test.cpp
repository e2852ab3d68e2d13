// sim/src/twin/report.cpp on a hand-made TwinResult: the JSON object, the
// summary table and the files of `lmsim run --out DIR` (no firmware runs).
#include "sim/twin/report.h"

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/error.h"

namespace {

using lmsim::twin::Mode;
using lmsim::twin::TwinResult;

TwinResult sample_result() {
  TwinResult r;
  r.track = "paper";
  r.config = "tuned";
  r.end_reason = "timeout";
  r.completed = false;
  r.track_length_cm = 1810.4;
  r.progress_cm = 905.2;
  r.sim_time_s = 45.06;
  r.wall_time_s = 3.213;
  r.realtime_factor = 14.02;
  r.run_time_s = 42.34;
  r.mean_speed_m_s = 0.3812;
  r.tracking.n = 10140;
  r.tracking.mean = 0.456;
  r.tracking.stddev = 0.3;
  r.tracking.max = 2.347;
  r.tracking.rmse_about_zero = 0.553;
  r.tracking_signed_mean_cm = -0.125;
  r.state_time_s = {{lm::RunState::Follow, 38.04},
                    {lm::RunState::Avoid, 2.26},
                    {lm::RunState::Recover, 1.96},
                    {lm::RunState::Idle, 3.0}};
  lmsim::twin::ObstacleReport a;
  a.at_cm = 700;
  a.met = a.detected = true;
  a.met_t_s = 20.5;
  a.detect_t_s = 20.75;
  lmsim::twin::ObstacleReport b;
  b.at_cm = 1500;
  b.met = b.detected = b.avoided = true;
  lmsim::twin::ObstacleReport c;
  c.at_cm = 1700;
  c.met = true;
  r.obstacles = {a, b, c};  // met 3, detected 2, avoided 1
  r.line_lost_events = 2;
  r.collisions = 1;
  r.resets = 3;
  r.modes.add(Mode::Straight, 1);
  r.modes.add(Mode::Curve, 2);
  r.modes.add(Mode::Avoid, 3);
  r.modes.add(Mode::Search, 4);
  r.modes.add(Mode::Idle, 5);
  r.avg_current_ma = 412.4;
  r.battery_runtime_h = 5.334;
  return r;
}

// One table row as print_twin_table lays it out: key in 34 columns.
std::string row(const std::string& key, const std::string& value) {
  return "  " + key + std::string(34 - key.size(), ' ') + " " + value + "\n";
}

std::string table_of(const TwinResult& r) {
  std::ostringstream out;
  lmsim::twin::print_twin_table(out, r);
  return out.str();
}

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream f(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(f, l);) out.push_back(l);
  return out;
}

TEST(TwinReport, JsonCopiesTheRunsScalars) {
  const nlohmann::json j = lmsim::twin::twin_json(sample_result());
  EXPECT_EQ(j["track"], "paper");
  EXPECT_EQ(j["config"], "tuned");
  EXPECT_EQ(j["completed"], false);
  EXPECT_EQ(j["end_reason"], "timeout");
  EXPECT_EQ(j["track_length_cm"], 1810.4);
  EXPECT_EQ(j["progress_cm"], 905.2);
  EXPECT_EQ(j["sim_time_s"], 45.06);
  EXPECT_EQ(j["run_time_s"], 42.34);
  EXPECT_EQ(j["wall_time_s"], 3.213);
  EXPECT_EQ(j["realtime_factor"], 14.02);
  EXPECT_EQ(j["mean_speed_m_s"], 0.3812);
  EXPECT_EQ(j["line_lost_events"], 2);
  EXPECT_EQ(j["collisions"], 1);
  EXPECT_EQ(j["resets"], 3);
  EXPECT_EQ(j["avg_current_ma"], 412.4);
  EXPECT_EQ(j["battery_runtime_h"], 5.334);
}

TEST(TwinReport, JsonTrackingErrorNamesEachStatistic) {
  const nlohmann::json e = lmsim::twin::twin_json(sample_result())["tracking_error_cm"];
  const nlohmann::json want = {{"mean", 0.456}, {"std", 0.3},      {"max", 2.347},
                               {"rmse", 0.553}, {"samples", 10140}, {"signed_mean", -0.125}};
  EXPECT_EQ(e, want);
}

// Always the firmware's five states, 0 for one never entered; others left out.
TEST(TwinReport, JsonStateTimesListTheFiveStates) {
  const nlohmann::json s = lmsim::twin::twin_json(sample_result())["state_time_s"];
  const nlohmann::json want = {{"FOLLOW", 38.04}, {"DETECT", 0.0}, {"AVOID", 2.26}, {"RECOVER", 1.96}, {"SEARCH", 0.0}};
  EXPECT_EQ(s, want);
}

TEST(TwinReport, JsonObstacleCountsSumTheFlags) {
  const nlohmann::json o = lmsim::twin::twin_json(sample_result())["obstacles"];
  EXPECT_EQ(o["met"], 3);
  EXPECT_EQ(o["detected"], 2);
  EXPECT_EQ(o["avoided"], 1);
  ASSERT_EQ(o["each"].size(), 3u);
  const nlohmann::json first = {{"at_cm", 700.0},   {"met", true},        {"detected", true},  {"avoided", false},
                                {"met_t_s", 20.5},  {"detect_t_s", 20.75}, {"avoid_t_s", -1.0}, {"passed_t_s", -1.0}};
  EXPECT_EQ(o["each"][0], first);
  EXPECT_EQ(o["each"][1]["at_cm"], 1500.0);
  EXPECT_EQ(o["each"][1]["avoided"], true);
  EXPECT_EQ(o["each"][2]["at_cm"], 1700.0);
  EXPECT_EQ(o["each"][2]["detected"], false);
}

TEST(TwinReport, JsonModeTimesByName) {
  const nlohmann::json m = lmsim::twin::twin_json(sample_result())["mode_time_s"];
  const nlohmann::json want = {{"following (straight)", 1.0}, {"following (curves)", 2.0}, {"obstacle avoidance", 3.0},
                               {"search/rotation", 4.0},      {"idle", 5.0}};
  EXPECT_EQ(m, want);
}

TEST(TwinReport, TableWordsAndRoundsEveryRow) {
  const std::string want =
      "LineMaster digital twin: track 'paper', configuration 'tuned'\n" +
      row("result", "NOT completed (timeout)") +
      row("progress [cm]", "905 of 1810 (50 %)") +
      row("run time [s]", "42.3 (mean speed 0.38 m/s)") +
      row("tracking error [cm] mean/std/max", "0.46 / 0.30 / 2.35") +
      row("tracking error RMSE [cm]", "0.55  (10140 camera frames at 240 Hz)") +
      row("time in state [s]", "FOLLOW 38.0  DETECT 0.0  AVOID 2.3  RECOVER 2.0  SEARCH 0.0  ") +
      row("obstacles met/detected/avoided", "3 / 2 / 1") +
      row("line lost (entries into SEARCH)", "2") +
      row("collisions", "1") +
      row("average current, modelled [mA]", "412  -> 5.3 h on 2200 mAh (paper's mA per mode x time in it)") +
      row("simulation", "45.1 s simulated in 3.21 s: 14.0x real time");
  EXPECT_EQ(table_of(sample_result()), want);
}

// A completed run says so; a zero-length track does not divide by zero.
TEST(TwinReport, TableCompletedAndZeroLengthTrack) {
  TwinResult r;
  r.completed = true;
  r.end_reason = "completed";
  r.progress_cm = 3;
  const std::string t = table_of(r);
  EXPECT_NE(t.find(row("result", "completed (completed)")), std::string::npos) << t;
  EXPECT_NE(t.find(row("progress [cm]", "3 of 0 (300 %)")), std::string::npos) << t;
}

// A long end reason is written whole and the next row starts on its own line.
TEST(TwinReport, TableKeepsALongEndReasonWhole) {
  TwinResult r = sample_result();
  r.end_reason = std::string(300, 'x');
  const std::string t = table_of(r);
  EXPECT_NE(t.find(row("result", "NOT completed (" + r.end_reason + ")")), std::string::npos) << t;
  EXPECT_NE(t.find("\n" + row("progress [cm]", "905 of 1810 (50 %)")), std::string::npos) << t;
}

class TwinReportFiles : public ::testing::Test {
 protected:
  TwinReportFiles() : dir(testing::TempDir() + "/twin_report_test_" + std::to_string(getpid())) {}
  ~TwinReportFiles() override { std::filesystem::remove_all(dir); }
  std::string dir;
};

TEST_F(TwinReportFiles, WritesSummaryTelemetryAndPath) {
  TwinResult r = sample_result();
  r.serial = {{0.1, "# LineMaster"}, {0.2, "T,1,2,3"}};
  r.samples = {{0.5, 10.123, -2.5, 0.12346, 10.5, -0.25, lm::RunState::Follow},
               {0.75, 20, 0, -1, 20, 1.5, lm::RunState::Avoid}};
  lmsim::twin::write_twin_outputs(dir, r, "obstacle");  // false when matplotlib is missing: not ours to test

  std::ifstream summary(dir + "/summary.json");
  EXPECT_EQ(nlohmann::json::parse(summary), lmsim::twin::twin_json(r));
  EXPECT_EQ(lines_of(dir + "/telemetry.log"), (std::vector<std::string>{"# LineMaster", "T,1,2,3"}));
  const std::vector<std::string> want_path = {"t_s,x_cm,y_cm,heading_rad,s_cm,lateral_cm,state",
                                              "0.5000,10.12,-2.50,0.1235,10.50,-0.250,FOLLOW",
                                              "0.7500,20.00,0.00,-1.0000,20.00,1.500,AVOID"};
  EXPECT_EQ(lines_of(dir + "/path.csv"), want_path);
}

// The geometry comes from the named track: the built-in 4 m straight with its
// 10 x 10 cm box at 2 m.
TEST_F(TwinReportFiles, WritesTheTracksLineAndObstacles) {
  lmsim::twin::write_twin_outputs(dir, sample_result(), "obstacle");
  const std::vector<std::string> line = lines_of(dir + "/track_line.csv");
  ASSERT_EQ(line.size(), 1u + 401u);  // header, then every cm from 0 to 400
  EXPECT_EQ(line[0], "x_cm,y_cm");
  EXPECT_EQ(line[1], "0,0");
  EXPECT_EQ(line[201], "200,0");
  EXPECT_EQ(line.back(), "400,0");
  const std::vector<std::string> boxes = {"x0,y0,x1,y1,x2,y2,x3,y3", "195,-5,205,-5,205,5,195,5"};
  EXPECT_EQ(lines_of(dir + "/obstacles.csv"), boxes);
}

TEST_F(TwinReportFiles, UncreatableDirectoryThrows) {
  std::ofstream(dir) << "a file, not a directory";
  const std::string sub = dir + "/out";
  try {
    lmsim::twin::write_twin_outputs(sub, sample_result(), "obstacle");
    FAIL() << "accepted";
  } catch (const lmsim::SimError& e) {
    EXPECT_EQ(std::string(e.what()), sub + ": cannot create the output directory");
  }
}

TEST_F(TwinReportFiles, UnknownTrackThrows) {
  try {
    lmsim::twin::write_twin_outputs(dir, sample_result(), "no_such_track");
    FAIL() << "accepted";
  } catch (const lmsim::SimError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_track"), std::string::npos) << e.what();
  }
}

// The warning gives python's exit code (2: no such script), not system()'s raw status (512).
TEST(TwinReportPlot, MissingScriptFailsWithPythonsExitCode) {
  testing::internal::CaptureStderr();
  EXPECT_FALSE(lmsim::twin::run_plot_script("no_such_script.py", ""));
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find(" exited 2)"), std::string::npos) << err;
}

TEST(TwinReportPlot, PrefersDebiansPython) {
  struct stat st;
  EXPECT_EQ(lmsim::twin::plot_python(), stat("/usr/bin/python3", &st) == 0 ? "/usr/bin/python3" : "python3");
}

}  // namespace
