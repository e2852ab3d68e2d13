// Which firmware configuration a twin run uses, as the serial commands a user
// would type: a preset ("tuned", the firmware's default; "paper", exactly what
// the paper prints) or a JSON file
//
//   {"defaults": "paper", "set": {"line_mode": "weighted", "kp": 200}, "procedure": "manual"}
//
// ("defaults" optional, default "tuned"; "set" values are numbers or strings,
// applied in file order after the preset; "procedure" how the robot is
// prepared before `go`: "auto" (the README's `cal auto`, the default for the
// tuned preset), "manual" (the paper's `cal white` / `cal black`, the default
// for the paper preset) or "none").
//
//   lmsim::twin::RunConfig c = lmsim::twin::load_run_config("paper");
//   for (const auto& cmd : c.commands) board.command(cmd);
#pragma once
#include <string>
#include <vector>

namespace lmsim::twin {

struct RunConfig {
  std::string name;                   // "tuned", "paper" or the file name
  std::vector<std::string> commands;  // e.g. "defaults paper", "set kp 200"
  std::string procedure = "auto";     // "auto", "manual" or "none"
};

// Throws SimError naming the file and key on bad input.
RunConfig load_run_config(const std::string& preset_or_file);
RunConfig parse_run_config(const std::string& json_text, const std::string& name);

}  // namespace lmsim::twin
