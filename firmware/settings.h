// Everything the firmware keeps across resets: the core configuration and the
// sensor calibration. One instance lives in the application; the pilot reads
// it through a pointer, so there is a single copy in SRAM.
#pragma once
#include "core/calibration.h"
#include "core/config.h"

namespace lm {

struct Settings {
  Config config;
  Calibration cal;
};

inline Settings default_settings() { return Settings{tuned_config(), default_calibration()}; }

}  // namespace lm
