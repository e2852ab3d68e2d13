#include "sim/experiment/results.h"

#include <gtest/gtest.h>

#include <fstream>

#include "sim/error.h"
#include "sim/experiment/analysis.h"
#include "results_fixtures.h"
#include "trial_fixtures.h"

namespace {

using lmsim::SimError;
using nlohmann::json;
using namespace lmsim::experiment;

// A results object with every kind of section, as a full run leaves it.
ExperimentResults full() {
  using lmsim::experiment::test::course_trials;
  ExperimentResults r;
  r.meta.experiment = "all";
  r.meta.command = "lmsim experiment all --quick";
  r.meta.configs = {"paper", "tuned"};
  r.meta.run.trials_run = 12;
  r.meta.run.failures = {"a reason"};
  r.meta.load_average_1min = 1.5;
  r.meta.firmware = {{"paper", test::paper_dump()}, {"tuned", test::tuned_dump()}};
  Tracking& t = r.tracking["tuned"] = analyze_tracking(course_trials({1, 2, 3}), course_trials({2, 3, 4}, false));
  t.figure = analyze_figure(course_trials({0.5}), {});
  r.speed["tuned"] = {analyze_speed(100, course_trials({0.5, 0.6}))};
  r.obstacle["tuned"].rows = {analyze_bench(10, {})};
  r.fsm["tuned"] = analyze_fsm(test::two_encounters(), {});
  TrialRecord power;
  power.mode_s = {60, 25, 8, 5, 2};
  r.power["paper"] = analyze_power({power});
  r.pictures["tuned/paper-track"].params = {{"kp", "100.000"}};
  r.pictures["tuned/paper-track"].track.line = {{0, 0}, {2, 0.5}};
  r.ablation = {{"tuned-obstacle-200", "encounter", "obstacle threshold 20 cm (paper) instead of 25 cm",
                 analyze_ablation("encounter", test::two_encounters()), analyze_ablation("encounter", {})}};
  r.tune = test::tune_results(true);
  r.paper_checks = paper_consistency();
  return r;
}

TEST(Results, RoundTripKeepsEverySection) {
  const ExperimentResults r = full();
  const json j = results_to_json(r);
  const ExperimentResults back = results_from_json(j, "results.json");
  EXPECT_EQ(results_to_json(back), j);
  EXPECT_EQ(back.meta.firmware.at("tuned").at("obstacle_mm"), "250");
  EXPECT_EQ(back.tracking.at("tuned").pid.error_cm.n, 3u);
  EXPECT_DOUBLE_EQ(back.tracking.at("tuned").welch->t, r.tracking.at("tuned").welch->t);
  EXPECT_EQ(back.ablation.at(0).result.avoided, 1);
  EXPECT_EQ(back.tune->gains.at(0).course->trials, 10);
  EXPECT_FALSE(back.tune->gains.at(1).course);
  EXPECT_EQ(back.pictures.at("tuned/paper-track").track.line.at(1)[1], 0.5);
}

// results.json keeps the layout the plot script and older reports read.
TEST(Results, TheOnDiskLayout) {
  const json j = results_to_json(full());
  const json& e = j["tracking"]["tuned"]["pid"]["error_cm"];
  EXPECT_EQ(e["n"], 3);
  EXPECT_EQ(e["sd"], 1.0);
  EXPECT_EQ(e["ci95"].size(), 2u);
  EXPECT_EQ(j["tracking"]["tuned"]["figure"]["onoff"]["rmse_cm"], json({{"n", 0}}));  // empty: n alone
  EXPECT_FALSE(j["tracking"]["tuned"]["figure"]["onoff"].contains("trace"));     // absent stays absent
  EXPECT_TRUE(j["tracking"]["tuned"]["figure"]["pid"]["trace"].contains("lateral_cm"));
  EXPECT_EQ(j["speed"]["tuned"][0]["pwm"], 100);
  // an ablation has only its protocol's figures
  EXPECT_TRUE(j["ablation"][0]["result"].contains("stop_gap_cm_mean"));
  EXPECT_FALSE(j["ablation"][0]["result"].contains("error_mean_cm"));
  EXPECT_EQ(j["meta"]["firmware"]["paper"]["obstacle_mm"], "200");
  EXPECT_EQ(j["paper_checks"]["pooled"]["df"], 98.0);
}

void expect_error(const json& j, const std::string& part) {
  try {
    results_from_json(j, "docs/results/results.json");
    ADD_FAILURE() << "accepted; expected: " << part;
  } catch (const SimError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("docs/results/results.json: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

// A missing or renamed key is an error naming the file and the key, never a "-" in the report.
TEST(Results, AMissingOrRenamedKeyNamesTheKeyAndTheFile) {
  const json good = results_to_json(full());
  struct Case {
    std::vector<std::string> path;  // the key to rename
    const char* message;
  };
  const Case cases[] = {
      {{"meta", "firmware"}, "missing key 'meta.firmware'"},
      {{"tracking", "tuned", "pid", "completed"}, "missing key 'tracking.tuned.pid.completed'"},
      {{"tracking", "tuned", "pid", "error_cm", "mean"}, "missing key 'tracking.tuned.pid.error_cm.mean'"},
      {{"speed"}, "missing key 'speed'"},
      {{"obstacle", "tuned", "false_positives"}, "missing key 'obstacle.tuned.false_positives'"},
      {{"fsm", "tuned", "recovery", "success_pct"}, "missing key 'fsm.tuned.recovery.success_pct'"},
      {{"tune", "gains"}, "missing key 'tune.gains'"},
      {{"paper_checks", "welch", "df"}, "missing key 'paper_checks.welch.df'"},
  };
  for (const Case& c : cases) {
    json j = good;
    json* parent = &j;
    for (size_t i = 0; i + 1 < c.path.size(); ++i) parent = &(*parent)[c.path[i]];
    const std::string key = c.path.back();
    (*parent)[key + "_renamed"] = (*parent)[key];
    parent->erase(key);
    expect_error(j, c.message);
  }
  json j = good;
  j["speed"]["tuned"][0].erase("pwm");
  expect_error(j, "missing key 'speed.tuned[0].pwm'");
  j = good;
  j["ablation"][0]["result"].erase("avoided");  // an encounter ablation needs its counts
  expect_error(j, "missing key 'ablation[0].result.avoided'");
}

TEST(Results, AWrongTypeNamesTheKey) {
  json j = results_to_json(full());
  j["meta"]["jobs"] = "two";
  expect_error(j, "'meta.jobs': expected an integer");
  j = results_to_json(full());
  j["tracking"]["tuned"]["pid"]["error_cm"]["ci95"] = {1.0};
  expect_error(j, "'tracking.tuned.pid.error_cm.ci95': expected a pair of numbers");
  expect_error(json::array(), "expected an object");
}

// `lmsim experiment speed --out d` or `--config paper`: what did not run is explicit.
TEST(Results, AbsentSectionsStayAbsent) {
  ExperimentResults r;
  r.meta.firmware["tuned"] = test::tuned_dump();
  r.speed["paper"] = {analyze_speed(150, {})};
  const json j = results_to_json(r);
  EXPECT_EQ(j["tracking"], json::object());
  EXPECT_EQ(j["ablation"], json::array());
  EXPECT_FALSE(j.contains("tune"));
  EXPECT_FALSE(j["meta"].contains("tune_run"));
  EXPECT_FALSE(j["meta"].contains("load_average_1min"));
  const ExperimentResults back = results_from_json(j, "d/results.json");
  EXPECT_TRUE(back.tracking.empty());
  EXPECT_TRUE(back.ablation.empty());
  EXPECT_FALSE(back.tune);
  EXPECT_FALSE(back.meta.tune_run);
  EXPECT_FALSE(back.meta.load_average_1min);
  EXPECT_EQ(back.speed.at("paper").at(0).error_cm.n, 0u);
  // a Table IV with fewer than two trials a side has no Welch test, and says so
  r.tracking["tuned"] = analyze_tracking({}, {});
  EXPECT_FALSE(results_from_json(results_to_json(r), "x").tracking.at("tuned").welch);
}

TEST(Results, NonFiniteValuesReadBackAsNotANumber) {
  ExperimentResults r;
  r.meta.wall_time_s = NAN;  // the JSON writer spells it null
  const json j = json::parse(results_to_json(r).dump());
  EXPECT_TRUE(j["meta"]["wall_time_s"].is_null());
  EXPECT_TRUE(std::isnan(results_from_json(j, "x").meta.wall_time_s));
}

TEST(Results, LoadResultsFromAFile) {
  const std::string path = ::testing::TempDir() + "results_test.json";
  std::ofstream(path) << results_to_json(full()).dump(1);
  EXPECT_EQ(load_results(path).meta.command, "lmsim experiment all --quick");
  std::ofstream(path) << "{\"meta\": ";
  try {
    load_results(path);
    ADD_FAILURE() << "broken JSON accepted";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": not a results.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_results(path + ".missing"), SimError);
}

}  // namespace
