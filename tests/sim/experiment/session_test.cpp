#include "sim/experiment/session.h"

#include <gtest/gtest.h>

#include "sim/error.h"
#include "sim/experiment/report_md.h"

#ifndef LM_FIRMWARE_VARIANT_ELF
#error "LM_FIRMWARE_VARIANT_ELF must name linemaster_variant.elf (tests/sim/CMakeLists.txt)"
#endif

namespace {

using namespace lmsim::experiment;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

SessionOptions obstacle_run(const std::string& elf) {
  SessionOptions o;
  o.experiment = "obstacle";
  o.quick = true;
  o.trials = 1;
  o.jobs = 2;
  o.configs = {"tuned"};
  o.elf = elf;
  o.quiet = true;
  o.command_line = "lmsim experiment obstacle --quick --trials 1 --config tuned";
  return o;
}

// The report quotes the firmware under test: the variant's 30 cm threshold, not
// the 25 cm of linemaster.elf or of the host build of core/.
TEST(ExperimentSession, TheReportQuotesTheElfUnderTest) {
  const ExperimentResults r = run_session(obstacle_run(LM_FIRMWARE_VARIANT_ELF));
  EXPECT_EQ(r.meta.firmware.at("tuned").at("obstacle_mm"), "300");
  EXPECT_EQ(r.meta.firmware.at("paper").at("obstacle_mm"), "200");  // the paper's settings come from it too
  ASSERT_EQ(r.obstacle.at("tuned").rows.size(), 4u);
  EXPECT_EQ(r.obstacle.at("tuned").rows[0].threshold_cm, 30);
  const std::string md = results_markdown(r, "results", false);
  EXPECT_TRUE(has(md, "| 10 cm | twin `tuned` (threshold 30 cm) |")) << md;
  EXPECT_TRUE(has(md, "fall below a 30 cm threshold")) << md;
  EXPECT_FALSE(has(md, "25 cm")) << md;
  EXPECT_FALSE(has(md, "threshold 25")) << md;
  // what did not run is absent, not "-"
  EXPECT_TRUE(r.tracking.empty());
  EXPECT_FALSE(r.tune);
  EXPECT_FALSE(has(md, "## Table IV"));
}

TEST(ExperimentSession, ANonElfIsOneClearError) {
  SessionOptions o = obstacle_run(std::string(LM_SOURCE_DIR) + "/README.md");
  EXPECT_THROW(run_session(o), lmsim::SimError);
}

}  // namespace
