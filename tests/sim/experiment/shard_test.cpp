// Parts of a sharded session (shard.h): the JSON round trip, and every way a
// set of parts can fail to be one run, named by file.
#include "sim/experiment/shard.h"

#include <gtest/gtest.h>

#include "sim/error.h"

namespace {

using namespace lmsim;
using namespace lmsim::experiment;

// Part k of n of a 4-trial plan: trials k-1, k-1+n, ...
Part part(int k, int n) {
  Part p;
  p.experiment = "robustness";
  p.quick = true;
  p.seed = 3;
  p.configs = {"tuned"};
  p.tune_config = "tuned";
  p.elf = "fw.elf";
  p.elf_fingerprint = "100 B, fnv1a64 0123";
  p.plan_fingerprint = "abcdef";
  p.plan_trials = 4;
  p.shard = {k, n};
  p.command = "lmsim experiment robustness --quick --shard " + std::to_string(k) + "/" + std::to_string(n);
  for (size_t i = k - 1; i < 4; i += n) {
    p.records[i].completed = true;
    p.records[i].progress_cm = 100.0 * i;
  }
  p.run.trials_run = p.records.size();
  return p;
}

std::string message_of(const std::vector<Part>& parts, const std::vector<std::string>& files,
                       const std::string& experiment = "robustness") {
  try {
    check_parts(parts, files, experiment);
  } catch (const SimError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ExperimentShard, JsonRoundTrip) {
  const Part p = part(2, 3);
  const nlohmann::json j = part_to_json(p);
  EXPECT_TRUE(is_part_json(j));
  EXPECT_FALSE(is_part_json(nlohmann::json{{"meta", 1}}));
  const Part q = part_from_json(j, "p.json");
  EXPECT_EQ(q.experiment, p.experiment);
  EXPECT_EQ(q.seed, 3u);
  EXPECT_EQ(q.shard.index, 2);
  EXPECT_EQ(q.shard.count, 3);
  EXPECT_EQ(q.plan_fingerprint, p.plan_fingerprint);
  ASSERT_EQ(q.records.size(), p.records.size());
  EXPECT_EQ(q.records.at(1).progress_cm, 100);
  EXPECT_EQ(part_to_json(q), j);
}

TEST(ExperimentShard, FileRoundTrip) {
  const std::string path = testing::TempDir() + "/shard_test_part.json";
  write_part(path, part(1, 2));
  EXPECT_EQ(part_to_json(read_part(path)), part_to_json(part(1, 2)));
  EXPECT_THROW(read_part("/no/such/part.json"), SimError);
}

TEST(ExperimentShard, NotAPart) {
  try {
    part_from_json(nlohmann::json{{"meta", 1}}, "r.json");
    FAIL();
  } catch (const SimError& e) {
    EXPECT_EQ(std::string(e.what()), "r.json: not a part of a sharded run (no 'lmsim_part'; a results.json is merged alone)");
  }
  nlohmann::json j = part_to_json(part(1, 2));
  j.erase("seed");
  EXPECT_THROW(part_from_json(j, "p.json"), SimError);
  j = part_to_json(part(1, 2));
  j["shard"] = {3, 2};
  try {
    part_from_json(j, "p.json");
    FAIL();
  } catch (const SimError& e) {
    EXPECT_EQ(std::string(e.what()), "p.json: shard 3/2 is not K/N with 1 <= K <= N");
  }
}

TEST(ExperimentShard, CompletePartsPass) {
  EXPECT_EQ(message_of({part(1, 2), part(2, 2)}, {"a", "b"}), "(no error)");
  EXPECT_EQ(message_of({part(2, 2), part(1, 2)}, {"b", "a"}), "(no error)");
  EXPECT_EQ(message_of({part(1, 1)}, {"a"}), "(no error)");
}

TEST(ExperimentShard, EveryMismatchIsNamed) {
  Part other_seed = part(2, 2);
  other_seed.seed = 4;
  Part other_fw = part(2, 2);
  other_fw.elf_fingerprint = "200 B";
  Part overlap = part(2, 2);
  overlap.records[0] = TrialRecord{};
  Part outside = part(2, 2);
  outside.records[9] = TrialRecord{};
  Part fewer = part(2, 2);
  fewer.records.erase(1);
  struct Case {
    std::vector<Part> parts;
    const char* message;
  };
  const Case cases[] = {
      {{part(1, 2), other_seed}, "b: not a part of the same run as a: --seed 4 vs 3"},
      {{part(1, 2), other_fw}, "b: not a part of the same run as a: firmware 200 B vs 100 B, fnv1a64 0123"},
      {{part(1, 2), part(1, 2)}, "b: shard 1/2 again (a is it too)"},
      {{part(1, 2), part(2, 3)}, "b: not a part of the same run as a: shard count 3 vs 2"},
      {{part(1, 2), overlap}, "b: trial 0 is in another part too"},
      {{part(1, 2), outside}, "b: trial 9 is not in the plan (4 trials)"},
      {{part(1, 2), fewer}, "--from: the parts hold 3 of the plan's 4 trials"},
      {{part(1, 3), part(3, 3)}, "--from: shard 2/3 missing (2 of 3 parts given)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.message);
    EXPECT_EQ(message_of(c.parts, {"a", "b"}), c.message);
  }
  EXPECT_EQ(message_of({part(1, 1)}, {"a"}, "all"), "a: a part of experiment 'robustness', not 'all'");
  EXPECT_EQ(message_of({}, {}), "--from: no parts to merge");
}

}  // namespace
