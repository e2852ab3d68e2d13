// lmsim tune: the paper's Ziegler-Nichols Type 2 procedure on the twin.
#include <unistd.h>

#include "commands.h"
#include "sim/experiment/output.h"
#include "sim/experiment/process_pool.h"
#include "sim/experiment/session.h"
#include "sim/world/robot_spec.h"

namespace lmsim::cli {
namespace {

struct TuneArgs {
  experiment::SessionOptions o;
  std::string robot;
  std::string out;
  bool json = false;
};

}  // namespace

Command add_tune(CLI::App& app) {
  auto a = std::make_shared<TuneArgs>();
  a->o.experiment = "tune";
  CLI::App* sub = app.add_subcommand(
      "tune", "Ziegler-Nichols on the twin: Ki = Kd = 0, raise Kp to a sustained oscillation, derive and test gains");
  sub->add_option("--config", a->o.tune_config, "configuration to tune: tuned, a name in sim/configs, or a JSON file")
      ->capture_default_str();
  sub->add_option("--robot", a->robot, "robot file (default: the nominal robot, sim/robots/nominal.json)");
  sub->add_option("--trials", a->o.trials, "course trials per gain set (default 10)")->check(CLI::Range(1, 1000));
  a->o.jobs = experiment::default_jobs();
  sub->add_option("--jobs", a->o.jobs, "worker processes (default: all cores)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  sub->add_option("--seed", a->o.seed, "base seed")->capture_default_str();
  sub->add_flag("--quick", a->o.quick, "a coarse grid, one robot per Kp");
  sub->add_flag("--json", a->json, "print the results as one JSON object");
  sub->add_flag("--quiet", a->o.quiet, "no progress line");
  sub->add_option("--out", a->out, "write DIR/results.json and the figures into DIR, the report to DIR.md");
  add_elf_option(sub, &a->o.elf);
  return Command{sub, [a] {
                   if (!a->robot.empty()) a->o.robot_json = world::robot_json_text(world::load_robot_file(a->robot));
                   a->o.tty = isatty(STDERR_FILENO);
                   a->o.command_line = experiment::own_command_line();
                   return experiment::finish_session(experiment::run_session(a->o), a->out, a->json);
                 }};
}

}  // namespace lmsim::cli
