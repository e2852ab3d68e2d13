#include "settings.h"

#include "hal/progmem.h"

namespace lm {
namespace {

constexpr Settings kDefaults LM_FLASH = default_settings();
constexpr Config kPaper LM_FLASH = paper_config();

}  // namespace

void load_defaults(Settings* s) { lm_flash_copy(s, &kDefaults, sizeof(Settings)); }

void load_preset(Config* c, bool paper) { lm_flash_copy(c, paper ? &kPaper : &kDefaults.config, sizeof(Config)); }

void load_default_calibration(Calibration* c) { lm_flash_copy(c, &kDefaults.cal, sizeof(Calibration)); }

}  // namespace lm
