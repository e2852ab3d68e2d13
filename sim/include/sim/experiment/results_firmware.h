// What the firmware under test says about itself: its "# name=value"
// parameter dump under a configuration, read from the ELF running in simavr
// (boot, the configuration's commands, `stream on`), never from the host
// build of core/. The report quotes a firmware setting only from here.
//
//   ParamDump d = firmware_param_dump("build/avr/bin/linemaster.elf", "tuned");
//   param_cm(d, "obstacle_mm");     // "25 cm"
//   param_number(d, "kp");          // 100
#pragma once
#include <map>
#include <string>

namespace lmsim::experiment {

using ParamDump = std::map<std::string, std::string>;  // name -> value, as printed

// config: a preset or JSON file (twin/run_config.h). Throws SimError if the
// firmware does not boot, refuses a command or prints no dump.
ParamDump firmware_param_dump(const std::string& elf, const std::string& config);

// A setting of a dump; each throws SimError naming the setting when the dump lacks it.
std::string param_text(const ParamDump& d, const std::string& name);  // as printed
double param_number(const ParamDump& d, const std::string& name);
std::string param_value(const ParamDump& d, const std::string& name);  // the number, shortest: "100.000" -> "100"
std::string param_cm(const ParamDump& d, const std::string& name);     // a _mm setting: "300" -> "30 cm"
std::string param_s(const ParamDump& d, const std::string& name);      // a _ms setting: "400" -> "0.4 s"
// Two _mm settings as a range: "5 -> 30 cm".
std::string param_cm_range(const ParamDump& d, const std::string& from, const std::string& to);

}  // namespace lmsim::experiment
