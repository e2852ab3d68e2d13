#include "sim/faults/matrix.h"

#include <errno.h>
#include <sys/stat.h>

#include <chrono>

#include "sim/elf_symbols.h"
#include "sim/error.h"
#include "sim/experiment/process_pool.h"
#include "sim/faults/judge.h"
#include "sim/twin/report.h"

namespace lmsim::faults {

std::string cell_id(const Cell& c) {
  return std::string(unit_name(c.unit)) + "-" + mode_name(c.mode) + "-" + during_name(c.during);
}

Cell parse_cell(const std::string& text) {
  const size_t a = text.find(':'), b = a == std::string::npos ? a : text.find(':', a + 1);
  if (b == std::string::npos)
    throw SimError("--cell " + text + ": expected UNIT:MODE:DURING, for example motor_left:stalled:FOLLOW");
  const std::string unit = text.substr(0, a), mode = text.substr(a + 1, b - a - 1), during = text.substr(b + 1);
  bool unit_seen = false, mode_seen = false;
  std::string modes;
  for (const Cell& c : matrix(false)) {
    if (unit != unit_name(c.unit)) continue;
    unit_seen = true;
    if (c.during == During::Follow) modes += std::string(modes.empty() ? "" : ", ") + mode_name(c.mode);
    if (mode != mode_name(c.mode)) continue;
    mode_seen = true;
    if (during == during_name(c.during)) return c;
  }
  if (!unit_seen)
    throw SimError("--cell " + text + ": no unit '" + unit +
                   "' (expected ir_left, ir_right, sonar, motor_left, motor_right, battery, mcu or serial)");
  if (!mode_seen) throw SimError("--cell " + text + ": " + unit + " has no mode '" + mode + "' (it has " + modes + ")");
  throw SimError("--cell " + text + ": no phase '" + during + "' (expected FOLLOW or AVOID)");
}

CellResult run_cell(const twin::TwinOptions& base, const Cell& cell, uint32_t hang_byte_address,
                    const std::string& runs_dir) {
  twin::TwinOptions o = base;
  Injector injector(cell, o.seed, hang_byte_address);
  Observer observer;
  o.keep_trace = true;
  o.hooks.step = [&](Board& b, twin::WorldStep& s) {
    injector.step(b, s);
    observer.step(b, s, injector.injected_t_s());
  };
  o.hooks.drive = [&](WheelCommand& c) { injector.drive(c); };
  o.hooks.ping = [&](Hcsr04::Response& r) { injector.ping(r); };
  o.hooks.end = [&](Board& b) {
    injector.detach();
    observer.end(b);
  };
  const twin::TwinResult run = twin::run_twin(o);
  if (!runs_dir.empty()) twin::write_twin_outputs(runs_dir + "/" + cell_id(cell), run, o.track);
  return judge(cell, run, injector, observer.seen(), base.eeprom);
}

MatrixResult run_matrix(const MatrixOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  const std::optional<uint32_t> hang = elf_symbol(opt.elf, "__stop_program");
  if (!hang) throw SimError(opt.elf + ": no __stop_program symbol (avr-libc's exit loop), which the mcu hang cells jump to");
  const std::vector<Cell> cells = opt.only.empty() ? matrix(opt.quick) : opt.only;
  if (!opt.runs_dir.empty() && mkdir(opt.runs_dir.c_str(), 0755) != 0 && errno != EEXIST)
    throw SimError(opt.runs_dir + ": cannot create the folder for the cells' runs");
  std::vector<twin::TwinOptions> bases;
  for (const std::string& config : opt.configs) {
    twin::TwinOptions o;
    o.elf = opt.elf;
    o.track = opt.track;
    o.config = config;
    o.seed = opt.seed;
    o.eeprom = twin::calibrate_robot(o).eeprom;
    o.keep_trace = false;
    bases.push_back(o);
  }
  const size_t n = cells.size() * bases.size() + bases.size();  // the last ones: each configuration with no fault
  experiment::PoolOptions pool{opt.jobs, opt.on_done};
  const std::vector<std::string> out = experiment::run_in_processes(
      n,
      [&](size_t i) {
        if (i >= cells.size() * bases.size()) {
          const twin::TwinResult r = twin::run_twin(bases[i - cells.size() * bases.size()]);
          return r.end_reason + (r.collisions ? ", touched the box" : "");
        }
        const std::string dir = opt.runs_dir.empty() ? "" : opt.runs_dir + "/" + opt.configs[i / cells.size()];
        if (!dir.empty()) mkdir(dir.c_str(), 0755);
        return cell_json(run_cell(bases[i / cells.size()], cells[i % cells.size()], *hang, dir)).dump();
      },
      pool);
  MatrixResult m;
  for (size_t k = 0; k < bases.size(); ++k) {
    std::vector<CellResult> results;
    for (size_t c = 0; c < cells.size(); ++c) {
      const std::string& s = out[k * cells.size() + c];
      if (!s.empty() && s[0] == '!') {
        CellResult failed;
        failed.cell = cells[c];
        failed.message = "unsafe: the run failed: " + s.substr(1);
        results.push_back(failed);
      } else {
        results.push_back(cell_from_json(nlohmann::json::parse(s)));
      }
    }
    m.configs.push_back(ConfigCells{opt.configs[k], out[cells.size() * bases.size() + k], results});
  }
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return m;
}

nlohmann::json matrix_json(const MatrixResult& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const ConfigCells& c : m.configs) {
    nlohmann::json a = nlohmann::json::array();
    for (const CellResult& r : c.cells) a.push_back(cell_json(r));
    j[c.config] = a;
  }
  return j;
}

}  // namespace lmsim::faults
