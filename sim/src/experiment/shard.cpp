#include "sim/experiment/shard.h"

#include <cstdio>
#include <fstream>
#include <set>

#include "sim/error.h"
#include "sim/experiment/results.h"
#include "sim/experiment/trial_json.h"

namespace lmsim::experiment {
namespace {

using nlohmann::json;

constexpr int kPartFormat = 1;

std::string shard_text(const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

}  // namespace

std::string plan_fingerprint(const TrialList& list) {
  uint64_t h = 1469598103934665603ull;
  for (TrialSpec t : list.trials) {
    t.elf.clear();
    for (char c : spec_key(t) + "\n") h = (h ^ static_cast<uint8_t>(c)) * 1099511628211ull;
  }
  char b[24];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

json part_to_json(const Part& p) {
  json records = json::array();
  for (const auto& [i, r] : p.records) records.push_back({{"index", i}, {"record", record_to_json(r)}});
  return {{"lmsim_part", kPartFormat},
          {"experiment", p.experiment},
          {"quick", p.quick},
          {"trials", p.trials},
          {"seed", p.seed},
          {"configs", p.configs},
          {"tune_config", p.tune_config},
          {"robot_json", p.robot_json},
          {"elf", p.elf},
          {"elf_fingerprint", p.elf_fingerprint},
          {"plan_fingerprint", p.plan_fingerprint},
          {"plan_trials", p.plan_trials},
          {"firmware", p.firmware},
          {"shard", {p.shard.index, p.shard.count}},
          {"command", p.command},
          {"jobs", p.jobs},
          {"wall_time_s", p.wall_time_s},
          {"cpu_time_s", p.cpu_time_s},
          {"run", run_stats_to_json(p.run)},
          {"records", records}};
}

bool is_part_json(const json& j) { return j.is_object() && j.contains("lmsim_part"); }

Part part_from_json(const json& j, const std::string& source) {
  if (!is_part_json(j))
    throw SimError(source + ": not a part of a sharded run (no 'lmsim_part'; a results.json is merged alone)");
  Part p;
  try {
    if (j.at("lmsim_part").get<int>() != kPartFormat)
      throw SimError(source + ": part format " + j.at("lmsim_part").dump() + ", this lmsim reads " +
                     std::to_string(kPartFormat));
    j.at("experiment").get_to(p.experiment);
    j.at("quick").get_to(p.quick);
    j.at("trials").get_to(p.trials);
    j.at("seed").get_to(p.seed);
    j.at("configs").get_to(p.configs);
    j.at("tune_config").get_to(p.tune_config);
    j.at("robot_json").get_to(p.robot_json);
    j.at("elf").get_to(p.elf);
    j.at("elf_fingerprint").get_to(p.elf_fingerprint);
    j.at("plan_fingerprint").get_to(p.plan_fingerprint);
    j.at("plan_trials").get_to(p.plan_trials);
    j.at("firmware").get_to(p.firmware);
    const json& s = j.at("shard");
    p.shard.index = s.at(0).get<int>();
    p.shard.count = s.at(1).get<int>();
    j.at("command").get_to(p.command);
    j.at("jobs").get_to(p.jobs);
    j.at("wall_time_s").get_to(p.wall_time_s);
    j.at("cpu_time_s").get_to(p.cpu_time_s);
    p.run = run_stats_from_json(j.at("run"), source + ": run");
    for (const json& r : j.at("records")) {
      const size_t i = r.at("index").get<size_t>();
      if (!p.records.emplace(i, record_from_json(r.at("record"))).second)
        throw SimError(source + ": trial " + std::to_string(i) + " twice");
    }
  } catch (const json::exception& e) {
    throw SimError(source + ": not a readable part: " + e.what());
  }
  if (p.shard.count < 1 || p.shard.index < 1 || p.shard.index > p.shard.count)
    throw SimError(source + ": shard " + shard_text(p.shard) + " is not K/N with 1 <= K <= N");
  return p;
}

void write_part(const std::string& path, const Part& p) {
  std::ofstream f(path);
  if (!f) throw SimError(path + ": cannot write");
  f << part_to_json(p).dump() << "\n";
}

Part read_part(const std::string& path) { return part_from_json(read_json_file(path, "JSON"), path); }

void check_parts(const std::vector<Part>& parts, const std::vector<std::string>& sources, const std::string& experiment) {
  if (parts.empty()) throw SimError("--from: no parts to merge");
  const Part& a = parts.front();
  const std::string& first = sources.front();
  if (a.experiment != experiment)
    throw SimError(first + ": a part of experiment '" + a.experiment + "', not '" + experiment + "'");
  std::map<int, size_t> seen;  // shard index -> part
  std::set<size_t> trials;
  for (size_t k = 0; k < parts.size(); ++k) {
    const Part& p = parts[k];
    const std::string& src = sources[k];
    auto differs = [&](const std::string& what, const std::string& mine, const std::string& theirs) {
      if (mine != theirs)
        throw SimError(src + ": not a part of the same run as " + first + ": " + what + " " + mine + " vs " + theirs);
    };
    differs("experiment", p.experiment, a.experiment);
    differs("protocol", p.quick ? "quick" : "full", a.quick ? "quick" : "full");
    differs("--trials", std::to_string(p.trials), std::to_string(a.trials));
    differs("--seed", std::to_string(p.seed), std::to_string(a.seed));
    differs("configurations", json(p.configs).dump(), json(a.configs).dump());
    differs("tuned configuration", p.tune_config, a.tune_config);
    differs("robot", p.robot_json.empty() ? "nominal" : p.robot_json, a.robot_json.empty() ? "nominal" : a.robot_json);
    differs("firmware", p.elf_fingerprint, a.elf_fingerprint);
    differs("plan", p.plan_fingerprint, a.plan_fingerprint);
    differs("shard count", std::to_string(p.shard.count), std::to_string(a.shard.count));
    if (p.firmware != a.firmware) throw SimError(src + ": the firmware printed other parameters than in " + first);
    const auto dup = seen.emplace(p.shard.index, k);
    if (!dup.second)
      throw SimError(src + ": shard " + shard_text(p.shard) + " again (" + sources[dup.first->second] + " is it too)");
    for (const auto& [i, r] : p.records) {
      if (i >= a.plan_trials)
        throw SimError(src + ": trial " + std::to_string(i) + " is not in the plan (" + std::to_string(a.plan_trials) +
                       " trials)");
      if (!trials.insert(i).second) throw SimError(src + ": trial " + std::to_string(i) + " is in another part too");
    }
  }
  std::string missing;
  for (int k = 1; k <= a.shard.count; ++k)
    if (!seen.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(a.shard.count);
  if (!missing.empty()) throw SimError("--from: shard " + missing + " missing (" + std::to_string(parts.size()) + " of " +
                                       std::to_string(a.shard.count) + " parts given)");
  if (trials.size() != a.plan_trials)
    throw SimError("--from: the parts hold " + std::to_string(trials.size()) + " of the plan's " +
                   std::to_string(a.plan_trials) + " trials");
}

}  // namespace lmsim::experiment
