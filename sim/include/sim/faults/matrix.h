// Runs the failure-injection matrix on the twin: per configuration the robot
// is calibrated once (twin::calibrate_robot) and every cell boots from that
// saved record, on the paper track, one process per cell (--jobs).
//
//   lmsim::faults::MatrixOptions o;
//   o.elf = "build/avr/bin/linemaster.elf";
//   o.quick = true;
//   lmsim::faults::MatrixResult m = lmsim::faults::run_matrix(o);
//   for (const lmsim::faults::ConfigCells& c : m.configs) c.config, c.cells ...
#pragma once
#include <stdint.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sim/faults/cell.h"
#include "sim/twin/twin.h"

namespace lmsim::faults {

struct MatrixOptions {
  std::string elf;
  std::string track = "paper";
  std::vector<std::string> configs = {"tuned", "paper"};
  bool quick = false;
  std::vector<Cell> only;  // run these cells only (parse_cell); empty: the matrix
  std::string runs_dir;    // write each cell's run (telemetry.log, path.csv, path.png) under DIR/<cell>/
  int jobs = 1;
  uint32_t seed = 1;
  std::function<void(size_t done, size_t total)> on_done;
};

struct ConfigCells {
  std::string config;
  std::string baseline;  // the same run with no fault: how it ended
  std::vector<CellResult> cells;
};

struct MatrixResult {
  std::vector<ConfigCells> configs;  // in the order asked
  double wall_s = 0;
};

// One cell on a calibrated robot (base.eeprom set); runs_dir: write its run there.
CellResult run_cell(const twin::TwinOptions& base, const Cell& cell, uint32_t hang_byte_address,
                    const std::string& runs_dir = "");

// "motor_left:stalled:FOLLOW" -> the cell; throws SimError naming the part that is not a cell's.
Cell parse_cell(const std::string& text);
std::string cell_id(const Cell& c);  // "motor_left-stalled-FOLLOW", a folder name

// Throws SimError when the firmware lacks the exit loop a hang needs, or a robot cannot be calibrated.
MatrixResult run_matrix(const MatrixOptions& opt);

nlohmann::json matrix_json(const MatrixResult& m);  // {"tuned": [cell, ...], "paper": [...]}

}  // namespace lmsim::faults
