#include "sim/experiment/firmware_log.h"

#include <gtest/gtest.h>

namespace {

using namespace lmsim;
using namespace lmsim::experiment;

// A row at t_ms with the given echo field, distance and state.
SerialLine row(double t_s, const std::string& echo, const std::string& dist, const std::string& state,
               const std::string& dir = "FF") {
  return SerialLine{t_s, std::to_string(static_cast<int>(t_s * 1000)) + ",141,148,142,143," + echo + "," + dist + "," +
                             state + ",1,0,0,150,150," + dir};
}

std::vector<SerialLine> log_lines() {
  return {
      {0.01, "# LineMaster 0.1.0 reset=PORF "},
      {0.02, "OK stream on"},
      {0.03, "# obstacle_mm=250"},
      {0.03, "# temp_c=20.0"},
      {0.04, LM_TELEMETRY_HEADER},
      row(1.00, "none", "none", "IDLE"),
      row(1.05, "1166", "200", "FOLLOW"),        // 20.0 cm
      row(1.10, "-", "200", "FOLLOW"),           // no ping ended in this tick
      row(1.15, "583;1166", "100;200", "FOLLOW"),  // two pings: 10 and 20 cm
      row(1.20, "none", "none", "FOLLOW"),       // nothing answered
      row(1.25, "stuck", "fault", "FOLLOW"),
      row(1.30, "2332", "400", "FOLLOW"),        // 40 cm
      {1.31, "OK kp=100.000"},
  };
}

TEST(ExperimentFirmwareLog, ParsesParametersAndRows) {
  const FirmwareLog log = parse_firmware_log(log_lines());
  EXPECT_EQ(param_int(log, "obstacle_mm", 0), 250);
  EXPECT_EQ(param_int(log, "temp_c", 0), 20);
  EXPECT_EQ(param_int(log, "missing", -5), -5);
  EXPECT_EQ(log.params.count("LineMaster 0.1.0 reset"), 0u);  // the banner is not a parameter
  ASSERT_EQ(log.rows.size(), 7u);
  EXPECT_EQ(log.rows[0].row.state, lm::RunState::Idle);
  EXPECT_DOUBLE_EQ(log.rows[1].t_s, 1.05);
}

TEST(ExperimentFirmwareLog, EveryPingWithTheFirmwaresDistance) {
  const FirmwareLog log = parse_firmware_log(log_lines());
  const std::vector<PingReading> p = pings(log, 1.0, 1.30);  // (1.00, 1.30]
  ASSERT_EQ(p.size(), 6u);
  EXPECT_TRUE(p[0].ranged);
  EXPECT_NEAR(p[0].distance_cm, 20.0, 0.05);
  EXPECT_NEAR(p[1].distance_cm, 10.0, 0.05);
  EXPECT_NEAR(p[2].distance_cm, 20.0, 0.05);
  EXPECT_FALSE(p[3].ranged);  // none
  EXPECT_FALSE(p[4].ranged);  // stuck
  EXPECT_NEAR(p[5].distance_cm, 40.0, 0.05);
  EXPECT_DOUBLE_EQ(p[1].t_s, 1.15);
}

// The distance is the firmware's own (dist_mm), whatever the host would make
// of the width: here a firmware that converts at another speed of sound.
TEST(ExperimentFirmwareLog, DistanceIsTheFirmwaresNotTheHosts) {
  const FirmwareLog log = parse_firmware_log({{0.04, LM_TELEMETRY_HEADER},
                                              row(1.05, "1166", "213", "FOLLOW"),
                                              row(1.10, "90", "<20", "FOLLOW"),
                                              row(1.15, "23000", ">4000", "FOLLOW")});
  const std::vector<PingReading> p = pings(log, 1.0, 2.0);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_TRUE(p[0].ranged);
  EXPECT_DOUBLE_EQ(p[0].distance_cm, 21.3);
  EXPECT_TRUE(p[1].ranged) << "too close is a range: the debounce counts it";
  EXPECT_EQ(p[1].distance_cm, 0);
  EXPECT_FALSE(p[2].ranged) << "beyond 4 m is no range";
}

// An older firmware printed one distance for several pings: the last ping
// gets it, the others are not ranged.
TEST(ExperimentFirmwareLog, OneDistanceForSeveralPingsGoesToTheLast) {
  const FirmwareLog log = parse_firmware_log({{0.04, LM_TELEMETRY_HEADER}, row(1.05, "583;1166", "200", "FOLLOW")});
  const std::vector<PingReading> p = pings(log, 1.0, 2.0);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_FALSE(p[0].ranged);
  EXPECT_TRUE(p[1].ranged);
  EXPECT_DOUBLE_EQ(p[1].distance_cm, 20.0);
}

// Columns by name: a firmware that prints them in another order (and one
// more) is read from its own header.
TEST(ExperimentFirmwareLog, RowsFollowTheHeaderItPrinted) {
  const FirmwareLog log = parse_firmware_log({
      {0.04, "state,t_ms,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,seen,err,u,pwm_l,pwm_r,dir,vbat_mv"},
      {1.05, "AVOID,1050,141,148,142,143,1166,200,1,0,0,150,150,BB,7400"},
  });
  ASSERT_EQ(log.rows.size(), 1u);
  EXPECT_EQ(log.rows[0].row.state, lm::RunState::Avoid);
  EXPECT_EQ(log.rows[0].row.t_ms, 1050u);
  EXPECT_EQ(log.rows[0].row.dir, "BB");
  EXPECT_DOUBLE_EQ(pings(log, 1.0, 2.0).at(0).distance_cm, 20.0);
}

TEST(ExperimentFirmwareLog, ReadingCorrectWithin2CmOr10Percent) {
  struct Case {
    double measured, truth;
    bool ok;
  };
  const Case cases[] = {{10, 10, true},  {11.9, 10, true}, {12.1, 10, false}, {8.1, 10, true},
                        {41, 40, true},  {43.9, 40, true}, {44.1, 40, false}, {35.9, 40, false}};
  for (const Case& c : cases) EXPECT_EQ(reading_correct(c.measured, c.truth), c.ok) << c.measured << " " << c.truth;
}

TEST(ExperimentFirmwareLog, PingStatsAgainstTheTruth) {
  const std::vector<PingReading> p = {{1, true, 20.1}, {2, true, 19.8}, {3, false, 0}, {4, true, 20.0},
                                      {5, true, 20.2}, {6, true, 20.4}, {7, true, 90}};
  const PingStats s = ping_stats(p, 20.0, 25.0);
  EXPECT_EQ(s.pings, 7);
  EXPECT_EQ(s.ranged, 6);
  EXPECT_EQ(s.correct, 5);
  EXPECT_EQ(s.near, 5);
  EXPECT_EQ(s.longest_correct_run, 3);
  EXPECT_DOUBLE_EQ(s.first_correct_t_s, 1);
  EXPECT_DOUBLE_EQ(s.first_near_t_s, 1);
  const PingStats none = ping_stats(p, -1, 20.0);  // nothing there: nothing is correct
  EXPECT_EQ(none.correct, 0);
  EXPECT_EQ(none.near, 1);  // only 19.8 is under 20 cm
}

TEST(ExperimentFirmwareLog, FsmEventsOfAnEncounter) {
  using twin::StateChange;
  using lm::RunState;
  const std::vector<StateChange> states = {{1.0, RunState::Follow}, {3.0, RunState::Detect},  {3.05, RunState::Follow},
                                           {3.2, RunState::Detect}, {3.3, RunState::Avoid},   {6.2, RunState::Recover},
                                           {8.0, RunState::Search}, {8.5, RunState::Follow}};
  FirmwareLog log;
  for (double t : {3.30, 3.35, 4.30, 4.35})
    log.rows.push_back(LoggedRow{t, TelemetryRow{}});
  log.rows[0].row.state = log.rows[1].row.state = log.rows[2].row.state = log.rows[3].row.state = RunState::Avoid;
  log.rows[0].row.dir = "BB";
  log.rows[1].row.dir = "BB";
  log.rows[2].row.dir = "RR";
  log.rows[3].row.dir = "RR";
  const FsmEvents e = fsm_events(states, log, 1.0);
  EXPECT_DOUBLE_EQ(e.detect_s, 2.2);  // the DETECT that led to AVOID, not the first one
  EXPECT_DOUBLE_EQ(e.avoid_s, 2.3);
  EXPECT_NEAR(e.reverse_s, 3.3, 1e-12);
  EXPECT_NEAR(e.recover_s, 5.2, 1e-12);
  EXPECT_DOUBLE_EQ(e.search_s, 7.0);
  EXPECT_DOUBLE_EQ(e.found_s, 7.5);
  EXPECT_DOUBLE_EQ(e.reacquire_s, 7.5);
  EXPECT_TRUE(e.reacquired_via_search);
  EXPECT_EQ(e.detect_entries, 2);
  EXPECT_EQ(e.avoid_entries, 1);
}

TEST(ExperimentFirmwareLog, NothingHappened) {
  const FsmEvents e = fsm_events({{1.0, lm::RunState::Follow}}, FirmwareLog{}, 1.0);
  EXPECT_EQ(e.detect_s, -1);
  EXPECT_EQ(e.avoid_s, -1);
  EXPECT_EQ(e.reverse_s, -1);
  EXPECT_EQ(e.search_s, -1);
  EXPECT_EQ(e.found_s, -1);
  EXPECT_FALSE(e.reacquired_via_search);
}

}  // namespace
