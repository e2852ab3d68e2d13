// One part of a sharded session (`lmsim experiment NAME --shard K/N`): what
// the session was (so a merge can plan it again and refuse parts of another),
// and the records of the distinct trials that shard ran (runner.h
// shard_trials()). `lmsim experiment NAME --from A.json --from B.json ...`
// checks the parts with check_parts() and merges them (session.h).
//
//   Part p = run_session_part(o);                        // o.shard = {2, 3}
//   write_part("out/part-2-of-3.json", p);
//   std::vector<Part> parts = {read_part("a.json"), read_part("b.json"), read_part("c.json")};
//   check_parts(parts, {"a.json", "b.json", "c.json"}, "all");   // throws SimError naming the file
//   ExperimentResults r = merge_session(parts, o);
#pragma once
#include <stdint.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/experiment/results_firmware.h"
#include "sim/experiment/runner.h"

namespace lmsim::experiment {

struct Part {
  // The session, as planned: the same in every part of it.
  std::string experiment;
  bool quick = false;
  int trials = 0;
  uint32_t seed = 1;
  std::vector<std::string> configs;
  std::string tune_config;
  std::string robot_json;        // "" = the nominal robot
  std::string elf, elf_fingerprint;
  std::string plan_fingerprint;  // of the distinct trials' specs (the ELF's path left out)
  size_t plan_trials = 0;        // distinct trials in the whole plan
  std::map<std::string, ParamDump> firmware;
  // This part.
  Shard shard;
  std::string command;
  int jobs = 1;
  double wall_time_s = 0, cpu_time_s = 0;
  RunStats run;
  std::map<size_t, TrialRecord> records;  // distinct index -> record
};

nlohmann::json part_to_json(const Part& p);
// Throws SimError "<source>: ..." for what is not a part.
Part part_from_json(const nlohmann::json& j, const std::string& source);
bool is_part_json(const nlohmann::json& j);  // a part, not a results.json
void write_part(const std::string& path, const Part& p);
Part read_part(const std::string& path);

// The parts are all of one session, each shard exactly once, every trial in
// exactly one of them; and the session is `experiment`. Throws SimError naming
// the file (sources[i] for parts[i]) and what differs.
void check_parts(const std::vector<Part>& parts, const std::vector<std::string>& sources, const std::string& experiment);

// FNV-1a 64 of the distinct trials' spec keys, with the ELF's path left out.
std::string plan_fingerprint(const TrialList& list);

}  // namespace lmsim::experiment
