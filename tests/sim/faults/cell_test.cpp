#include "sim/faults/cell.h"

#include <gtest/gtest.h>

#include <set>
#include <tuple>

namespace {

using namespace lmsim::faults;

// The full matrix: every unit's modes in both phases, no cell twice.
TEST(FaultCell, FullMatrixHasEveryModeInBothPhases) {
  const std::vector<Cell> cells = matrix(false);
  EXPECT_EQ(cells.size(), 2u * (5 + 5 + 5 + 3 + 3 + 2 + 2 + 1));
  std::set<std::tuple<Unit, Mode, During>> seen;
  for (const Cell& c : cells) EXPECT_TRUE(seen.insert({c.unit, c.mode, c.during}).second) << unit_name(c.unit);
  EXPECT_TRUE(seen.count({Unit::Sonar, Mode::Slow, During::Avoid}));
  EXPECT_TRUE(seen.count({Unit::Serial, Mode::Flood, During::Follow}));
}

TEST(FaultCell, QuickMatrixIsPartOfTheFull) {
  const std::vector<Cell> full = matrix(false), quick = matrix(true);
  EXPECT_LT(quick.size(), full.size() / 4);
  for (const Cell& q : quick) {
    bool found = false;
    for (const Cell& f : full) found |= f.unit == q.unit && f.mode == q.mode && f.during == q.during;
    EXPECT_TRUE(found) << unit_name(q.unit) << " " << mode_name(q.mode);
  }
}

// Modes a working sensor never shows: the robot must not drive on for 2 s.
TEST(FaultCell, KnownBadModes) {
  const struct { Cell c; bool bad; } rows[] = {
      {{Unit::IrLeft, Mode::Off, During::Follow}, true},   {{Unit::IrRight, Mode::Stuck, During::Avoid}, true},
      {{Unit::IrLeft, Mode::Garbage, During::Follow}, true}, {{Unit::IrLeft, Mode::Wrong, During::Follow}, false},
      {{Unit::IrLeft, Mode::Intermittent, During::Follow}, false}, {{Unit::Sonar, Mode::Stuck, During::Follow}, true},
      {{Unit::Sonar, Mode::Slow, During::Follow}, false},  {{Unit::MotorLeft, Mode::Stalled, During::Follow}, false},
  };
  for (const auto& r : rows) EXPECT_EQ(known_bad(r.c), r.bad) << unit_name(r.c.unit) << " " << mode_name(r.c.mode);
}

TEST(FaultCell, JsonRoundTripKeepsNulls) {
  CellResult r;
  r.cell = {Unit::MotorRight, Mode::Weak, During::Avoid};
  r.outcome = Outcome::Stopped;
  r.stopped_ms = 250;
  r.message = "# fault: sonar not answering, stopped";
  const nlohmann::json j = cell_json(r);
  EXPECT_EQ(j.at("unit"), "motor_right");
  EXPECT_EQ(j.at("mode"), "weak");
  EXPECT_EQ(j.at("during"), "AVOID");
  EXPECT_EQ(j.at("outcome"), "stopped");
  EXPECT_TRUE(j.at("detected_ms").is_null());
  EXPECT_EQ(j.at("stopped_ms"), 250);
  const CellResult back = cell_from_json(j);
  EXPECT_EQ(back.cell.unit, Unit::MotorRight);
  EXPECT_EQ(back.outcome, Outcome::Stopped);
  EXPECT_FALSE(back.detected_ms.has_value());
  EXPECT_EQ(back.message, r.message);
  nlohmann::json bad = j;
  bad["mode"] = "melted";
  EXPECT_THROW(cell_from_json(bad), std::exception);
}

}  // namespace
