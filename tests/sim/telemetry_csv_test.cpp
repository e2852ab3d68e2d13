#include "sim/telemetry_csv.h"

#include <gtest/gtest.h>

#include "sim/error.h"

namespace {

TEST(TelemetryCsv, ParsesARow) {
  lmsim::TelemetryRow r;
  ASSERT_TRUE(lmsim::parse_telemetry_row("2401,347,143,347,143,876;901,150,AVOID,1,151,-12,100,100,RR", &r));
  EXPECT_EQ(r.t_ms, 2401u);
  EXPECT_EQ(r.raw_l, 347);
  EXPECT_EQ(r.filt_r, 143);
  ASSERT_EQ(r.echoes.size(), 2u);
  EXPECT_EQ(r.echoes[1].width_us, 901u);
  EXPECT_EQ(r.dist, "150");
  EXPECT_EQ(r.state, lm::RunState::Avoid);
  EXPECT_TRUE(r.seen);
  EXPECT_EQ(r.err, 151);
  EXPECT_EQ(r.u, -12);
  EXPECT_EQ(r.signed_left(), -100);
  EXPECT_EQ(r.signed_right(), -100);
}

TEST(TelemetryCsv, EchoAndDistanceWords) {
  lmsim::TelemetryRow r;
  ASSERT_TRUE(lmsim::parse_telemetry_row("1,0,0,0,0,none;noresp;stuck,fault,IDLE,0,0,0,0,0,CC", &r));
  ASSERT_EQ(r.echoes.size(), 3u);
  EXPECT_EQ(r.echoes[0].kind, lmsim::EchoField::Kind::NoEcho);
  EXPECT_EQ(r.echoes[1].kind, lmsim::EchoField::Kind::NoResponse);
  EXPECT_EQ(r.echoes[2].kind, lmsim::EchoField::Kind::Stuck);
  ASSERT_TRUE(lmsim::parse_telemetry_row("1,0,0,0,0,-,<20,SEARCH,0,0,0,100,100,RF", &r));
  EXPECT_TRUE(r.echoes.empty());
  EXPECT_EQ(r.signed_left(), -100);
  EXPECT_EQ(r.signed_right(), 100);
  ASSERT_TRUE(lmsim::parse_telemetry_row("1,0,0,0,0,-,none,AVOID,0,0,0,255,255,BB\r", &r));
  EXPECT_EQ(r.signed_left(), 0);  // brake
}

TEST(TelemetryCsv, RejectsMalformedRowsWithColumn) {
  struct Case { const char* line; int column; };
  const Case cases[] = {
      {"1,0,0,0,0,-,none,IDLE,0,0,0,0,0", 1},          // 13 fields
      {"x,0,0,0,0,-,none,IDLE,0,0,0,0,0,CC", 1},
      {"1,1024,0,0,0,-,none,IDLE,0,0,0,0,0,CC", 2},
      {"1,0,0,0,0,12a,none,IDLE,0,0,0,0,0,CC", 6},
      {"1,0,0,0,0,-,far,IDLE,0,0,0,0,0,CC", 7},
      {"1,0,0,0,0,-,none,DANCE,0,0,0,0,0,CC", 8},
      {"1,0,0,0,0,-,none,IDLE,2,0,0,0,0,CC", 9},
      {"1,0,0,0,0,-,none,IDLE,0,9999,0,0,0,CC", 10},
      {"1,0,0,0,0,-,none,IDLE,0,0,300,0,0,CC", 11},
      {"1,0,0,0,0,-,none,IDLE,0,0,0,256,0,CC", 12},
      {"1,0,0,0,0,-,none,IDLE,0,0,0,0,-1,CC", 13},
      {"1,0,0,0,0,-,none,IDLE,0,0,0,0,0,CX", 14},
  };
  for (const auto& c : cases) {
    lmsim::TelemetryRow r;
    std::string why;
    int col = 0;
    EXPECT_FALSE(lmsim::parse_telemetry_row(c.line, &r, &why, &col)) << c.line;
    EXPECT_EQ(col, c.column) << c.line << ": " << why;
    EXPECT_FALSE(why.empty());
  }
}

TEST(TelemetryCsv, LogWithParamsRepliesAndNoise) {
  const std::string text =
      "# LineMaster 0.1.0 reset=PORF \n"
      "# eeprom: empty, using built-in defaults\n"
      "OK stream on\n"
      "# tick_ms=50\n"
      "# kp=200.000\n"
      "t_ms,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,state,seen,err,u,pwm_l,pwm_r,dir\n"
      "551,143,143,143,143,5828,1000,IDLE,0,0,0,0,0,CC\n"
      "OK go\n"
      "601,143,143,143,143,5828,1000,FOLLOW,0,0,0,150,150,FF\n"
      "OK base_pwm=100\n"
      "random junk the serial monitor caught\n"
      "651,143,143,143,143,5828,1000,FOLLOW,0,0,0,100,100,FF\n";
  const lmsim::TelemetryLog log = lmsim::parse_telemetry_log(text, "t.log");
  EXPECT_EQ(log.params.at("tick_ms"), "50");
  EXPECT_EQ(log.params.at("kp"), "200.000");
  EXPECT_EQ(log.param_order.size(), 2u);  // "# eeprom: ..." and "# LineMaster" are not parameters
  ASSERT_EQ(log.rows.size(), 3u);
  EXPECT_EQ(log.row_lines[2], 12);
  ASSERT_EQ(log.changes.size(), 1u);
  EXPECT_EQ(log.changes[0].before_row, 2u);
  EXPECT_EQ(log.changes[0].name, "base_pwm");
  EXPECT_EQ(log.changes[0].value, "100");
  EXPECT_TRUE(lmsim::looks_like_telemetry_log(text));
  EXPECT_FALSE(lmsim::looks_like_telemetry_log("t_ms,ir_left_mv,ir_right_mv,distance_cm\n"));
}

// issue 15: what the Arduino IDE's Serial Monitor saves with "Show timestamp" on.
TEST(TelemetryCsv, SerialMonitorTimestampsAreDropped) {
  const std::string text =
      "10:15:02.114 -> # LineMaster 0.2.0 reset=PORF\r\n"
      "10:15:03.001 -> OK stream on\r\n"
      "10:15:03.002 -> # tick_ms=50\r\n"
      "10:15:03.050 -> t_ms,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,state,seen,err,u,pwm_l,pwm_r,dir\r\n"
      "10:15:03.100 -> 601,143,143,143,143,5828,1000,FOLLOW,0,0,0,150,150,FF\r\n"
      "10:15:03.150 -> OK kp=120.000\r\n"
      "10:15:03.151 -> 651,143,143,143,143,5828,1000,FOLLOW,0,0,0,100,100,FF\r\n";
  EXPECT_TRUE(lmsim::looks_like_telemetry_log(text));
  const lmsim::TelemetryLog log = lmsim::parse_telemetry_log(text, "ide.txt");
  EXPECT_TRUE(log.timestamped);
  EXPECT_EQ(log.params.at("tick_ms"), "50");
  EXPECT_EQ(log.param_lines.at("tick_ms"), 3);
  EXPECT_EQ(log.header_line, 4);
  ASSERT_EQ(log.rows.size(), 2u);
  EXPECT_EQ(log.rows[1].pwm_l, 100);
  ASSERT_EQ(log.changes.size(), 1u);
  EXPECT_EQ(log.changes[0].name, "kp");
  // Messages name the CSV field, as for a line without the timestamp.
  try {
    lmsim::parse_telemetry_log(text + "10:15:03.200 -> 701,2000,143,143,143,-,none,FOLLOW,0,0,0,0,0,CC\n", "ide.txt");
    ADD_FAILURE() << "no error";
  } catch (const lmsim::SimError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("ide.txt:8:2: '2000' is not an ADC count", 0), 0u) << e.what();
  }
  std::string line = "1:02:03.004 -> x";  // not the Serial Monitor's shape: kept
  EXPECT_FALSE(lmsim::strip_monitor_timestamp(&line));
  line = "01:02:03.004 -> x";
  EXPECT_TRUE(lmsim::strip_monitor_timestamp(&line));
  EXPECT_EQ(line, "x");
}

