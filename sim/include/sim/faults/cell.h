// One cell of the failure-injection matrix (lmsim faults, docs/faults.md): a
// unit, what goes wrong with it, and when (FOLLOW or AVOID); and what the
// firmware made of it. The full matrix has every unit's every mode in both
// phases; the quick one a subset for the test suite.
//
//   for (const lmsim::faults::Cell& c : lmsim::faults::matrix(false))
//     std::cout << lmsim::faults::unit_name(c.unit) << " " << lmsim::faults::mode_name(c.mode) << "\n";
//   nlohmann::json j = lmsim::faults::cell_json(result);   // {"unit": "ir_left", "mode": "stuck", ...}
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lmsim::faults {

enum class Unit { IrLeft, IrRight, Sonar, MotorLeft, MotorRight, Battery, Mcu, Serial };
enum class Mode {
  Off, Stuck, Garbage, Intermittent, Wrong, Slow,  // sensors
  Stalled, Weak, Slip,                             // motors
  Sag, Brownout,                                   // battery
  Hang, Reset,                                     // MCU
  Flood,                                           // serial line
};
enum class During { Follow, Avoid };
enum class Outcome { Completed, Stopped, Unsafe };

struct Cell {
  Unit unit;
  Mode mode;
  During during;
};

struct CellResult {
  Cell cell;
  Outcome outcome = Outcome::Unsafe;
  std::optional<double> detected_ms;  // injection to the firmware's fault line (or boot line after a reset)
  std::optional<double> stopped_ms;   // injection to both PWMs 0 for good
  std::optional<double> injected_s;   // simulated time since `go`; none: the phase never came
  std::string message;                // the firmware's line, and why a cell is unsafe
};

const char* unit_name(Unit u);
const char* mode_name(Mode m);
const char* during_name(During d);
const char* outcome_name(Outcome o);
bool is_ir(Unit u);
bool is_motor(Unit u);
// A mode a working sensor never shows (the robot must not drive on it for 2 s).
bool known_bad(const Cell& c);

// Every unit's modes, each in FOLLOW and in AVOID; quick: a subset for the
// test suite, which asserts that tuned has no unsafe cell in it: the sensor,
// battery, MCU and serial faults the firmware handles (the motor faults, which
// it cannot see, are in the full matrix only; docs/faults.md).
std::vector<Cell> matrix(bool quick);

nlohmann::json cell_json(const CellResult& r);
CellResult cell_from_json(const nlohmann::json& j);  // throws on a malformed cell

}  // namespace lmsim::faults
