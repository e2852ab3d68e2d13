#include "sim/experiment/session.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "sim/error.h"
#include "sim/experiment/analysis.h"
#include "sim/experiment/protocol.h"
#include "sim/experiment/results_firmware.h"
#include "sim/experiment/runner.h"
#include "sim/experiment/tune.h"

namespace lmsim::experiment {
namespace {

Protocol protocol_for(const SessionOptions& o) {
  Protocol p = o.quick ? Protocol::quick_protocol() : Protocol::full();
  if (o.trials > 0) {
    for (int* n : {&p.tracking_n, &p.figure_n, &p.speed_n, &p.bench_n, &p.clear_n, &p.encounter_n, &p.lineloss_n,
                   &p.power_n, &p.ablation_n})
      *n = o.trials;
  }
  return p;
}

void append(Plan& to, const Plan& from) { to.groups.insert(to.groups.end(), from.groups.begin(), from.groups.end()); }

}  // namespace

std::string file_fingerprint(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return "unreadable";
  uint64_t h = 1469598103934665603ull, n = 0;
  char c;
  while (f.get(c)) {
    h = (h ^ static_cast<uint8_t>(c)) * 1099511628211ull;
    ++n;
  }
  char b[64];
  std::snprintf(b, sizeof b, "%llu B, fnv1a64 %016llx", static_cast<unsigned long long>(n),
                static_cast<unsigned long long>(h));
  return b;
}

namespace {

// One clear error instead of a failure per trial.
void require_elf(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  char magic[4] = {0, 0, 0, 0};
  if (!f || !f.read(magic, 4)) throw SimError(path + ": firmware not found or empty (build it: make avr)");
  if (magic[0] != 0x7f || magic[1] != 'E' || magic[2] != 'L' || magic[3] != 'F')
    throw SimError(path + ": not an ELF file (expected the firmware's .elf, e.g. build/avr/bin/linemaster.elf)");
}

// The parameter dump of the ELF under every configuration the plan runs, and
// under both presets (the report quotes the paper's settings, and `tuned` is
// the ablations' baseline and has the shipped gains): once each.
std::map<std::string, ParamDump> firmware_dumps(const std::string& elf, const Plan& plan) {
  std::map<std::string, std::string> paths = {{"paper", "paper"}, {"tuned", "tuned"}};  // label -> preset or file
  for (const Group& g : plan.groups)
    if (!g.trials.empty()) paths.emplace(g.config, g.trials.front().config);
  std::map<std::string, ParamDump> out;
  for (const auto& [label, path] : paths) out[label] = firmware_param_dump(elf, path);
  return out;
}

}  // namespace

ExperimentResults run_session(const SessionOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  require_elf(o.elf);
  const Protocol p = protocol_for(o);
  const bool tune = o.experiment == "tune" || o.experiment == "all";
  std::vector<ConfigRef> configs;
  for (const std::string& c : o.configs) configs.push_back(resolve_config(c));

  Plan plan;
  if (o.experiment != "tune") plan = plan_experiment(o.experiment, p, configs, o.elf, o.seed);
  TuneOptions to = default_tune_options(o.quick);
  to.elf = o.elf;
  to.config = resolve_config(o.tune_config);
  to.base_seed = o.seed;
  if (o.trials > 0) to.verify_n = o.trials;
  const Plan sweep = tune ? tune_sweep_plan(to) : Plan{};
  Plan first = plan;
  append(first, sweep);

  RunOptions ro{o.jobs, o.tty, o.quiet};
  RunStats st1, st2;
  if (!o.quiet) std::fprintf(stderr, "lmsim experiment %s: %zu groups\n", o.experiment.c_str(), first.groups.size());
  const std::map<std::string, ParamDump> firmware = firmware_dumps(o.elf, first);
  const Results res = run_plan(first, ro, &st1);

  ExperimentResults results = analyze_results(plan, res, p, firmware);
  if (tune) {
    const TuneFinding f = find_ultimate(tune_points(sweep, res));
    const std::vector<GainSet> sets = gain_sets(f, firmware.at("tuned"));
    const Plan verify = tune_verify_plan(to, sets);
    if (!o.quiet) std::fprintf(stderr, "lmsim: verifying %zu gain sets on the course\n", sets.size());
    const Results vres = run_plan(verify, ro, &st2);
    results.tune = tune_result(to, f, sets, verify, vres);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // CPU time of this process and its (finished) workers: what an idle machine needs.
  rusage self{}, children{};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &children);
  auto cpu = [](const rusage& u) {
    return u.ru_utime.tv_sec + u.ru_stime.tv_sec + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
  };
  Meta& m = results.meta;
  m.experiment = o.experiment;
  m.quick = o.quick;
  m.command = o.command_line;
  m.base_seed = o.seed;
  m.seeds = "trial i of every group: base_seed * 1000 + i";
  m.jobs = o.jobs;
  m.elf = o.elf;
  m.elf_fingerprint = file_fingerprint(o.elf);
  m.configs = o.configs;
  m.wall_time_s = wall;
  m.cpu_time_s = cpu(self) + cpu(children);
  double load[1] = {0};
  if (getloadavg(load, 1) == 1) m.load_average_1min = load[0];
  m.run = st1;
  if (tune) m.tune_run = st2;
  return results;
}

}  // namespace lmsim::experiment
