// lmsim tune: the paper's Ziegler-Nichols Type 2 procedure on the twin.
#include <unistd.h>

#include <fstream>
#include <iostream>

#include "commands.h"
#include "sim/error.h"
#include "sim/experiment/report_md.h"
#include "sim/experiment/output.h"
#include "sim/experiment/process_pool.h"
#include "sim/experiment/session.h"
#include "sim/twin/report.h"
#include "sim/world/robot_spec.h"

namespace lmsim::cli {
namespace {

struct TuneArgs {
  experiment::SessionOptions o;
  std::string robot;
  std::string out;
  bool json = false;
};

// Everything inside DIR, the report too (DIR/report.md, its figures beside it).
void write_inside(const std::string& dir, const experiment::ExperimentResults& r, bool json) {
  {
    std::ofstream f(dir + "/results.json");
    if (!f) throw SimError(dir + "/results.json: cannot write");
    f << experiment::results_to_json(r).dump(1) << "\n";
  }
  const bool drawn = twin::run_plot_script("plot_results.py", "'" + dir + "'");
  std::ofstream f(dir + "/report.md");
  if (!f) throw SimError(dir + "/report.md: cannot write");
  f << experiment::results_markdown(r, ".", drawn);
  if (!json) std::cout << "  wrote " << dir << "/results.json, " << dir << "/report.md and the figures in " << dir << "/\n";
}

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
  sub->add_option("--out", a->out, "write DIR/results.json, DIR/report.md and the figures into DIR");
  add_elf_option(sub, &a->o.elf);
  return Command{sub, [a] {
                   if (!a->robot.empty()) a->o.robot_json = world::robot_json_text(world::load_robot_file(a->robot));
                   if (!a->out.empty()) prepare_out_dir(a->out);
                   a->o.tty = isatty(STDERR_FILENO);
                   a->o.command_line = experiment::own_command_line();
                   const experiment::ExperimentResults r = experiment::run_session(a->o);
                   const int rc = experiment::finish_session(r, "", a->json);
                   if (!a->out.empty()) write_inside(a->out, r, a->json);
                   return rc;
                 }};
}

}  // namespace lmsim::cli
