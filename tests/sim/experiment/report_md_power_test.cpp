// report_md_power.cpp: Table VIII and the tuning check, through results_markdown().
#include "sim/experiment/report_md.h"

#include <gtest/gtest.h>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "sim/experiment/analysis.h"
#include "report_md_fixtures.h"
#include "trial_fixtures.h"

namespace {

using namespace lmsim::experiment;
using namespace lmsim::experiment::test;

// ---- Table VIII

Power power(const std::array<double, 5>& mode_s) {
  TrialRecord t;
  for (size_t i = 0; i < mode_s.size(); ++i) t.mode_s[i] = mode_s[i];
  return analyze_power({t});
}

TEST(ReportMdPower, DutyAndWeightedCurrentPerConfiguration) {
  ExperimentResults r = base();
  r.power = {{"tuned", power({64.4, 16.4, 11.3, 7.8, 0.1})}, {"paper", power({4.4, 0, 0, 95.4, 0.2})}};
  const std::string p = section(report(r), "## Table VIII");
  EXPECT_TRUE(has(p, "| mode | current (mA) | paper duty | paper weighted (mA) | twin `paper` duty | weighted (mA) | "
                     "twin `tuned` duty | weighted (mA) |\n|---|---|---|---|---|---|---|---|\n"))
      << p;
  EXPECT_EQ(line(p, "| Following (straight)"), "| Following (straight) | 380 | 60 % | 228.0 | 4.4 % | 16.7 | 64.4 % | 244.7 |");
  EXPECT_EQ(line(p, "| Search/rotation"), "| Search/rotation | 480 | 5 % | 24.0 | 95.4 % | 457.9 | 7.8 % | 37.4 |");
  // 0.644 * 380 + 0.164 * 450 + 0.113 * 520 + 0.078 * 480 + 0.001 * 85 = 414.8 mA; 2200 / that = 5.30 h
  EXPECT_EQ(line(p, "| **weighted average**"), "| **weighted average** | | | **412** (rows: 407.8) | | **475** | | **415** |");
  EXPECT_EQ(line(p, "| **runtime on 2200 mAh**"), "| **runtime on 2200 mAh** | | | **5.2 h** | | **4.63 h** | | **5.30 h** |");
  EXPECT_TRUE(has(p, "**Default.** One lap of the paper track is 64 % straights, 16 % curves, 11 % avoiding its one box "
                     "and 8 % in the recovery spiral"));
  EXPECT_TRUE(has(p, "**`paper`.** 95 % of its time is spent spinning in SEARCH"));
}

TEST(ReportMdPower, OnlyTheConfigurationsRun) {
  ExperimentResults r = base();
  r.power = {{"paper", power({4.4, 0, 0, 95.4, 0.2})}};
  const std::string md = report(r);
  const std::string p = section(md, "## Table VIII");
  EXPECT_FALSE(has(p, "twin `tuned`"));
  EXPECT_FALSE(has(p, "**Default.**"));
  EXPECT_TRUE(has(p, "**`paper`.**"));
  EXPECT_FALSE(has(section(md, "## Key figures"), "**Power**"));
}

// ---- the tuning check

TEST(ReportMdTune, SweepAndGainsTables) {
  ExperimentResults r = base();
  r.tune = tune_results(true);
  const std::string t = section(report(r), "## Ziegler-Nichols");
  EXPECT_TRUE(has(t, "configuration `tuned`, base PWM 150, `set ki 0`, `set kd 0`, Kp raised over a geometric grid, 3 "
                     "robots per Kp on a 10 m straight started 1 cm off the line; the lateral error after the first 4 s"));
  EXPECT_EQ(line(t, "| 4.8 |"), "| 4.8 | 0/3 | lost the line | - | - | - |");  // no robot on the line: no measures
  EXPECT_EQ(line(t, "| 19.0 |"), "| 19.0 | 3/3 | sustained | 1.79 | 1.80 | 1.18 |");
  EXPECT_EQ(line(t, "| twin: ZN first |"), "| twin: ZN first | 19.0 | 1.79 | 11.42 | 12.74 | 2.549 | 0/10 | 2.19 |");
  EXPECT_EQ(line(t, "| twin: ZN edge |"), "| twin: ZN edge | 215.3 | 0.57 | 129.16 | 453.30 | 9.204 | - | - |");
  EXPECT_EQ(line(t, "| twin: shipped |"), "| twin: shipped |  |  | 100.00 | 10.00 | 10.000 | - | - |");
}

TEST(ReportMdTune, WhatTheTwinFound) {
  ExperimentResults r = base();
  r.tune = tune_results(true);
  std::string md = report(r);
  std::string t = section(md, "## Ziegler-Nichols");
  EXPECT_TRUE(has(t, "**What the twin found.** Below Kp = 19.0 the robot drifts"));
  EXPECT_TRUE(has(t, "(1.79 s at Kp 19.0, 0.57 s at Kp 215.3)"));
  EXPECT_TRUE(has(t, "the stability edge (at Kp 256.0: lost the line) is the closer analogue"));
  EXPECT_FALSE(has(t, "No Kp of the grid"));
  EXPECT_EQ(line(section(md, "## Key figures"), "- **Ziegler-Nichols"),
            "- **Ziegler-Nichols on the twin**: the first sustained oscillation at Kp = 19.0 (T = 1.79 s), the loop's "
            "stability edge at Kp = 215.3 (T = 0.57 s); the paper: K_u = 8.5, T_u = 0.4 s.");

  r.tune = tune_results(false);
  md = report(r);
  t = section(md, "## Ziegler-Nichols");
  EXPECT_TRUE(has(t, "**What the twin found.** No Kp of the grid gave a sustained oscillation by the criterion above."));
  EXPECT_FALSE(has(t, "Below Kp ="));
  EXPECT_EQ(line(section(md, "## Key figures"), "- **Ziegler-Nichols"),
            "- **Ziegler-Nichols on the twin**: no Kp of the grid gave a sustained oscillation; the paper: K_u = 8.5, "
            "T_u = 0.4 s.");
}

TEST(ReportMdTune, NoSweepNoSection) {
  ExperimentResults r = base();
  r.tune = tune_results(true);
  r.tune->points.clear();
  EXPECT_FALSE(has(report(r), "## Ziegler-Nichols"));
}

}  // namespace
