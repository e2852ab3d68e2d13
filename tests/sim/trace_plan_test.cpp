// sim/src/trace_plan.cpp: what `lmsim replay LOG` refuses before the simulator
// starts (every bad value in the dump names its line), the schedule of ticks,
// rows the firmware dropped, and the warnings.
#include "sim/trace_plan.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "sim/error.h"
#include "sim/waveform.h"

namespace {

const std::string kHeader = "t_ms,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,state,seen,err,u,pwm_l,pwm_r,dir\n";

std::string row(uint32_t t_ms) { return std::to_string(t_ms) + ",347,143,347,143,-,none,FOLLOW,1,151,17,127,161,FF\n"; }

// A log: its dump, the header, rows at these times.
std::string log_text(const std::string& dump, std::initializer_list<uint32_t> times) {
  std::string s = "OK stream on\n" + dump + kHeader;
  for (uint32_t t : times) s += row(t);
  return s;
}

std::string message_of(const std::string& text) {
  try {
    lmsim::plan_trace(lmsim::parse_telemetry_log(text, "log"), "log");
  } catch (const lmsim::SimError& e) {
    return e.what();
  }
  return "(no error)";
}

// issue 14: `# tick_ms=0` divided by zero (SIGFPE), `=abc`, empty and
// `=99999999999999999999` escaped as "internal error: stoul", `=-1` hung.
TEST(TracePlan, BadTickPeriodsNameTheLine) {
  for (const std::string v : {"0", "abc", "", "99999999999999999999", "-1", "60001", "5.5", " 50"}) {
    const std::string m = message_of(log_text("# samples=5\n# tick_ms=" + v + "\n", {1201, 1251}));
    EXPECT_EQ(m, "log:3: # tick_ms=" + v + ": expected the tick period in ms, a whole number 1..60000") << v;
  }
  EXPECT_EQ(message_of(log_text("# ping_ms=-30\n", {1201})),
            "log:2: # ping_ms=-30: expected the ping period in ms, a whole number 1..60000");
  EXPECT_EQ(message_of(log_text("# samples=x\n", {1201})),
            "log:2: # samples=x: expected the samples per tick, a whole number 1..255");
}

// issue 14: a last row at t_ms=4294967295 ran for minutes, memory growing.
TEST(TracePlan, ATraceLongerThanTheBoundIsRefused) {
  EXPECT_EQ(message_of(log_text("# tick_ms=50\n", {1201, 1251, 4294967295u})),
            "log:6:1: t_ms 4294967295 is 4294966094 ms after the first row (line 4); a replay covers at most "
            "3600000 ms (1 h)");
  EXPECT_EQ(message_of(log_text("# tick_ms=50\n", {1000, 1000 + 3600000})), "(no error)");
  EXPECT_NE(message_of(log_text("# tick_ms=50\n", {1000, 1000 + 3600001})).find("at most 3600000 ms"),
            std::string::npos);
}

TEST(TracePlan, TicksFromTheFirstRow) {
  const lmsim::TracePlan p = lmsim::plan_trace(
      lmsim::parse_telemetry_log(log_text("# tick_ms=20\n# samples=1\n", {100, 120, 141, 159}), "log"), "log");
  EXPECT_EQ(p.tick_ms, 20u);
  EXPECT_FALSE(p.burst);
  EXPECT_EQ(p.tick_of, (std::vector<uint32_t>{0, 1, 2, 3}));  // a millisecond early or late is the same tick
  EXPECT_TRUE(p.gaps.empty());
  EXPECT_TRUE(p.warnings.empty());
  EXPECT_EQ(p.ping_ms, p.tick_ms);  // absent: one ping a tick
  EXPECT_FALSE(p.tick_from_rows);
}

// issue 15: a row the firmware dropped is one gap, not hundreds of mismatches.
TEST(TracePlan, DroppedRowsAreGaps) {
  const lmsim::TracePlan p =
      lmsim::plan_trace(lmsim::parse_telemetry_log(log_text("# tick_ms=50\n", {1201, 1251, 1351, 1401, 1551}), "log"),
                        "log");
  EXPECT_EQ(p.tick_of, (std::vector<uint32_t>{0, 1, 3, 4, 7}));
  ASSERT_EQ(p.gaps.size(), 2u);
  EXPECT_EQ(p.gaps[0].row, 2u);
  EXPECT_EQ(p.gaps[0].line, 6);
  EXPECT_EQ(p.gaps[0].ticks, 1u);
  EXPECT_EQ(p.gaps[1].ticks, 2u);
  EXPECT_EQ(p.dropped, 3u);
}

// A dropped row's tick reports the echoes of the row before it; otherwise the
// ping of that tick would take the next row's echo and every later ping would
// get its predecessor's. Rows here report one echo each: 5828, 5000, (gap),
// 4000 us; a long gap copies only its last kMaxGapEchoTicks ticks.
TEST(TracePlan, AGapReportsTheEchoesOfTheRowBefore) {
  auto echo_row = [](uint32_t t_ms, const char* echo) {
    return std::to_string(t_ms) + ",347,143,347,143," + echo + ",none,FOLLOW,1,151,17,127,161,FF\n";
  };
  const std::string text = "# tick_ms=50\n" + kHeader + echo_row(1201, "5828") + echo_row(1251, "5000") +
                           echo_row(1351, "4000") + echo_row(1401, "-") + echo_row(1451 + 50 * 20, "3000");
  const lmsim::TracePlan p = lmsim::plan_trace(lmsim::parse_telemetry_log(text, "log"), "log");
  std::vector<std::pair<uint32_t, uint32_t>> got;  // tick, width
  for (const lmsim::ReportedEcho& e : p.echoes) got.push_back({e.tick, e.echo.width_us});
  const std::vector<std::pair<uint32_t, uint32_t>> want = {{0, 5828}, {1, 5000}, {2, 5000}, {3, 4000}, {25, 3000}};
  EXPECT_EQ(got, want);  // the "-" row (tick 4) reports none, and so do the 20 ticks after it
  const std::string text2 = "# tick_ms=50\n" + kHeader + echo_row(1201, "5828") + echo_row(1201 + 50 * 40, "4000");
  const lmsim::TracePlan q = lmsim::plan_trace(lmsim::parse_telemetry_log(text2, "log"), "log");
  ASSERT_EQ(q.echoes.size(), 2 + lmsim::kMaxGapEchoTicks);
  EXPECT_EQ(q.echoes[1].tick, 40 - lmsim::kMaxGapEchoTicks);
  EXPECT_EQ(q.echoes[1].echo.width_us, 5828u);
  EXPECT_EQ(q.echoes.back().tick, 40u);
}

TEST(TracePlan, TwoRowsInOneTickAreRefused) {
  EXPECT_EQ(message_of(log_text("# tick_ms=50\n", {1201, 1251, 1260})),
            "log:6:1: t_ms 1260 is in the same 50 ms tick as the row before (line 5)");
}

// issue 15: a log without the parameter dump is warned about, once.
TEST(TracePlan, ALogWithoutTheDumpIsWarnedAboutOnce) {
  const lmsim::TracePlan p = lmsim::plan_trace(lmsim::parse_telemetry_log(kHeader + row(1) + row(51), "log"), "log");
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find("no parameter dump"), std::string::npos);
  EXPECT_EQ(p.tick_ms, 50u);
  EXPECT_TRUE(p.tick_from_rows);
  // Without "# tick_ms=" the period is the rows' median spacing: a dropped
  // row (140 -> 180) and a late one (201) do not change it.
  std::string rows;
  for (uint32_t t : {100, 120, 140, 180, 201, 220, 240}) rows += row(t);
  const lmsim::TracePlan q = lmsim::plan_trace(lmsim::parse_telemetry_log(kHeader + rows, "log"), "log");
  EXPECT_EQ(q.tick_ms, 20u);
  EXPECT_EQ(q.tick_of, (std::vector<uint32_t>{0, 1, 2, 4, 5, 6, 7}));
  EXPECT_EQ(q.dropped, 1u);
  ASSERT_EQ(q.warnings.size(), 1u);
  EXPECT_NE(q.warnings[0].find("tick_ms=20 from the rows' times"), std::string::npos) << q.warnings[0];
}

TEST(TracePlan, AHeaderWithoutRowsAndTooManyParameters) {
  EXPECT_EQ(message_of(log_text("# tick_ms=50\n", {})), "log:3: the trace has a header but no telemetry rows");
  std::string dump;
  for (size_t i = 0; i <= lmsim::kMaxTraceParams; ++i) dump += "# p" + std::to_string(i) + "=1\n";
  EXPECT_EQ(message_of(log_text(dump, {1})), "log:258: more than 256 parameters in the dump ('p256')");
}

}  // namespace
