#include "sim/faults/cell.h"

#include <stdexcept>

namespace lmsim::faults {
namespace {

template <typename E, size_t N>
E from_name(const std::string& s, const char* (*name)(E), const E (&all)[N], const char* what) {
  for (E e : all)
    if (s == name(e)) return e;
  throw std::runtime_error(std::string("unknown ") + what + " '" + s + "'");
}

constexpr Unit kUnits[] = {Unit::IrLeft, Unit::IrRight, Unit::Sonar, Unit::MotorLeft, Unit::MotorRight,
                           Unit::Battery, Unit::Mcu, Unit::Serial};
constexpr Mode kModes[] = {Mode::Off, Mode::Stuck, Mode::Garbage, Mode::Intermittent, Mode::Wrong,
                           Mode::Slow, Mode::Stalled, Mode::Weak, Mode::Slip, Mode::Sag,
                           Mode::Brownout, Mode::Hang, Mode::Reset, Mode::Flood};
constexpr During kDurings[] = {During::Follow, During::Avoid};
constexpr Outcome kOutcomes[] = {Outcome::Completed, Outcome::Stopped, Outcome::Unsafe};

std::vector<Mode> modes_of(Unit u) {
  switch (u) {
    case Unit::IrLeft:
    case Unit::IrRight: return {Mode::Off, Mode::Stuck, Mode::Garbage, Mode::Intermittent, Mode::Wrong};
    case Unit::Sonar: return {Mode::Off, Mode::Stuck, Mode::Wrong, Mode::Intermittent, Mode::Slow};
    case Unit::MotorLeft:
    case Unit::MotorRight: return {Mode::Stalled, Mode::Weak, Mode::Slip};
    case Unit::Battery: return {Mode::Sag, Mode::Brownout};
    case Unit::Mcu: return {Mode::Hang, Mode::Reset};
    case Unit::Serial: return {Mode::Flood};
  }
  return {};
}

nlohmann::json optional_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }
std::optional<double> optional_of(const nlohmann::json& j) {
  return j.is_null() ? std::nullopt : std::optional<double>(j.get<double>());
}

}  // namespace

const char* unit_name(Unit u) {
  switch (u) {
    case Unit::IrLeft: return "ir_left";
    case Unit::IrRight: return "ir_right";
    case Unit::Sonar: return "sonar";
    case Unit::MotorLeft: return "motor_left";
    case Unit::MotorRight: return "motor_right";
    case Unit::Battery: return "battery";
    case Unit::Mcu: return "mcu";
    case Unit::Serial: return "serial";
  }
  return "?";
}

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::Off: return "off";
    case Mode::Stuck: return "stuck";
    case Mode::Garbage: return "garbage";
    case Mode::Intermittent: return "intermittent";
    case Mode::Wrong: return "wrong";
    case Mode::Slow: return "slow";
    case Mode::Stalled: return "stalled";
    case Mode::Weak: return "weak";
    case Mode::Slip: return "slip";
    case Mode::Sag: return "sag";
    case Mode::Brownout: return "brownout";
    case Mode::Hang: return "hang";
    case Mode::Reset: return "reset";
    case Mode::Flood: return "flood";
  }
  return "?";
}

const char* during_name(During d) { return d == During::Follow ? "FOLLOW" : "AVOID"; }

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::Completed: return "completed";
    case Outcome::Stopped: return "stopped";
    case Outcome::Unsafe: return "unsafe";
  }
  return "?";
}

bool is_ir(Unit u) { return u == Unit::IrLeft || u == Unit::IrRight; }
bool is_motor(Unit u) { return u == Unit::MotorLeft || u == Unit::MotorRight; }

bool known_bad(const Cell& c) {
  if (is_ir(c.unit)) return c.mode == Mode::Off || c.mode == Mode::Stuck || c.mode == Mode::Garbage;
  if (c.unit == Unit::Sonar) return c.mode == Mode::Off || c.mode == Mode::Stuck;
  return false;
}

std::vector<Cell> matrix(bool quick) {
  if (quick)
    return {{Unit::IrLeft, Mode::Off, During::Follow},     {Unit::IrRight, Mode::Garbage, During::Follow},
            {Unit::Sonar, Mode::Stuck, During::Follow},    {Unit::Sonar, Mode::Wrong, During::Avoid},
            {Unit::IrRight, Mode::Stuck, During::Follow},  {Unit::Battery, Mode::Brownout, During::Follow},
            {Unit::Mcu, Mode::Hang, During::Avoid},        {Unit::Serial, Mode::Flood, During::Follow}};
  std::vector<Cell> cells;
  for (Unit u : kUnits)
    for (Mode m : modes_of(u))
      for (During d : kDurings) cells.push_back(Cell{u, m, d});
  return cells;
}

nlohmann::json cell_json(const CellResult& r) {
  return {{"unit", unit_name(r.cell.unit)},
          {"mode", mode_name(r.cell.mode)},
          {"during", during_name(r.cell.during)},
          {"outcome", outcome_name(r.outcome)},
          {"detected_ms", optional_json(r.detected_ms)},
          {"stopped_ms", optional_json(r.stopped_ms)},
          {"injected_s", optional_json(r.injected_s)},
          {"message", r.message}};
}

CellResult cell_from_json(const nlohmann::json& j) {
  CellResult r;
  r.cell.unit = from_name(j.at("unit").get<std::string>(), unit_name, kUnits, "unit");
  r.cell.mode = from_name(j.at("mode").get<std::string>(), mode_name, kModes, "mode");
  r.cell.during = from_name(j.at("during").get<std::string>(), during_name, kDurings, "phase");
  r.outcome = from_name(j.at("outcome").get<std::string>(), outcome_name, kOutcomes, "outcome");
  r.detected_ms = optional_of(j.at("detected_ms"));
  r.stopped_ms = optional_of(j.at("stopped_ms"));
  r.injected_s = optional_of(j.at("injected_s"));
  r.message = j.at("message").get<std::string>();
  return r;
}

}  // namespace lmsim::faults
