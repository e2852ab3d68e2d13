#include "sim/experiment/tune.h"

#include <gtest/gtest.h>

#include "core/ziegler_nichols.h"
#include "sim/error.h"

namespace {

using namespace lmsim::experiment;

// A parameter dump with gains unlike the shipped firmware's, to see which are quoted.
ParamDump shipped() { return {{"kp", "120.000"}, {"ki", "12.500"}, {"kd", "7.000"}}; }

TunePoint point(double kp, const std::string& verdict, double period_s = 0) {
  TunePoint p;
  p.kp = kp;
  p.verdict = verdict;
  p.period_s = period_s;
  return p;
}

TEST(TuneFindUltimate, FirstSustainedAndTheEdge) {
  const std::vector<TunePoint> pts = {point(2, "lost the line"), point(4, "decaying"), point(8, "sustained", 2.0),
                                      point(11, "irregular", 1.4), point(16, "sustained", 1.0), point(32, "lost the line"),
                                      point(64, "sustained", 0.3)};
  const TuneFinding f = find_ultimate(pts);
  ASSERT_TRUE(f.found);
  EXPECT_EQ(f.ku_first, 8);
  EXPECT_EQ(f.tu_first_s, 2.0);
  EXPECT_EQ(f.ku_edge, 16);
  EXPECT_EQ(f.tu_edge_s, 1.0);
  EXPECT_TRUE(f.edge_found);
  EXPECT_EQ(f.edge_reason, "at Kp 32: lost the line");
}

TEST(TuneFindUltimate, NothingSustained) {
  const TuneFinding f = find_ultimate({point(2, "lost the line"), point(4, "decaying")});
  EXPECT_FALSE(f.found);
  const std::vector<GainSet> s = gain_sets(f, shipped());
  ASSERT_EQ(s.size(), 3u);  // the paper's two sets and the shipped gains
  EXPECT_EQ(s[0].name, "paper-zn");
  // the shipped gains are what the firmware printed, not the host build's tuned_config()
  EXPECT_EQ(s[2].name, "shipped");
  EXPECT_DOUBLE_EQ(s[2].kp, 120);
  EXPECT_DOUBLE_EQ(s[2].ki, 12.5);
  EXPECT_DOUBLE_EQ(s[2].kd, 7);
  EXPECT_THROW(gain_sets(f, {}), lmsim::SimError);
}

TEST(TuneGainSets, ClassicZieglerNicholsFromTheFinding) {
  TuneFinding f;
  f.found = true;
  f.ku_first = 8.5;  // the paper's K_u and T_u give its 5.1 / 25.5 / 0.255
  f.tu_first_s = 0.4;
  f.ku_edge = 8.5;
  f.tu_edge_s = 0.4;
  const std::vector<GainSet> s = gain_sets(f, shipped());
  ASSERT_EQ(s[0].name, "zn-first");
  EXPECT_DOUBLE_EQ(s[0].kp, 5.1);
  EXPECT_DOUBLE_EQ(s[0].ki, 25.5);
  EXPECT_DOUBLE_EQ(s[0].kd, 0.255);
  EXPECT_EQ(s.size(), 4u);  // no separate edge set when it is the same Kp
}

TEST(TuneSweep, GridAndTrials) {
  TuneOptions o = default_tune_options(false);
  o.elf = "fw.elf";
  ASSERT_GT(o.kp_grid.size(), 20u);
  for (size_t i = 1; i < o.kp_grid.size(); ++i) EXPECT_GT(o.kp_grid[i], o.kp_grid[i - 1]);
  const Plan p = tune_sweep_plan(o);
  ASSERT_EQ(p.groups.size(), o.kp_grid.size());
  const TrialSpec& s = p.groups[3].trials[1];
  EXPECT_EQ(s.commands, (std::vector<std::string>{"set ki 0", "set kd 0", "set kp 3.4"}));
  EXPECT_EQ(s.seed, 1001u);
  EXPECT_EQ(p.groups[3].trials.size(), 3u);
  EXPECT_GE(s.oscillation_skip_s, 0);
  EXPECT_LT(default_tune_options(true).kp_grid.size(), o.kp_grid.size());
}

TEST(TunePoints, RobotsThatLoseTheLineDecide) {
  TuneOptions o = default_tune_options(true);
  o.kp_grid = {8, 16};
  o.seeds = 2;
  const Plan p = tune_sweep_plan(o);
  Results res;
  TrialRecord on;
  on.completed = true;
  on.oscillation.verdict = Verdict::Sustained;
  on.oscillation.period_s = 1.0;
  TrialRecord off = on;
  off.completed = false;
  res[p.groups[0].name] = {on, off};
  TrialRecord on2 = on;
  on2.oscillation.period_s = 0.5;
  res[p.groups[1].name] = {on, on2};
  const std::vector<TunePoint> pts = tune_points(p, res);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[0].kp, 8);
  EXPECT_EQ(pts[0].verdict, "lost the line");
  EXPECT_EQ(pts[0].on_line, 1);
  EXPECT_EQ(pts[1].verdict, "sustained");
  EXPECT_DOUBLE_EQ(pts[1].period_s, 0.75);
}

}  // namespace
