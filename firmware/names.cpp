#include "names.h"

#include "hal/progmem.h"
#include "text.h"

namespace lm {
namespace {

LM_FLASH_STRING(kRunStates, LM_RUN_STATE_NAMES);
// In enum order (core/calibration.h, record.h).
LM_FLASH_STRING(kCalStatus, "ok\0too-few-samples\0noisy\0low-contrast\0inverted");
LM_FLASH_STRING(kLoadResults, "ok\0empty\0bad-magic\0bad-version\0bad-length\0bad-crc\0bad-value");

}  // namespace

const char* state_flash_name(State s, bool running) {
  return flash_string_at(kRunStates, static_cast<uint8_t>(run_state(s, running)), kRunStateCount);
}

const char* cal_status_flash_name(CalStatus s) { return flash_string_at(kCalStatus, static_cast<uint8_t>(s), 5); }

const char* load_result_flash_name(LoadResult r) { return flash_string_at(kLoadResults, static_cast<uint8_t>(r), 7); }

}  // namespace lm
