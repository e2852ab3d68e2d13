// lmsim board: a simulated Nano with Optiboot on a pseudo-terminal (issue 7; not yet built).
#include "commands.h"
#include "sim/error.h"

namespace lmsim::cli {

Command add_board(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("board", "a simulated Nano (Optiboot) on a pty for avrdude");
  return Command{sub, [] () -> int { throw SimError("lmsim board is not available in this build yet"); }};
}

}  // namespace lmsim::cli