TEST(TelemetryCsv, LogErrors) {
  auto err = [](const std::string& text) {
    try {
      lmsim::parse_telemetry_log(text, "t.log");
    } catch (const lmsim::SimError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string h = std::string(LM_TELEMETRY_HEADER) + "\n";
  EXPECT_NE(err("no header here\n").find("t.log: no telemetry header"), std::string::npos);
  EXPECT_NE(err(h + "100,0,0,0,0,-,none,IDLE,0,0,0,0,0,CC\n50,0,0,0,0,-,none,IDLE,0,0,0,0,0,CC\n")
                .find("t.log:3:1: time goes backwards"),
            std::string::npos);
  EXPECT_NE(err(h + "100,0,0,0,0,-,none,IDLE,0,0,0,0\n").find("t.log:2:1: expected 14 fields"), std::string::npos);
  // A header without one of the contract's columns: the line and the column's name.
  EXPECT_EQ(err("# kp=1\nt_ms,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,seen,err,u,pwm_l,pwm_r,dir\n"),
            "t.log:2: the telemetry header lacks the column 'state'");
}

TEST(TelemetryCsv, ColumnNamesComeFromTheContract) {
  EXPECT_EQ(lmsim::telemetry_column_name(lm::TelemetryColumn::TMs), "t_ms");
  EXPECT_EQ(lmsim::telemetry_column_name(lm::TelemetryColumn::DistMm), "dist_mm");
  EXPECT_EQ(lmsim::telemetry_column_name(lm::TelemetryColumn::State), "state");
  EXPECT_EQ(lmsim::telemetry_column_name(lm::TelemetryColumn::Dir), "dir");
  const lmsim::TelemetryLayout& c = lmsim::TelemetryLayout::contract();
  EXPECT_EQ(c.fields(), lm::kTelemetryColumns);
  EXPECT_EQ(c.field(lm::TelemetryColumn::State), 7u);
}

TEST(TelemetryCsv, HeaderLinesAndOtherLines) {
  struct Case {
    const char* line;
    bool header;
  };
  const Case cases[] = {
      {LM_TELEMETRY_HEADER, true},
      {LM_TELEMETRY_HEADER "\r", true},
      {"dir,pwm_r,pwm_l,u,err,seen,state,dist_mm,echo_us,filt_r,filt_l,raw_r,raw_l,t_ms", true},  // any order
      {"t_ms,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,seen,err,u,pwm_l,pwm_r,dir", true},  // lacks state, still one
      {LM_TELEMETRY_HEADER ",vbat_mv", true},
      {"t_ms,ir_left_mv,ir_right_mv,distance_cm", false},  // a waveform
      {"t_ms,ir_left_mv,ir_right_mv,distance_cm,serial", false},
      {"551,143,143,143,143,5828,1000,IDLE,0,0,0,0,0,CC", false},
      {"# t_ms=1", false},
      {"OK stream on", false},
      {"", false},
  };
  for (const Case& c : cases) EXPECT_EQ(lmsim::is_telemetry_header(c.line), c.header) << c.line;
}

TEST(TelemetryCsv, RowsAreLinesWhoseTimeStartsWithADigit) {
  lmsim::TelemetryLayout state_first;
  ASSERT_TRUE(lmsim::TelemetryLayout::from_header(
      "state,t_ms,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,seen,err,u,pwm_l,pwm_r,dir", &state_first));
  EXPECT_TRUE(lmsim::looks_like_telemetry_row("551,143,143,143,143,5828,1000,IDLE,0,0,0,0,0,CC"));
  EXPECT_TRUE(lmsim::looks_like_telemetry_row("100,0,0"));  // truncated: still a row, to report
  EXPECT_FALSE(lmsim::looks_like_telemetry_row("OK base_pwm=100"));
  EXPECT_FALSE(lmsim::looks_like_telemetry_row("# kp=1"));
  EXPECT_FALSE(lmsim::looks_like_telemetry_row(""));
  EXPECT_TRUE(lmsim::looks_like_telemetry_row("IDLE,551,143,143,143,143,5828,1000,0,0,0,0,0,CC", state_first));
  EXPECT_FALSE(lmsim::looks_like_telemetry_row("IDLE,551,143,143,143,143,5828,1000,0,0,0,0,0,CC"));
}

// The firmware's header says where each column is: another order, and a
// column the contract does not know, still read by name.
TEST(TelemetryCsv, RowsLaidOutAsTheirHeader) {
  lmsim::TelemetryLayout l;
  std::string missing;
  ASSERT_TRUE(lmsim::TelemetryLayout::from_header(
      "state,dir,t_ms,vbat_mv,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,seen,err,u,pwm_l,pwm_r", &l, &missing));
  EXPECT_EQ(l.fields(), 15u);
  EXPECT_EQ(l.field(lm::TelemetryColumn::State), 0u);
  EXPECT_EQ(l.field(lm::TelemetryColumn::TMs), 2u);
  lmsim::TelemetryRow r;
  ASSERT_TRUE(lmsim::parse_telemetry_row("SEARCH,RF,2401,7400,347,143,347,143,876,150,1,151,-12,100,100", &r, nullptr,
                                         nullptr, l));
  EXPECT_EQ(r.state, lm::RunState::Search);
  EXPECT_EQ(r.t_ms, 2401u);
  EXPECT_EQ(r.raw_l, 347);
  EXPECT_EQ(r.dist, "150");
  EXPECT_EQ(r.signed_left(), -100);
  std::string why;
  int col = 0;
  EXPECT_FALSE(lmsim::parse_telemetry_row("DANCE,RF,2401,7400,347,143,347,143,876,150,1,151,-12,100,100", &r, &why,
                                          &col, l));
  EXPECT_EQ(col, 1) << why;  // the column of the line, not of the contract
  EXPECT_FALSE(lmsim::TelemetryLayout::from_header("t_ms,raw_l,raw_r", &l, &missing));
  EXPECT_EQ(missing, "filt_l");
}

TEST(TelemetryCsv, LogReadByItsHeadersNames) {
  const std::string text =
      "# tick_ms=50\n"
      "state,t_ms,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,seen,err,u,pwm_l,pwm_r,dir\n"
      "FOLLOW,601,143,143,143,143,5828,1000,0,0,0,150,150,FF\n";
  const lmsim::TelemetryLog log = lmsim::parse_telemetry_log(text, "t.log");
  ASSERT_EQ(log.rows.size(), 1u);
  EXPECT_EQ(log.rows[0].state, lm::RunState::Follow);
  EXPECT_EQ(log.rows[0].t_ms, 601u);
  EXPECT_TRUE(lmsim::looks_like_telemetry_log(text));
}

}  // namespace
