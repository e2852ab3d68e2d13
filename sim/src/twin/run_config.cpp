#include "sim/twin/run_config.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/error.h"

namespace lmsim::twin {

RunConfig parse_run_config(const std::string& text, const std::string& name) {
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw SimError(name + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw SimError(name + ": expected a JSON object {\"defaults\": ..., \"set\": {...}}");
  RunConfig c;
  c.name = name;
  std::string preset = "tuned", procedure;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() == "defaults") {
      if (!it->is_string() || (*it != "tuned" && *it != "paper"))
        throw SimError(name + ": defaults: expected \"tuned\" or \"paper\", got " + it->dump());
      preset = it->get<std::string>();
    } else if (it.key() == "set") {
      if (!it->is_object()) throw SimError(name + ": set: expected an object of parameter: value");
    } else if (it.key() == "procedure") {
      if (!it->is_string() || (*it != "auto" && *it != "manual" && *it != "none"))
        throw SimError(name + ": procedure: expected \"auto\", \"manual\" or \"none\", got " + it->dump());
      procedure = it->get<std::string>();
    } else if (it.key() != "comment" && it.key() != "description") {
      throw SimError(name + ": unknown key '" + it.key() + "' (expected defaults, set, procedure, description)");
    }
  }
  c.commands.push_back("defaults " + preset);
  c.procedure = !procedure.empty() ? procedure : preset == "paper" ? "manual" : "auto";
  if (j.contains("set")) {
    for (auto it = j["set"].begin(); it != j["set"].end(); ++it) {
      std::string value;
      if (it->is_string()) value = it->get<std::string>();
      else if (it->is_number_integer()) value = std::to_string(it->get<long long>());
      else if (it->is_number()) {
        std::ostringstream s;
        s.precision(10);
        s << it->get<double>();
        value = s.str();
      } else {
        throw SimError(name + ": set." + it.key() + ": expected a number or a string, got " + it->dump());
      }
      if (value.empty() || value.find(' ') != std::string::npos)
        throw SimError(name + ": set." + it.key() + ": expected one word, got \"" + value + "\"");
      c.commands.push_back("set " + it.key() + " " + value);
    }
  }
  return c;
}

RunConfig load_run_config(const std::string& preset_or_file) {
  if (preset_or_file == "tuned" || preset_or_file == "paper")
    return RunConfig{preset_or_file, {"defaults " + preset_or_file}, preset_or_file == "paper" ? "manual" : "auto"};
  std::ifstream f(preset_or_file);
  if (!f) throw SimError("--config: '" + preset_or_file + "' is neither a preset (tuned, paper) nor a readable file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_run_config(ss.str(), preset_or_file);
}

}  // namespace lmsim::twin
