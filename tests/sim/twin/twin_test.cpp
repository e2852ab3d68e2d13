// Closed-loop scenarios: the real firmware ELF drives the digital twin.
#include "sim/twin/twin.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace {

lmsim::twin::TwinOptions options(const std::string& track) {
  lmsim::twin::TwinOptions o;
  o.elf = LM_FIRMWARE_ELF;
  o.track = track;
  o.keep_trace = false;
  return o;
}

bool visited(const lmsim::twin::TwinResult& r, lm::RunState state) {
  return std::any_of(r.states.begin(), r.states.end(), [&](const auto& s) { return s.state == state; });
}

TEST(Twin, DefaultConfigurationCompletesThePaperTrack) {
  const lmsim::twin::TwinResult r = lmsim::twin::run_twin(options("paper"));
  EXPECT_TRUE(r.completed) << r.end_reason << " at " << r.progress_cm << " cm";
  EXPECT_LT(r.tracking.mean, 1.5);
  EXPECT_LT(r.tracking.max, 8.0);
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_TRUE(r.obstacles[0].met);
  EXPECT_TRUE(r.obstacles[0].detected);
  EXPECT_TRUE(r.obstacles[0].avoided) << "passed it without touching and followed the line again";
  EXPECT_EQ(r.collisions, 0);
  EXPECT_TRUE(visited(r, lm::RunState::Avoid));
  EXPECT_TRUE(visited(r, lm::RunState::Recover));
  EXPECT_GT(r.avg_current_ma, 380);
  EXPECT_LT(r.avg_current_ma, 520);
  std::cout << "[ twin ] paper track: error mean " << r.tracking.mean << " max " << r.tracking.max << " cm, "
            << r.realtime_factor << "x real time\n";
}

TEST(Twin, DefaultConfigurationTakesFifteenCentimetreCurvesAndAnSTurn) {
  const lmsim::twin::TwinResult r = lmsim::twin::run_twin(options("curves15"));
  EXPECT_TRUE(r.completed) << r.end_reason << " at " << r.progress_cm << " cm";
  EXPECT_LE(r.line_lost_events, 1) << "a 15 cm curve at 0.4 m/s may throw it off once; it must find the line again";
  EXPECT_LT(r.tracking.mean, 1.5);
}

TEST(Twin, ObstacleIsDetectedAvoidedAndTheLineReacquired) {
  const lmsim::twin::TwinResult r = lmsim::twin::run_twin(options("obstacle"));
  ASSERT_EQ(r.obstacles.size(), 1u);
  const lmsim::twin::ObstacleReport& o = r.obstacles[0];
  EXPECT_TRUE(o.detected);
  EXPECT_TRUE(o.avoided);
  EXPECT_GT(o.avoid_t_s, o.detect_t_s);
  EXPECT_GT(o.passed_t_s, o.avoid_t_s);
  // The state sequence around it: DETECT, AVOID, RECOVER, then FOLLOW again
  // (on this robot the spiral meets the line just as RECOVER ends, so a
  // SEARCH of a tick or two may come between).
  std::vector<std::string> seq;
  for (const auto& s : r.states) seq.push_back(lm::run_state_text(s.state));
  auto it = std::find(seq.begin(), seq.end(), "DETECT");
  ASSERT_NE(it, seq.end());
  std::vector<std::string> after(it, seq.end());
  if (after.size() > 4 && after[3] == "SEARCH") after.erase(after.begin() + 3);
  const std::vector<std::string> expect = {"DETECT", "AVOID", "RECOVER", "FOLLOW"};
  ASSERT_GE(after.size(), expect.size()) << "got " << testing::PrintToString(seq);
  EXPECT_TRUE(std::equal(expect.begin(), expect.end(), after.begin())) << "got " << testing::PrintToString(seq);
  for (size_t i = 0; i + 1 < r.states.size(); ++i) {
    if (r.states[i].state == lm::RunState::Search && r.states[i].t_s > o.avoid_t_s) {
      EXPECT_LT(r.states[i + 1].t_s - r.states[i].t_s, 1.0) << "a short SEARCH only";
    }
  }
  EXPECT_TRUE(r.completed) << r.end_reason;
}

// The README's procedure starts with the wheel track measured with a ruler:
// `set track_mm` gets this robot's own (17.3 cm -> 173), before `cal auto`.
TEST(Twin, ProcedureSetsTheRobotsOwnWheelTrack) {
  lmsim::twin::TwinOptions o = options("straight");
  o.robot.wheel_track_cm = 17.3;
  const lmsim::twin::Calibrated c = lmsim::twin::calibrate_robot(o);
  ASSERT_GE(c.procedure_replies.size(), 3u);
  EXPECT_EQ(c.procedure_replies[0], "OK track_mm=173");
  EXPECT_EQ(c.procedure_replies[1].rfind("OK cal auto", 0), 0u) << c.procedure_replies[1];
}

// Out of reach: started 30 cm beside the line the firmware cannot see it. It
// must end in SEARCH and then stop cleanly (tuned: 20 s search timeout).
TEST(Twin, StartedFarFromTheLineSearchesThenStopsCleanly) {
  lmsim::twin::TwinOptions o = options("straight");
  o.start_lateral_cm = 30;
  const lmsim::twin::TwinResult r = lmsim::twin::run_twin(o);
  EXPECT_FALSE(r.completed);
  EXPECT_TRUE(visited(r, lm::RunState::Search));
  // The end reason is the firmware's own word for why it stopped (read after
  // the row that showed IDLE), not a guess: here its search timed out.
  EXPECT_EQ(r.end_reason, "gave up (the firmware stopped: lost: line not found within search_ms, stopped)");
  EXPECT_EQ(r.resets, 0);
  EXPECT_GE(r.state_time_s.at(lm::RunState::Search), 19.0);
}

TEST(Twin, SameSeedSameRun) {
  lmsim::twin::TwinOptions o = options("curves15");
  o.randomize = true;
  o.seed = 7;
  const lmsim::twin::TwinResult a = lmsim::twin::run_twin(o);
  const lmsim::twin::TwinResult b = lmsim::twin::run_twin(o);
  EXPECT_EQ(a.progress_cm, b.progress_cm);
  EXPECT_EQ(a.tracking.mean, b.tracking.mean);
  EXPECT_EQ(a.tracking.max, b.tracking.max);
  EXPECT_EQ(a.telemetry_rows, b.telemetry_rows);
  ASSERT_EQ(a.states.size(), b.states.size());
  for (size_t i = 0; i < a.states.size(); ++i) EXPECT_EQ(a.states[i].t_s, b.states[i].t_s);
  o.seed = 8;
  const lmsim::twin::TwinResult c = lmsim::twin::run_twin(o);
  EXPECT_NE(a.tracking.mean, c.tracking.mean) << "another seed draws another robot";
}

TEST(Twin, BadTrackFailsWithTheKey) {
  lmsim::twin::TwinOptions o = options("paper");
  o.track_json = R"({"segments": [{"type": "arc", "radius_cm": -5, "angle_deg": 90}]})";
  try {
    lmsim::twin::run_twin(o);
    FAIL() << "accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("segments[0].radius_cm"), std::string::npos) << e.what();
  }
}

}  // namespace
