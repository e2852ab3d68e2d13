// lmsim experiment NAME: the paper's evaluation on the twin, many randomised
// trials on parallel worker processes.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <iostream>

#include <fstream>

#include "commands.h"
#include "sim/error.h"
#include "sim/experiment/output.h"
#include "sim/experiment/process_pool.h"
#include "sim/experiment/protocol.h"
#include "sim/experiment/results.h"
#include "sim/experiment/session.h"
#include "sim/experiment/shard.h"
#include "sim/experiment/trial_json.h"
#include "sim/twin/report.h"
#include "sim/world/robot_spec.h"

namespace lmsim::cli {
namespace {

struct ExperimentArgs {
  experiment::SessionOptions o;
  std::vector<std::string> configs;
  std::string robot;
  std::string out;
  std::vector<std::string> from;
  std::string shard;  // K/N
  std::string trial;  // GROUP:INDEX
  bool json = false;
};

// --from: one results.json is reported again; parts of a sharded run are merged.
int report_from(ExperimentArgs& a) {
  std::vector<experiment::Part> parts;
  for (const std::string& f : a.from) {
    const nlohmann::json j = experiment::read_json_file(f, "JSON");
    if (!experiment::is_part_json(j)) {
      if (a.from.size() > 1)
        throw SimError(f + ": a results.json, not a part of a sharded run: --from takes one results.json, or parts");
      return experiment::finish_session(experiment::results_from_json(j, f), a.out, a.json);
    }
    parts.push_back(experiment::part_from_json(j, f));
  }
  experiment::check_parts(parts, a.from, a.o.experiment);
  a.o.tty = isatty(STDERR_FILENO);
  a.o.command_line = experiment::own_command_line();
  return experiment::finish_session(experiment::merge_session(parts, a.o), a.out, a.json);
}

// --shard K/N: this part's records, for a later --from.
int run_part(ExperimentArgs& a) {
  if (!a.trial.empty()) throw SimError("--shard: not with --trial (one trial needs no shards)");
  if (a.out.empty() && !a.json) throw SimError("--shard: give --out DIR (writes DIR/part-K-of-N.json) or --json");
  a.o.shard = experiment::parse_shard(a.shard);
  a.o.tty = isatty(STDERR_FILENO);
  a.o.command_line = experiment::own_command_line();
  const experiment::Part p = experiment::run_session_part(a.o);
  if (a.json) std::cout << experiment::part_to_json(p).dump() << "\n";
  if (!a.out.empty()) {
    if (mkdir(a.out.c_str(), 0755) != 0 && errno != EEXIST) throw SimError(a.out + ": cannot create");
    const std::string path = a.out + "/part-" + std::to_string(p.shard.index) + "-of-" + std::to_string(p.shard.count) +
                             ".json";
    experiment::write_part(path, p);
    if (!a.json) std::cout << "  wrote " << path << " (" << p.records.size() << " of " << p.plan_trials
                           << " trials); merge the parts with --from\n";
  }
  return p.run.trials_failed > 0 ? 1 : 0;
}

// One trial of the plan again, as `lmsim run` shows a run: the table, its
// record, and with --out the run's files and pictures.
int rerun_trial(ExperimentArgs& a) {
  const size_t colon = a.trial.rfind(':');
  if (colon == std::string::npos) throw SimError("--trial: expected GROUP:INDEX, e.g. tracking/tuned/pid:3");
  const std::string name = a.trial.substr(0, colon);
  const std::string digits = a.trial.substr(colon + 1);
  if (digits.empty() || digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos)
    throw SimError("--trial " + a.trial + ": expected a trial number after the colon, got '" + digits + "'");
  const size_t index = std::stoul(digits);
  std::vector<experiment::ConfigRef> configs;
  for (const std::string& c : a.o.configs) configs.push_back(experiment::resolve_config(c));
  const experiment::Protocol p = experiment::protocol_for(a.o);  // --trials as the session reads it
  experiment::Plan plan = experiment::plan_experiment(a.o.experiment, p, configs, a.o.elf, a.o.seed, a.o.robot_json);
  const experiment::Group* g = plan.find(name);
  if (!g) {
    std::string names;
    for (const auto& gr : plan.groups) names += " " + gr.name;
    throw SimError("--trial: no group '" + name + "' in experiment " + a.o.experiment + "; groups:" + names);
  }
  if (index >= g->trials.size())
    throw SimError("--trial: " + name + " has " + std::to_string(g->trials.size()) + " trials (0.." +
                   std::to_string(g->trials.size() - 1) + "; --trials N for more)");
  const experiment::TrialSpec& spec = g->trials[index];
  twin::TwinOptions o = experiment::twin_options(spec);
  o.eeprom = experiment::calibrate_trial(spec).eeprom;  // as the session does: calibrated once, saved
  const twin::TwinResult r = twin::run_twin(o);
  twin::print_twin_table(std::cout, r);
  std::cout << experiment::record_to_json(experiment::measure(spec, r)).dump() << "\n";
  if (!a.out.empty()) {
    if (mkdir(a.out.c_str(), 0755) != 0 && errno != EEXIST) throw SimError(a.out + ": cannot create");
    const std::string track = a.out + "/track.json";
    std::ofstream(track) << spec.track_json << "\n";
    // The trial's robot, for `lmsim run --robot DIR/robot.json --track DIR/track.json`.
    if (!spec.robot_json.empty()) std::ofstream(a.out + "/robot.json") << spec.robot_json << "\n";
    twin::write_twin_outputs(a.out, r, track);
  }
  return 0;
}

}  // namespace

Command add_experiment(CLI::App& app) {
  auto a = std::make_shared<ExperimentArgs>();
  CLI::App* sub = app.add_subcommand(
      "experiment", "the paper's evaluation (Tables IV-VIII) on the twin: randomised trials in parallel");
  sub->add_option("name", a->o.experiment,
                  "tracking, speed, obstacle, fsm, power, ablation, pictures, robustness, or all (everything, and tune)")
      ->required()
      ->check(CLI::IsMember(experiment::experiment_names()));
  sub->add_option("--trials", a->o.trials, "trials per group (default: the paper's n)")->check(CLI::Range(1, 10000));
  a->o.jobs = experiment::default_jobs();
  sub->add_option("--jobs", a->o.jobs, "worker processes (default: all cores)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  sub->add_option("--seed", a->o.seed, "base seed: trial i of every group uses seed * 1000 + i")->capture_default_str();
  sub->add_option("--config", a->configs,
                  "configurations to compare (repeatable): tuned, paper, a name in sim/configs, or a JSON file "
                  "(default: paper and tuned)");
  sub->add_flag("--quick", a->o.quick, "a few trials of each (CI)");
  sub->add_flag("--json", a->json, "print the results as one JSON object");
  sub->add_flag("--quiet", a->o.quiet, "no progress line");
  sub->add_option("--out", a->out, "write DIR/results.json and the figures into DIR, the report to DIR.md");
  sub->add_option("--robot", a->robot, "robot file: every trial's robot (default: the nominal one, sim/robots/nominal.json)");
  sub->add_option("--from", a->from,
                  "do not run: report the results.json of an earlier run (with --out: redraw), or merge the parts "
                  "of a sharded run (repeat: --from A.json --from B.json ...) as one run")
      ->check(CLI::ExistingFile);
  sub->add_option("--shard", a->shard,
                  "run part K of N of the trials (whole robots; --out DIR writes DIR/part-K-of-N.json, merged with "
                  "--from)");
  sub->add_option("--trial", a->trial, "run one trial of the plan again, GROUP:INDEX (e.g. fsm/tuned/encounter:3)");
  add_elf_option(sub, &a->o.elf);
  return Command{sub, [a] {
                   if (!a->configs.empty()) a->o.configs = a->configs;
                   if (!a->robot.empty()) a->o.robot_json = world::robot_json_text(world::load_robot_file(a->robot));
                   if (!a->from.empty()) return report_from(*a);
                   if (!a->shard.empty()) return run_part(*a);
                   if (!a->trial.empty()) return rerun_trial(*a);
                   a->o.tty = isatty(STDERR_FILENO);
                   a->o.command_line = experiment::own_command_line();
                   return experiment::finish_session(experiment::run_session(a->o), a->out, a->json);
                 }};
}

}  // namespace lmsim::cli
