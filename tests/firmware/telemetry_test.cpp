#include "telemetry.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

std::string header() {
  char buf[112];
  lm::Text t(buf, sizeof buf);
  lm::telemetry_header(t);
  return std::string(t.c_str(), t.size());
}

// A running robot in FOLLOW, line seen, no ping this tick: each case changes
// only what it is about.
lm::PilotOutputs following() {
  lm::PilotOutputs p{};
  p.left_filtered = 412;
  p.right_filtered = 160;
  p.range = {lm::RangeStatus::Ok, 1234};
  p.line = {};
  p.line.seen = true;
  p.line.error_permille = 371;
  p.u_pwm = -37;
  p.state = lm::State::Follow;
  p.shown = lm::RunState::Follow;
  p.command = {113, 187, false};
  return p;
}

std::string row(const lm::PilotOutputs& p, const std::vector<lm::EchoSample>& echoes = {},
                uint32_t t_ms = 2450, uint16_t raw_l = 415, uint16_t raw_r = 158) {
  char buf[112];
  lm::Text t(buf, sizeof buf);
  lm::telemetry_row(t, t_ms, raw_l, raw_r, p, echoes.data(), static_cast<uint8_t>(echoes.size()), 34321);
  EXPECT_FALSE(t.overflowed());
  return std::string(t.c_str(), t.size());
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (char c : line) {
    if (c == '\r') continue;  // rows end in CRLF
    if (c == ',' || c == '\n') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  return cells;
}

TEST(Telemetry, HeaderNamesTheDocumentedColumns) {
  EXPECT_EQ(header(), "t_ms,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,state,seen,err,u,pwm_l,pwm_r,dir\r\n");
}

TEST(Telemetry, RowHasOneCellPerHeaderColumn) {
  EXPECT_EQ(split(row(following())).size(), split(header()).size());
  EXPECT_EQ(split(row(following(), {{lm::EchoStatus::Ok, 900}, {lm::EchoStatus::NoEcho, 0}})).size(),
            split(header()).size());
}

TEST(Telemetry, FollowingRow) {
  EXPECT_EQ(row(following()), "2450,415,158,412,160,-,1234,FOLLOW,1,371,-37,113,187,FF\r\n");
}

TEST(Telemetry, EchoCellListsEveryPingOfTheTick) {
  struct Case {
    std::vector<lm::EchoSample> echoes;
    const char* cell;
  };
  const std::vector<Case> cases = {
      {{}, "-"},
      {{{lm::EchoStatus::Ok, 876}}, "876"},
      {{{lm::EchoStatus::Ok, 876}, {lm::EchoStatus::Ok, 901}}, "876;901"},
      {{{lm::EchoStatus::NoEcho, 0}}, "none"},
      {{{lm::EchoStatus::NoResponse, 0}}, "noresp"},
      {{{lm::EchoStatus::StuckHigh, 0}}, "stuck"},
      {{{lm::EchoStatus::Ok, 25000}, {lm::EchoStatus::NoEcho, 0}, {lm::EchoStatus::StuckHigh, 0}}, "25000;none;stuck"},
  };
  for (const Case& c : cases) EXPECT_EQ(split(row(following(), c.echoes))[5], c.cell);
}

TEST(Telemetry, DistanceCellNamesEveryRangeStatus) {
  struct Case {
    lm::Range range;
    const char* cell;
  };
  const std::vector<Case> cases = {
      {{lm::RangeStatus::Ok, 20}, "20"},     {{lm::RangeStatus::Ok, 4000}, "4000"},
      {{lm::RangeStatus::TooClose, 0}, "<20"}, {{lm::RangeStatus::TooFar, 0}, ">4000"},
      {{lm::RangeStatus::NoEcho, 0}, "none"}, {{lm::RangeStatus::Fault, 0}, "fault"},
  };
  for (const Case& c : cases) {
    lm::PilotOutputs p = following();
    p.range = c.range;
    EXPECT_EQ(split(row(p))[6], c.cell);
  }
}

TEST(Telemetry, DistanceCellGivesEachPingOfTheTickAsTheFirmwareConvertsIt) {
  // 34321 cm/s (20 degC): 1166 us -> 200 mm; 100 us -> < 2 cm; no echo; stuck.
  const std::vector<lm::EchoSample> echoes = {{lm::EchoStatus::Ok, 1166},
                                              {lm::EchoStatus::Ok, 100},
                                              {lm::EchoStatus::NoEcho, 0},
                                              {lm::EchoStatus::StuckHigh, 0}};
  EXPECT_EQ(split(row(following(), {echoes[0]}))[6], "200");
  EXPECT_EQ(split(row(following(), {echoes[0], echoes[1], echoes[2]}))[6], "200;<20;none");
  EXPECT_EQ(split(row(following(), {echoes[3]}))[6], "fault");
}

TEST(Telemetry, StateCellIsIdleWhenStopped) {
  struct Case {
    lm::State state;
    bool running;
    const char* cell;
  };
  const std::vector<Case> cases = {
      {lm::State::Follow, true, "FOLLOW"},   {lm::State::Detect, true, "DETECT"},
      {lm::State::Avoid, true, "AVOID"},     {lm::State::Recover, true, "RECOVER"},
      {lm::State::Search, true, "SEARCH"},   {lm::State::Follow, false, "IDLE"},
      {lm::State::Search, false, "IDLE"},
  };
  for (const Case& c : cases) {
    lm::PilotOutputs p = following();
    p.state = c.state;
    p.shown = lm::run_state(c.state, c.running);
    EXPECT_EQ(split(row(p))[7], c.cell);
  }
  // `cal auto` and `tune` show their own names, whatever the FSM's state.
  for (const lm::RunState shown : {lm::RunState::Cal, lm::RunState::Tune}) {
    lm::PilotOutputs p = following();
    p.shown = shown;
    EXPECT_EQ(split(row(p))[7], lm::run_state_text(shown));
  }
}

// pwm_l, pwm_r are duties 0..255; dir says which way: a reversing wheel shows
// its duty and R, a brake shows 255 (both L298N inputs driven) and B.
TEST(Telemetry, DutyAndDirectionPerWheel) {
  struct Case {
    lm::MotorCommand command;
    const char* pwm_l;
    const char* pwm_r;
    const char* dir;
  };
  const std::vector<Case> cases = {
      {{150, 150, false}, "150", "150", "FF"},
      {{-100, 100, false}, "100", "100", "RF"},
      {{100, -100, false}, "100", "100", "FR"},
      {{0, 0, false}, "0", "0", "CC"},
      {{0, 255, false}, "0", "255", "CF"},
      {{0, 0, true}, "255", "255", "BB"},
      {{-255, -255, false}, "255", "255", "RR"},
  };
  for (const Case& c : cases) {
    lm::PilotOutputs p = following();
    p.command = c.command;
    const std::vector<std::string> cells = split(row(p));
    EXPECT_EQ(cells[11], c.pwm_l);
    EXPECT_EQ(cells[12], c.pwm_r);
    EXPECT_EQ(cells[13], c.dir);
  }
}

TEST(Telemetry, SignedErrorAndOutput) {
  lm::PilotOutputs p = following();
  p.line.seen = false;
  p.line.error_permille = -1000;
  p.u_pwm = 255;
  const std::vector<std::string> cells = split(row(p));
  EXPECT_EQ(cells[8], "0");
  EXPECT_EQ(cells[9], "-1000");
  EXPECT_EQ(cells[10], "255");
}

// Every field at its widest fits the tick's 112-byte buffer (app.cpp), with
// two pings (hal::kEchoPerTick) in the tick.
TEST(Telemetry, WidestRowFitsTheTicksBuffer) {
  lm::PilotOutputs p = following();
  p.left_filtered = p.right_filtered = 1023;
  p.range = {lm::RangeStatus::Ok, 4000};
  p.state = lm::State::Recover;
  p.shown = lm::RunState::Recover;
  p.line.error_permille = -1000;
  p.u_pwm = -255;
  p.command = {-255, -255, false};
  const std::vector<lm::EchoSample> echoes(2, lm::EchoSample{lm::EchoStatus::Ok, 25000});
  const std::string r = row(p, echoes, 4294967295u, 1023, 1023);
  EXPECT_EQ(r, "4294967295,1023,1023,1023,1023,25000;25000,>4000;>4000,RECOVER,1,-1000,-255,255,255,RR\r\n");
  EXPECT_LT(r.size() + 1, 112u);
}

}  // namespace
