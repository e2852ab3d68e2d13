#include "sim/experiment/results_firmware.h"

#include <gtest/gtest.h>

#include "sim/error.h"
#include "sim/experiment/protocol.h"

#ifndef LM_FIRMWARE_VARIANT_ELF
#error "LM_FIRMWARE_VARIANT_ELF must name linemaster_variant.elf (tests/sim/CMakeLists.txt)"
#endif

namespace {

using lmsim::SimError;
using namespace lmsim::experiment;

// The dump is what the ELF under test prints, under the configuration's commands.
TEST(ResultsFirmware, DumpOfThePresetsAndAConfigFile) {
  const ParamDump tuned = firmware_param_dump(LM_FIRMWARE_ELF, "tuned");
  const ParamDump paper = firmware_param_dump(LM_FIRMWARE_ELF, "paper");
  EXPECT_EQ(tuned.at("obstacle_mm"), "250");
  EXPECT_EQ(paper.at("obstacle_mm"), "200");
  EXPECT_EQ(paper.at("line_mode"), "binary");
  EXPECT_EQ(tuned.at("line_mode"), "weighted");
  const ParamDump spiral = firmware_param_dump(LM_FIRMWARE_ELF, resolve_config("tuned-paper-spiral").path);
  EXPECT_EQ(spiral.at("spiral0_mm"), "50");
  EXPECT_EQ(spiral.at("samples"), tuned.at("samples"));
}

// linemaster_variant.elf ships obstacle_mm 300: whatever quotes a setting quotes the ELF's.
TEST(ResultsFirmware, TheVariantsOwnThreshold) {
  const ParamDump tuned = firmware_param_dump(LM_FIRMWARE_VARIANT_ELF, "tuned");
  EXPECT_EQ(param_cm(tuned, "obstacle_mm"), "30 cm");
  const ParamDump paper_threshold =
      firmware_param_dump(LM_FIRMWARE_VARIANT_ELF, resolve_config("tuned-obstacle-200").path);
  for (const Ablation& a : ablations()) {
    if (a.config != "tuned-obstacle-200") continue;
    EXPECT_EQ(a.changes(paper_threshold, tuned), "obstacle threshold 20 cm (paper) instead of 30 cm");
  }
}

TEST(ResultsFirmware, NotAnElfOrARefusedCommand) {
  EXPECT_THROW(firmware_param_dump("/no/such.elf", "tuned"), std::exception);
  EXPECT_THROW(firmware_param_dump(LM_FIRMWARE_ELF, "no-such-preset"), SimError);
}

TEST(ResultsFirmware, SettingsInTheReportsUnits) {
  const ParamDump d = {{"obstacle_mm", "300"}, {"stop_ms", "400"}, {"kp", "100.000"}, {"kd", "0.180"},
                       {"line_mode", "weighted"}};
  EXPECT_EQ(param_cm(d, "obstacle_mm"), "30 cm");
  EXPECT_EQ(param_s(d, "stop_ms"), "0.4 s");
  EXPECT_EQ(param_value(d, "kp"), "100");
  EXPECT_EQ(param_value(d, "kd"), "0.18");
  EXPECT_DOUBLE_EQ(param_number(d, "kd"), 0.18);
  EXPECT_EQ(param_text(d, "line_mode"), "weighted");
  try {
    param_cm(d, "spiral_mm");
    ADD_FAILURE() << "a missing setting was quoted";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("'spiral_mm'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(param_number(d, "line_mode"), SimError);  // not a number
}

}  // namespace
