// Subcommands of lmsim: each file tools/cmd_<name>.cpp defines one add_<name>()
// that declares its options on the CLI11 app and returns how to run it.
#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace lmsim::cli {

struct Command {
  CLI::App* sub;
  std::function<int()> run;
};

// The firmware ELF every command runs; default: the AVR build tree's.
std::string default_elf();
void add_elf_option(CLI::App* sub, std::string* elf);
// Optiboot's hex for lmsim board: beside default_elf() (`make avr` builds it).
std::string default_bootloader();

Command add_replay(CLI::App& app);      // cmd_replay.cpp
Command add_bench(CLI::App& app);       // cmd_bench.cpp
Command add_board(CLI::App& app);       // cmd_board.cpp
Command add_run(CLI::App& app);         // cmd_run.cpp
Command add_experiment(CLI::App& app);  // cmd_experiment.cpp
Command add_tune(CLI::App& app);        // cmd_tune.cpp
Command add_dashboard(CLI::App& app);   // cmd_dashboard.cpp
Command add_faults(CLI::App& app);      // cmd_faults.cpp
Command add_soak(CLI::App& app);        // cmd_soak.cpp

std::vector<Command> all_commands(CLI::App& app);

// Commands that run until stopped (board, dashboard): SIGINT, SIGTERM and
// SIGHUP set stop_requested() instead of killing the process, so it can
// write what it keeps (the flash, a recording) on the way out.
void catch_stop_signals();
bool stop_requested();

// --out DIR, checked before any simulation: creates the folder (and its
// parents) and makes sure a file can be written there; throws SimError naming
// it otherwise, so a bad --out fails at once, not after a minute of work.
void prepare_out_dir(const std::string& dir);

}  // namespace lmsim::cli
