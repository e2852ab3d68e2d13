#include "sim/experiment/trial_json.h"

#include <gtest/gtest.h>

namespace {

using namespace lmsim;
using namespace lmsim::experiment;

TEST(ExperimentTrialJson, SpecRoundTripsAndKeysDiffer) {
  TrialSpec s;
  s.elf = "fw.elf";
  s.config = "/x/tuned-binary.json";
  s.controller = "onoff";
  s.commands = {"set kp 8", "set ki 0"};
  s.track_json = "{\"segments\":[{\"type\":\"straight\",\"length_cm\":100}]}";
  s.base_pwm = 175;
  s.seed = 1042;
  s.randomize = false;
  s.start_lateral_cm = 1.25;
  s.held = true;
  s.window_s = 2;
  s.straight_from_cm = 870;
  s.straight_to_cm = 1270;
  s.rmse_window_s = 10;
  s.oscillation_skip_s = 4;
  s.trace_every_s = 1.0 / 60;
  const TrialSpec back = spec_from_json(spec_to_json(s));
  EXPECT_EQ(spec_key(back), spec_key(s));
  EXPECT_EQ(back.commands, s.commands);
  EXPECT_EQ(back.trace_every_s, s.trace_every_s);  // exactly
  TrialSpec other = s;
  other.seed = 1043;
  EXPECT_NE(spec_key(other), spec_key(s));
}

TEST(ExperimentTrialJson, RecordRoundTrips) {
  TrialRecord r;
  r.completed = true;
  r.end_reason = "completed";
  r.error_frames = 12345;
  r.error_mean_cm = 0.1 + 0.2;  // not a short decimal
  r.mode_s = {1, 2, 3, 4, 5};
  r.window_pings.correct = 39;
  r.window_pings.first_near_t_s = 0.05;
  r.events.avoid_s = 5.4;
  r.events.reacquired_via_search = true;
  r.oscillation.verdict = Verdict::Growing;
  r.oscillation.period_s = 0.47;
  r.trace = {twin::Sample{0.5, 1, 2, 0.3, 4, -0.5, lm::RunState::Avoid}};
  r.params = {{"kp", "100.000"}, {"line_mode", "weighted"}};
  const TrialRecord b = record_from_json(nlohmann::json::parse(record_to_json(r).dump()));
  EXPECT_EQ(record_to_json(b), record_to_json(r));
  EXPECT_EQ(b.error_mean_cm, r.error_mean_cm);
  EXPECT_EQ(b.oscillation.verdict, Verdict::Growing);
  ASSERT_EQ(b.trace.size(), 1u);
  EXPECT_EQ(b.trace[0].state, lm::RunState::Avoid);
  EXPECT_EQ(b.params, r.params);
  EXPECT_THROW(record_from_json(nlohmann::json::object()), nlohmann::json::exception);
}

}  // namespace
