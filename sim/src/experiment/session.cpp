#include "sim/experiment/session.h"

#include <sys/resource.h>

#include <algorithm>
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
#include "sim/world/robot_spec.h"

namespace lmsim::experiment {
namespace {

void append(Plan& to, const Plan& from) { to.groups.insert(to.groups.end(), from.groups.begin(), from.groups.end()); }

}  // namespace

Protocol protocol_for(const SessionOptions& o) {
  Protocol p = o.quick ? Protocol::quick_protocol() : Protocol::full();
  if (o.trials > 0) {
    for (int* n : {&p.tracking_n, &p.figure_n, &p.speed_n, &p.bench_n, &p.clear_n, &p.encounter_n, &p.lineloss_n,
                   &p.power_n, &p.ablation_n, &p.robustness_nominal_n, &p.robustness_joint_n})  // the sweep keeps one robot a point
      *n = o.trials;
  }
  return p;
}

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

// What a session runs: its plan, and the tuning sweep that goes with it.
struct Prepared {
  Protocol protocol;
  Plan plan, sweep, first;  // first = plan + sweep, run in one pass
  TuneOptions tune;
  bool tuning = false;
};

Prepared prepare(const SessionOptions& o) {
  Prepared s;
  s.protocol = protocol_for(o);
  s.tuning = o.experiment == "tune" || o.experiment == "all";
  std::vector<ConfigRef> configs;
  for (const std::string& c : o.configs) configs.push_back(resolve_config(c));
  if (o.experiment != "tune") s.plan = plan_experiment(o.experiment, s.protocol, configs, o.elf, o.seed, o.robot_json);
  s.tune = default_tune_options(o.quick);
  s.tune.elf = o.elf;
  s.tune.config = resolve_config(o.tune_config);
  s.tune.base_seed = o.seed;
  s.tune.robot_json = o.robot_json;
  if (o.trials > 0) s.tune.verify_n = o.trials;
  if (s.tuning) s.sweep = tune_sweep_plan(s.tune);
  s.first = s.plan;
  append(s.first, s.sweep);
  return s;
}

double cpu_time_s() {
  // This process and its (finished) workers: what an idle machine needs.
  rusage self{}, children{};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &children);
  auto cpu = [](const rusage& u) {
    return u.ru_utime.tv_sec + u.ru_stime.tv_sec + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
  };
  return cpu(self) + cpu(children);
}

