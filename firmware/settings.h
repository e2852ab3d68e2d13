// Everything the firmware keeps across resets: the core configuration and the
// sensor calibration. One instance lives in the application; the pilot reads
// it through a pointer, so there is a single copy in SRAM. The presets are
// copied in place from flash images (settings.cpp), never built on the stack.
//
//   lm::Settings s;
//   lm::load_defaults(&s);              // tuned configuration, built-in calibration, nominal robot
//   lm::load_preset(&s.config, true);   // the paper's configuration
#pragma once
#include "core/calibration.h"
#include "core/config.h"

namespace lm {

struct Settings {
  Config config;    // the algorithm: `defaults` replaces it
  Calibration cal;  // the sensors' levels: `cal ...`
  Robot robot;      // this robot's motion: `cal auto`, `set track_mm`
};
// No padding on either target: the EEPROM record's payload is this image.
static_assert(sizeof(Settings) == sizeof(Config) + sizeof(Calibration) + sizeof(Robot), "Settings has no padding");

constexpr Settings default_settings() { return Settings{tuned_config(), default_calibration(), nominal_robot()}; }

void load_defaults(Settings* s);
void load_preset(Config* c, bool paper);
void load_default_calibration(Calibration* c);

}  // namespace lm
