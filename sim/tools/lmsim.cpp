// lmsim: runs the real LineMaster firmware ELF in simavr.
//   lmsim replay FILE        scripted waveforms and recorded traces
//   lmsim bench              cycles per tick, detection latency, speed, stack
//   lmsim run                closed loop with the digital twin
//   lmsim experiment NAME    the paper's evaluation, many trials
//   lmsim tune               Ziegler-Nichols on the twin
//   lmsim board              a simulated Nano on a pty, for avrdude
// Exit status:
//   0  done (also --help; a twin run that does not finish the track is a result, not a failure)
//   1  replay --expect-match found a decision that differs, or an experiment/tune
//      session had trials that could not run
//   2  bad command line, or a SimError: unreadable or malformed input, a firmware
//      that is missing, not an AVR ELF, or does not boot or answer
//   3  any other exception (an internal error)
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>

#include "commands.h"
#include "sim/error.h"

int main(int argc, char** argv) {
  CLI::App app{"lmsim - the LineMaster firmware in simulation (GPL-3, uses libsimavr)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every subcommand");
  std::vector<lmsim::cli::Command> commands = lmsim::cli::all_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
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