// The analysis, the tuning check, and the meta of a session whose first pass gave `res`.
ExperimentResults finish(const SessionOptions& o, const Prepared& s, const Results& res,
                         const std::map<std::string, ParamDump>& firmware, const RunStats& run) {
  ExperimentResults results = analyze_results(s.plan, res, s.protocol, firmware);
  RunStats st2;
  if (s.tuning) {
    const TuneFinding f = find_ultimate(tune_points(s.sweep, res));
    const std::vector<GainSet> sets = gain_sets(f, firmware.at("tuned"));
    const Plan verify = tune_verify_plan(s.tune, sets);
    if (!o.quiet) std::fprintf(stderr, "lmsim: verifying %zu gain sets on the course\n", sets.size());
    const Results vres = run_plan(verify, RunOptions{o.jobs, o.tty, o.quiet}, &st2);
    results.tune = tune_result(s.tune, f, sets, verify, vres);
  }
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
  m.robot = o.robot_json.empty() ? "nominal" : world::parse_robot_json(o.robot_json, "robot").name;
  m.cpu_time_s = cpu_time_s();
  double load[1] = {0};
  if (getloadavg(load, 1) == 1) m.load_average_1min = load[0];
  m.run = run;
  if (s.tuning) m.tune_run = st2;
  return results;
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

ExperimentResults run_session(const SessionOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  require_elf(o.elf);
  const Prepared s = prepare(o);
  RunStats st1;
  if (!o.quiet) std::fprintf(stderr, "lmsim experiment %s: %zu groups\n", o.experiment.c_str(), s.first.groups.size());
  const std::map<std::string, ParamDump> firmware = firmware_dumps(o.elf, s.first);
  const Results res = run_plan(s.first, RunOptions{o.jobs, o.tty, o.quiet}, &st1);
  ExperimentResults results = finish(o, s, res, firmware, st1);
  results.meta.wall_time_s = since(t0);
  return results;
}

Part run_session_part(const SessionOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  require_elf(o.elf);
  const Prepared s = prepare(o);
  const TrialList list = distinct_trials(s.first);
  Part p;
  p.experiment = o.experiment;
  p.quick = o.quick;
  p.trials = o.trials;
  p.seed = o.seed;
  p.configs = o.configs;
  p.tune_config = o.tune_config;
  p.robot_json = o.robot_json;
  p.elf = o.elf;
  p.elf_fingerprint = file_fingerprint(o.elf);
  p.plan_fingerprint = plan_fingerprint(list);
  p.plan_trials = list.trials.size();
  p.shard = o.shard;
  p.command = o.command_line;
  p.jobs = o.jobs;
  const std::vector<size_t> mine = shard_trials(list, o.shard);
  if (!o.quiet)
    std::fprintf(stderr, "lmsim experiment %s, shard %d/%d: %zu of %zu trials\n", o.experiment.c_str(), o.shard.index,
                 o.shard.count, mine.size(), list.trials.size());
  p.firmware = firmware_dumps(o.elf, s.first);
  p.records = run_trials(list, mine, RunOptions{o.jobs, o.tty, o.quiet}, &p.run);
  p.run.trials_requested = list.requested;
  p.wall_time_s = since(t0);
  p.cpu_time_s = cpu_time_s();
  return p;
}

ExperimentResults merge_session(const std::vector<Part>& parts, const SessionOptions& merging) {
  const auto t0 = std::chrono::steady_clock::now();
  const Part& a = parts.front();
  SessionOptions o = merging;
  o.experiment = a.experiment;
  o.quick = a.quick;
  o.trials = a.trials;
  o.seed = a.seed;
  o.configs = a.configs;
  o.tune_config = a.tune_config;
  o.robot_json = a.robot_json;
  const Prepared s = prepare(o);
  const TrialList list = distinct_trials(s.first);
  if (plan_fingerprint(list) != a.plan_fingerprint || list.trials.size() != a.plan_trials)
    throw SimError("--from: this lmsim plans the session differently from the one that ran the parts (plan " +
                   plan_fingerprint(list) + " vs " + a.plan_fingerprint + ")");
  std::map<size_t, TrialRecord> records;
  RunStats run;
  double wall = 0, cpu = 0;
  int jobs = 0;
  for (const Part& p : parts) {
    records.insert(p.records.begin(), p.records.end());
    run.calibrations += p.run.calibrations;
    run.calibration_simulated_s += p.run.calibration_simulated_s;
    run.wall_s = std::max(run.wall_s, p.run.wall_s);
    wall = std::max(wall, p.wall_time_s);
    cpu += p.cpu_time_s;
    jobs += p.jobs;
  }
  add_record_stats(list, records, run);  // as run_trials counts them
  run.trials_requested = list.requested;
  const Results res = assemble(list, records);
  if (s.tuning) {  // the tuning check runs here: it needs the ELF the parts ran
    require_elf(o.elf);
    if (file_fingerprint(o.elf) != a.elf_fingerprint)
      throw SimError(o.elf + ": not the firmware the parts ran (" + file_fingerprint(o.elf) + " vs " +
                     a.elf_fingerprint + "); the tuning check needs that one: pass it with --elf");
  }
  o.command_line = a.command + " (" + std::to_string(parts.size()) + " shards, merged by: " + merging.command_line + ")";
  ExperimentResults results = finish(o, s, res, a.firmware, run);
  Meta& m = results.meta;
  m.elf = a.elf;
  m.elf_fingerprint = a.elf_fingerprint;
  m.jobs = jobs;
  m.wall_time_s = wall + since(t0);
  m.cpu_time_s += cpu;
  return results;
}

}  // namespace lmsim::experiment
