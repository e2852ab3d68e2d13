#include "sim/twin/run_config.h"

#include <gtest/gtest.h>

#include "sim/error.h"

namespace {

TEST(RunConfig, Presets) {
  EXPECT_EQ(lmsim::twin::load_run_config("tuned").commands, std::vector<std::string>{"defaults tuned"});
  EXPECT_EQ(lmsim::twin::load_run_config("paper").commands, std::vector<std::string>{"defaults paper"});
}

TEST(RunConfig, FileBecomesSetCommandsInOrder) {
  const auto c = lmsim::twin::parse_run_config(
      R"({"description": "paper, sign fixed", "defaults": "paper", "set": {"steer": 1, "kp": 4.8, "line_mode": "weighted"}})",
      "c.json");
  const std::vector<std::string> want = {"defaults paper", "set steer 1", "set kp 4.8", "set line_mode weighted"};
  EXPECT_EQ(c.commands, want);
}

TEST(RunConfig, ErrorsNameTheFileAndKey) {
  struct Case { const char* json; const char* message; };
  const Case cases[] = {
      {"{", "c.json: not valid JSON"},
      {"[1]", "c.json: expected a JSON object"},
      {R"({"defaults": "fast"})", "c.json: defaults: expected \"tuned\" or \"paper\""},
      {R"({"set": [1]})", "c.json: set: expected an object"},
      {R"({"set": {"kp": true}})", "c.json: set.kp: expected a number or a string"},
      {R"({"set": {"kp": "1 2"}})", "c.json: set.kp: expected one word"},
      {R"({"gains": {}})", "c.json: unknown key 'gains'"},
  };
  for (const auto& k : cases) {
    try {
      lmsim::twin::parse_run_config(k.json, "c.json");
      ADD_FAILURE() << "accepted " << k.json;
    } catch (const lmsim::SimError& e) {
      EXPECT_NE(std::string(e.what()).find(k.message), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(lmsim::twin::load_run_config("/nonexistent.json"), lmsim::SimError);
}

}  // namespace
