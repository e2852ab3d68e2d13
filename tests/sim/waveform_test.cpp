#include "sim/waveform.h"

#include <gtest/gtest.h>

#include "sim/error.h"

namespace {

std::string error_of(const std::string& text) {
  try {
    lmsim::parse_waveform(text, "w.csv");
  } catch (const lmsim::SimError& e) {
    return e.what();
  }
  return "";
}

TEST(Waveform, ParsesColumnsByNameWithCommentsAndQuotes) {
  const lmsim::Waveform w = lmsim::parse_waveform(
      "# comment\n\nserial,distance_cm,t_ms,ir_right_mv,ir_left_mv\n"
      "go,none,0,700,3900\n"
      "\"set kp 5, really\",35.5,100,800,1700\n"
      ",,200,700,700\n"
      "  # indented comment\n"
      ",stuck,300,1,2\n"
      ",silent,400,1,2\n",
      "w.csv");
  ASSERT_EQ(w.rows.size(), 5u);
  EXPECT_EQ(w.rows[0].serial, "go");
  EXPECT_EQ(w.rows[0].echo, lmsim::WaveformRow::Echo::None);
  EXPECT_DOUBLE_EQ(w.rows[0].ir_left_mv, 3900);
  EXPECT_EQ(w.rows[1].serial, "set kp 5, really");
  EXPECT_EQ(w.rows[1].echo, lmsim::WaveformRow::Echo::Distance);
  EXPECT_DOUBLE_EQ(w.rows[1].distance_cm, 35.5);
  EXPECT_EQ(w.rows[2].echo, lmsim::WaveformRow::Echo::None);  // empty = no echo
  EXPECT_EQ(w.rows[3].echo, lmsim::WaveformRow::Echo::Stuck);
  EXPECT_EQ(w.rows[4].echo, lmsim::WaveformRow::Echo::Silent);
  EXPECT_EQ(w.rows[1].line, 5);
}

TEST(Waveform, TheLastSerialColumnMayBeLeftOutOnARow) {
  const lmsim::Waveform w = lmsim::parse_waveform(
      "t_ms,ir_left_mv,ir_right_mv,distance_cm,serial\n0,1700,700,none\n500,1700,700,none,go\n900,1700,700,20,\n",
      "w.csv");
  ASSERT_EQ(w.rows.size(), 3u);
  EXPECT_EQ(w.rows[0].serial, "");
  EXPECT_EQ(w.rows[1].serial, "go");
  EXPECT_EQ(w.rows[2].serial, "");
  // Only serial, and only when it is the last column: two fields short is still truncated.
  EXPECT_EQ(error_of("t_ms,ir_left_mv,ir_right_mv,distance_cm,serial\n0,1700,700\n"),
            "w.csv:2:11: truncated line: 3 of 5 fields");
  EXPECT_EQ(error_of("t_ms,serial,ir_left_mv,ir_right_mv,distance_cm\n0,,1700,700\n"),
            "w.csv:2:12: truncated line: 4 of 5 fields");
}

TEST(Waveform, ZeroOrderHold) {
  const lmsim::Waveform w =
      lmsim::parse_waveform("t_ms,ir_left_mv,ir_right_mv,distance_cm\n0,1,1,none\n100,2,2,none\n100,3,3,none\n", "w");
  EXPECT_DOUBLE_EQ(w.at(-5).ir_left_mv, 1);
  EXPECT_DOUBLE_EQ(w.at(99.9).ir_left_mv, 1);
  EXPECT_DOUBLE_EQ(w.at(100).ir_left_mv, 3);  // the last row of equal times wins
  EXPECT_DOUBLE_EQ(w.at(1e6).ir_left_mv, 3);
  EXPECT_DOUBLE_EQ(w.end_ms(), 100);
}

TEST(Waveform, ErrorsNameFileLineAndColumn) {
  struct Case { const char* text; const char* message; };
  const Case cases[] = {
      {"t_ms,ir_left_mv,ir_right_mv,distance_cm,bogus\n", "w.csv:1:41: unknown column 'bogus'"},
      {"t_ms,ir_left_mv,distance_cm\n0,1,2\n", "w.csv:1:1: missing column 'ir_right_mv'"},
      {"t_ms,t_ms,ir_left_mv,ir_right_mv,distance_cm\n", "w.csv:1:6: column 't_ms' appears twice"},
      {"t_ms,ir_left_mv,ir_right_mv,distance_cm\n0,abc,1,none\n", "w.csv:2:3: ir_left_mv 'abc' is not a number"},
      {"t_ms,ir_left_mv,ir_right_mv,distance_cm\n0,1,6000,none\n", "w.csv:2:5: ir_right_mv 6000 is outside 0..5000"},
      {"t_ms,ir_left_mv,ir_right_mv,distance_cm\n0,1,1,far\n", "w.csv:2:7: distance_cm 'far' is not a number"},
      {"t_ms,ir_left_mv,ir_right_mv,distance_cm\n0,1,1,-3\n", "w.csv:2:7: distance_cm -3 is outside"},
      {"t_ms,ir_left_mv,ir_right_mv,distance_cm\n10,1,1,none\n5,1,1,none\n", "w.csv:3:1: time goes backwards"},
      {"t_ms,ir_left_mv,ir_right_mv,distance_cm\n10,1,1\n", "w.csv:2:7: truncated line: 3 of 4 fields"},
      {"t_ms,ir_left_mv,ir_right_mv,distance_cm\n10,1,1,none,extra\n", "w.csv:2:13: more fields than the header"},
      {"t_ms,ir_left_mv,ir_right_mv,distance_cm,serial\n0,1,1,none,\"unterminated\n", "w.csv:2:12: unterminated quote"},
      {"# only comments\n", "w.csv:1: no header line"},
      {"t_ms,ir_left_mv,ir_right_mv,distance_cm\n", "w.csv:1: no data rows"},
      {"t_ms,ir_left_mv,ir_right_mv,distance_cm\nnan,1,1,none\n", "w.csv:2:1: t_ms 'nan' is not a number"},
      // issue 14: a row at t_ms=1e9 ran for minutes with memory growing
      {"t_ms,ir_left_mv,ir_right_mv,distance_cm\n0,1,1,none\n1e9,1,1,none\n",
       "w.csv:3:1: t_ms 1e9 is outside 0..3600000 (a replay covers at most 1 h)"},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(c.text);
    EXPECT_NE(e.find(c.message), std::string::npos) << "got: " << e << "\nwanted: " << c.message;
  }
}

TEST(Waveform, TheLastRowMayBeAnHourIn) {
  EXPECT_EQ(error_of("t_ms,ir_left_mv,ir_right_mv,distance_cm\n0,1,1,none\n3600000,1,1,none\n"), "");
}

TEST(Waveform, SplitCsvQuotes) {
  std::vector<std::string> f;
  std::vector<int> at;
  ASSERT_TRUE(lmsim::split_csv("a,\"b,c\",\"d\"\"e\",", &f, &at));
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[1], "b,c");
  EXPECT_EQ(f[2], "d\"e");
  EXPECT_EQ(f[3], "");
  EXPECT_EQ(at[1], 3);
  EXPECT_FALSE(lmsim::split_csv("\"open", &f, &at));
}

TEST(Waveform, MissingFile) {
  EXPECT_THROW(lmsim::read_waveform("/nonexistent/w.csv"), lmsim::SimError);
}

}  // namespace
