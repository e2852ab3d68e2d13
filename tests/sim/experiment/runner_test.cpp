// The runner's bookkeeping (runner.h) without running anything: distinct
// trials, robots, shards that add up to the plan, and assembling groups.
#include "sim/experiment/runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "sim/error.h"
#include "sim/experiment/tracks.h"

namespace {

using namespace lmsim;
using namespace lmsim::experiment;

// Two groups of n trials with the same seeds (trial i is one robot in both),
// the second at another PWM; plus one group that repeats the first's specs.
Plan plan_of(size_t n) {
  Plan plan;
  for (const char* name : {"a/x/pwm100", "a/x/pwm200", "a/x/again"}) {
    Group g;
    g.name = name;
    for (size_t i = 0; i < n; ++i) {
      TrialSpec s;
      s.elf = "fw.elf";
      s.track_json = long_straight_track_json(100);
      s.seed = static_cast<uint32_t>(1000 + i);
      s.base_pwm = std::string(name) == "a/x/pwm200" ? 200 : 100;
      g.trials.push_back(s);
    }
    plan.groups.push_back(g);
  }
  return plan;
}

TEST(ExperimentRunner, ParseShard) {
  EXPECT_EQ(parse_shard("2/5").index, 2);
  EXPECT_EQ(parse_shard("2/5").count, 5);
  EXPECT_EQ(parse_shard("1/1").count, 1);
  for (const char* bad : {"0/2", "3/2", "2", "a/b", "1/0", "1/2x", "", "-1/2"}) {
    SCOPED_TRACE(bad);
    try {
      parse_shard(bad);
      FAIL() << "no error";
    } catch (const SimError& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string("--shard: expected K/N with 1 <= K <= N (e.g. 2/4), got '") + bad + "'");
    }
  }
}

TEST(ExperimentRunner, DistinctTrialsAndRobots) {
  const TrialList list = distinct_trials(plan_of(5));
  EXPECT_EQ(list.requested, 15u);
  EXPECT_EQ(list.trials.size(), 10u);  // "again" repeats pwm100
  EXPECT_EQ(list.robots, 5u);          // one per seed: the PWM does not change the robot
  EXPECT_EQ(list.slots.at("a/x/again"), list.slots.at("a/x/pwm100"));
  for (size_t i = 0; i < 5; ++i) EXPECT_EQ(list.robot[list.slots.at("a/x/pwm100")[i]], list.robot[list.slots.at("a/x/pwm200")[i]]);
}

TEST(ExperimentRunner, ShardsAddUpToThePlanWithWholeRobots) {
  const TrialList list = distinct_trials(plan_of(7));
  for (int n : {1, 2, 3, 8}) {
    SCOPED_TRACE(n);
    std::set<size_t> seen;
    std::map<size_t, int> shard_of_robot;
    for (int k = 1; k <= n; ++k) {
      const std::vector<size_t> part = shard_trials(list, {k, n});
      EXPECT_TRUE(std::is_sorted(part.begin(), part.end()));
      for (size_t i : part) {
        EXPECT_TRUE(seen.insert(i).second) << "trial " << i << " in two shards";
        const auto [it, fresh] = shard_of_robot.emplace(list.robot[i], k);
        EXPECT_EQ(it->second, k) << "robot " << list.robot[i] << " split";
      }
    }
    EXPECT_EQ(seen.size(), list.trials.size());
  }
}

TEST(ExperimentRunner, AssembleGivesEachGroupItsRecordsAndNamesAMissingOne) {
  const TrialList list = distinct_trials(plan_of(2));
  std::map<size_t, TrialRecord> records;
  for (size_t i = 0; i < list.trials.size(); ++i) {
    records[i].progress_cm = static_cast<double>(i);
  }
  const Results res = assemble(list, records);
  ASSERT_EQ(res.at("a/x/pwm200").size(), 2u);
  EXPECT_EQ(res.at("a/x/pwm200")[1].progress_cm, static_cast<double>(list.slots.at("a/x/pwm200")[1]));
  EXPECT_EQ(res.at("a/x/again")[0].progress_cm, res.at("a/x/pwm100")[0].progress_cm);
  records.erase(list.slots.at("a/x/pwm200")[1]);
  try {
    assemble(list, records);
    FAIL() << "no error";
  } catch (const SimError& e) {
    EXPECT_EQ(std::string(e.what()), "no result for trial a/x/pwm200:1 (a part of the run is missing)");
  }
}

}  // namespace
