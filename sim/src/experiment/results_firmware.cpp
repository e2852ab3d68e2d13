#include "sim/experiment/results_firmware.h"

#include <cstdio>
#include <cstdlib>

#include "sim/board.h"
#include "sim/error.h"
#include "sim/experiment/firmware_log.h"
#include "sim/twin/run_config.h"

namespace lmsim::experiment {
namespace {

std::string shortest(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

ParamDump firmware_param_dump(const std::string& elf, const std::string& config) {
  Board b(elf);
  b.boot();
  const twin::RunConfig cfg = twin::load_run_config(config);
  for (const std::string& c : cfg.commands) {
    const std::string reply = b.command(c);
    if (reply.rfind("OK", 0) != 0) throw SimError(elf + ": the firmware refused '" + c + "': " + reply);
  }
  b.start_streaming();  // the dump comes before the telemetry header
  const ParamDump d = parse_firmware_log(b.uart.lines()).params;
  if (d.empty()) throw SimError(elf + ": printed no parameter dump when streaming started");
  return d;
}

std::string param_text(const ParamDump& d, const std::string& name) {
  const auto it = d.find(name);
  if (it == d.end()) throw SimError("the firmware's parameter dump has no '" + name + "'");
  return it->second;
}

double param_number(const ParamDump& d, const std::string& name) {
  const std::string v = param_text(d, name);
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (end == v.c_str()) throw SimError("the firmware's parameter '" + name + "' is not a number: '" + v + "'");
  return x;
}

std::string param_value(const ParamDump& d, const std::string& name) { return shortest(param_number(d, name)); }
std::string param_cm(const ParamDump& d, const std::string& name) { return shortest(param_number(d, name) / 10) + " cm"; }
std::string param_cm_range(const ParamDump& d, const std::string& from, const std::string& to) {
  return shortest(param_number(d, from) / 10) + " -> " + param_cm(d, to);
}
std::string param_s(const ParamDump& d, const std::string& name) { return shortest(param_number(d, name) / 1000) + " s"; }

}  // namespace lmsim::experiment
