// lmsim: runs the real LineMaster firmware ELF in simavr.
//   lmsim replay FILE        scripted waveforms and recorded traces
//   lmsim bench              cycles per tick, detection latency, speed, stack
//   lmsim run                closed loop with the digital twin
//   lmsim experiment NAME    the paper's evaluation, many trials
//   lmsim tune               Ziegler-Nichols on the twin
//   lmsim board              a simulated Nano on a pty, for avrdude
//   lmsim faults             the failure-injection matrix
//   lmsim soak               an hour of laps on a closed track, checked
//   lmsim dashboard          a live page in the browser for tuning a robot
// Exit status:
//   0  done (also --help, --version; a twin run that does not finish the track is a result, not a failure)
//   1  replay --expect-match found a decision that differs, an experiment/tune
//      session had trials that could not run, or a soak found a problem
//   2  bad command line (also a bare `lmsim`: it prints the usage), or a SimError:
//      unreadable or malformed input, a firmware that is missing, not an AVR ELF,
//      or does not boot or answer
//   3  any other exception (an internal error)
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "sim/error.h"
#include "sim/suggest.h"

#ifndef LM_VERSION
#define LM_VERSION "unknown"
#endif

namespace {

std::vector<std::string> command_names(const std::vector<lmsim::cli::Command>& commands) {
  std::vector<std::string> names;
  for (const auto& c : commands) names.push_back(c.sub->get_name());
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// `lmsim rn`: CLI11 would only say that a subcommand is required.
bool unknown_command(int argc, char** argv, const std::vector<lmsim::cli::Command>& commands) {
  if (argc < 2 || argv[1][0] == '-') return false;
  const std::string word = argv[1];
  const std::vector<std::string> names = command_names(commands);
  for (const std::string& n : names)
    if (n == word) return false;
  const std::string near = lmsim::closest(word, names);
  std::cerr << "lmsim: unknown command '" << word << "'" << (near.empty() ? "" : " (did you mean " + near + "?)")
            << "; the commands are " << joined(names) << "; lmsim --help for more\n";
  return true;
}

// After CLI11 refused an option: "did you mean --track?" for each --word the
// subcommand given does not have.
void suggest_options(int argc, char** argv, const std::vector<lmsim::cli::Command>& commands, CLI::App& app) {
  CLI::App* sub = &app;
  for (const auto& c : commands)
    if (argc >= 2 && c.sub->get_name() == argv[1]) sub = c.sub;
  std::vector<std::string> known;
  for (const CLI::App* owner : {static_cast<const CLI::App*>(sub), static_cast<const CLI::App*>(&app)})
    for (const CLI::Option* o : owner->get_options())
      for (const std::string& l : o->get_lnames()) known.push_back(l);
  for (int i = 2; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) != 0 || a.size() < 3) continue;
    a = a.substr(2, a.find('=') == std::string::npos ? std::string::npos : a.find('=') - 2);
    if (std::find(known.begin(), known.end(), a) != known.end()) continue;
    const std::string near = lmsim::closest(a, known);
    if (!near.empty()) std::cerr << "lmsim: --" << a << ": did you mean --" << near << "?\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lmsim - the LineMaster firmware in simulation (GPL-3, uses libsimavr)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every subcommand");
  app.set_version_flag("--version", std::string("lmsim ") + LM_VERSION);
  std::vector<lmsim::cli::Command> commands = lmsim::cli::all_commands(app);
  if (argc == 1) {
    std::cerr << app.help();
    return 2;
  }
  if (unknown_command(argc, argv, commands)) return 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    if (dynamic_cast<const CLI::ExtrasError*>(&e)) suggest_options(argc, argv, commands, app);
    return rc == 0 ? 0 : 2;
  }
  try {
    for (auto& c : commands)
      if (c.sub->parsed()) return c.run();
  } catch (const lmsim::SimError& e) {
    std::cerr << "lmsim: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "lmsim: internal error: " << e.what() << "\n";
    return 3;
  }
  return 2;
}
