#include "sim/experiment/protocol.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "sim/error.h"
#include "sim/experiment/tracks.h"
#include "sim/world/track.h"

namespace {

using namespace lmsim;
using namespace lmsim::experiment;

std::vector<ConfigRef> both() { return {resolve_config("paper"), resolve_config("tuned")}; }

TEST(ExperimentProtocol, TrackingGroupsAsThePaper) {
  const Plan plan = plan_experiment("tracking", Protocol::full(), both(), "fw.elf", 1);
  struct Case {
    const char* name;
    size_t n;
  };
  const Case cases[] = {{"tracking/paper/pid", 50},    {"tracking/paper/onoff", 50}, {"tracking/tuned/pid", 50},
                        {"tracking/tuned/onoff", 50},  {"tracking/tuned/fig-pid", 10},
                        {"tracking/tuned/fig-onoff", 10}};
  for (const Case& c : cases) {
    const Group* g = plan.find(c.name);
    ASSERT_NE(g, nullptr) << c.name;
    EXPECT_EQ(g->trials.size(), c.n) << c.name;
  }
  const Group* pid = plan.find("tracking/tuned/pid");
  EXPECT_EQ(pid->trials[0].base_pwm, 150);
  EXPECT_EQ(pid->trials[0].controller, "pid");
  EXPECT_EQ(plan.find("tracking/tuned/onoff")->trials[0].controller, "onoff");
  EXPECT_EQ(pid->trials[0].config, "tuned");
  EXPECT_EQ(plan.find("tracking/paper/pid")->trials[0].config, "paper");
}

TEST(ExperimentProtocol, TrialIMeetsEveryConditionWithTheSameSeed) {
  const Plan plan = plan_experiment("all", Protocol::quick_protocol(), both(), "fw.elf", 7);
  for (const Group& g : plan.groups) {
    std::set<uint32_t> seeds;
    for (size_t i = 0; i < g.trials.size(); ++i) {
      EXPECT_EQ(g.trials[i].seed, 7000u + i) << g.name;
      seeds.insert(g.trials[i].seed);
    }
    EXPECT_EQ(seeds.size(), g.trials.size()) << g.name;
  }
  EXPECT_EQ(trial_seed(3, 12), 3012u);
}

TEST(ExperimentProtocol, TableVsPwm150RowIsTheSameTrialAsTableIV) {
  const Plan plan = plan_experiment("all", Protocol::full(), both(), "fw.elf", 1);
  const Group* iv = plan.find("tracking/tuned/pid");
  const Group* v = plan.find("speed/tuned/pwm150");
  ASSERT_TRUE(iv && v);
  EXPECT_EQ(v->trials.size(), 40u);
  for (size_t i = 0; i < v->trials.size(); ++i) EXPECT_EQ(spec_key(v->trials[i]), spec_key(iv->trials[i]));
  EXPECT_NE(spec_key(plan.find("speed/tuned/pwm175")->trials[0]), spec_key(iv->trials[0]));
}

TEST(ExperimentProtocol, BenchPlacesTheBoxDCmAheadOfTheSonar) {
  const Plan plan = plan_experiment("obstacle", Protocol::full(), both(), "fw.elf", 1);
  for (int d : {10, 20, 30, 40}) {
    const Group* g = plan.find("obstacle/tuned/d" + std::to_string(d));
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(g->trials.size(), 25u);
    const TrialSpec& s = g->trials[0];
    EXPECT_TRUE(s.held);
    EXPECT_EQ(s.window_s, 2.0);
    const world::Track t = world::Track::from_json_text(s.track_json, "bench");
    ASSERT_EQ(t.obstacles().size(), 1u);
    const world::Obstacle& o = t.obstacles()[0];
    EXPECT_NEAR(o.centre.x_cm - o.depth_cm / 2 - sonar_ahead_of_axle_cm(), d, 1e-9);
  }
  EXPECT_NE(plan.find("obstacle/paper/clear"), nullptr);
}

TEST(ExperimentProtocol, LineLossCornersComeFromTheSeed) {
  const Plan plan = plan_experiment("fsm", Protocol::full(), both(), "fw.elf", 1);
  const Group* a = plan.find("fsm/paper/lineloss");
  const Group* b = plan.find("fsm/tuned/lineloss");
  ASSERT_TRUE(a && b);
  int left = 0;
  for (size_t i = 0; i < a->trials.size(); ++i) {
    EXPECT_EQ(a->trials[i].track_json, b->trials[i].track_json);  // the same corner for both
    const world::Track t = world::Track::from_json_text(a->trials[i].track_json, "hairpin");
    const double deg = world::rad_to_deg(t.spec().segments[1].angle_rad);
    EXPECT_GE(std::fabs(deg), 100);
    EXPECT_LE(std::fabs(deg), 125);
    left += deg > 0;
  }
  EXPECT_GT(left, 10);
  EXPECT_LT(left, 40);
  EXPECT_EQ(plan.find("fsm/tuned/encounter")->trials.size(), 50u);
}

TEST(ExperimentProtocol, AblationsHaveBaselinesAndFiles) {
  const Plan plan = plan_experiment("ablation", Protocol::full(), both(), "fw.elf", 1);
  for (const char* base : {"ablation/tuned/tracking", "ablation/tuned/encounter", "ablation/tuned/lineloss-unrecoverable"})
    EXPECT_NE(plan.find(base), nullptr) << base;
  for (const Ablation& a : ablations()) {
    const Group* g = plan.find("ablation/" + a.config + "/" + a.protocol);
    ASSERT_NE(g, nullptr) << a.config;
    EXPECT_EQ(g->trials.size(), a.protocol == "encounter" ? 50u : 10u);
    EXPECT_EQ(g->trials[0].config, configs_dir() + "/" + a.config + ".json");
  }
}

// The descriptions quote the two parameter dumps, never the host build of core/.
TEST(ExperimentProtocol, AblationsQuoteTheFirmwaresSettings) {
  ParamDump tuned = {{"samples", "5"},        {"line_mode", "weighted"}, {"kp", "100.000"},   {"ki", "10.000"},
                     {"kd", "10.000"},        {"obstacle_mm", "300"},    {"aside_mm", "220"}, {"spiral0_mm", "700"},
                     {"spiral_mm", "1200"}};
  ParamDump paper = tuned;
  for (const auto& [k, v] : ParamDump{{"samples", "1"}, {"line_mode", "binary"}, {"kp", "4.800"}, {"ki", "22.000"},
                                      {"kd", "0.180"}, {"obstacle_mm", "200"}, {"aside_mm", "100"}, {"reverse_mm", "124"}, {"turn_deg", "90"},
                                      {"spiral0_mm", "50"}, {"spiral_mm", "300"}})
    paper[k] = v;
  const std::map<std::string, std::string> want = {
      {"tuned-samples-1", "samples 1 (paper) instead of 5"},
      {"tuned-binary", "binary sensors (paper) instead of weighted"},
      {"tuned-paper-gains", "Kp 4.8, Ki 22, Kd 0.18 (paper) instead of 100, 10, 10"},
      {"tuned-obstacle-200", "obstacle threshold 20 cm (paper) instead of 30 cm"},
      {"tuned-paper-avoid", "the printed manoeuvre: reverse 12.4 cm, turn left 90 deg, forward 10 cm, no turn back, no pass"},
      {"tuned-paper-spiral", "recovery spiral 5 -> 30 cm (paper) instead of 70 -> 120 cm"},
      {"paper-steer-median", "paper + sign + 1 samples per tick"},  // the dump given as the ablation's own
      {"tuned-steer-away", "the printed sign (paper)"},
  };
  size_t seen = 0;
  for (const Ablation& a : ablations()) {
    const auto it = want.find(a.config);
    if (it == want.end()) continue;
    EXPECT_EQ(a.changes(paper, tuned), it->second) << a.config;
    ++seen;
  }
  EXPECT_EQ(seen, want.size());
  EXPECT_EQ(ablations().front().changes({}, {}), "paper + the sign fixed");  // words only: no setting needed
  for (const Ablation& a : ablations()) {
    if (a.config != "tuned-obstacle-200") continue;
    paper.erase("obstacle_mm");
    try {
      a.changes(paper, tuned);
      ADD_FAILURE() << "a dump without obstacle_mm was quoted";
    } catch (const SimError& e) {
      EXPECT_NE(std::string(e.what()).find("'obstacle_mm'"), std::string::npos) << e.what();
    }
  }
}

TEST(ExperimentProtocol, QuickIsSmall) {
  const Plan full = plan_experiment("all", Protocol::full(), both(), "fw.elf", 1);
  const Plan quick = plan_experiment("all", Protocol::quick_protocol(), both(), "fw.elf", 1);
  size_t nf = 0, nq = 0;
  for (const Group& g : full.groups) nf += g.trials.size();
  for (const Group& g : quick.groups) nq += g.trials.size();
  // The same experiments; robustness has fewer robots, so fewer groups, in the quick one.
  EXPECT_LE(quick.groups.size(), full.groups.size());
  std::set<std::string> names;
  for (const Group& g : full.groups) names.insert(g.name);
  for (const Group& g : quick.groups) EXPECT_TRUE(names.count(g.name)) << g.name << " is not in the full protocol";
  size_t non_robust_full = 0, non_robust_quick = 0;
  for (const Group& g : full.groups) non_robust_full += g.name.rfind("robustness", 0) != 0;
  for (const Group& g : quick.groups) non_robust_quick += g.name.rfind("robustness", 0) != 0;
  EXPECT_EQ(non_robust_full, non_robust_quick);
  EXPECT_LT(nq * 8, nf);
}

TEST(ExperimentProtocol, ConfigurationsAndNames) {
  EXPECT_EQ(resolve_config("tuned").path, "tuned");
  const ConfigRef c = resolve_config("tuned-binary");
  EXPECT_EQ(c.label, "tuned-binary");
  EXPECT_EQ(c.path, configs_dir() + "/tuned-binary.json");
  EXPECT_EQ(resolve_config(c.path).label, "tuned-binary");
  EXPECT_THROW(resolve_config("no-such-config"), SimError);
  EXPECT_THROW(resolve_config("/no/such.json"), SimError);
  const std::string broken = ::testing::TempDir() + "broken_config.json";
  std::ofstream(broken) << "{\"defaults\": \"tuned\", \"set\": {\"kp\": 5";
  try {
    resolve_config(broken);
    ADD_FAILURE() << "a broken config file was accepted";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("broken_config.json: not valid JSON"), std::string::npos) << e.what();
  }
  EXPECT_THROW(plan_experiment("tracks", Protocol::full(), both(), "fw.elf", 1), SimError);
}

}  // namespace
