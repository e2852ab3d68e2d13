#include "names.h"

#include "hal/progmem.h"
#include "text.h"

namespace lm {
namespace {

LM_FLASH_STRING(kRunStates, LM_RUN_STATE_NAMES);
// In enum order (core/calibration.h, record.h, core/sensor_watch.h).
LM_FLASH_STRING(kCalStatus, "ok\0too-few-samples\0noisy\0low-contrast\0inverted\0no-signal");
LM_FLASH_STRING(kLoadResults, "ok\0empty\0bad-magic\0bad-version\0bad-length\0bad-crc\0bad-value");
LM_FLASH_STRING(kFaults,
                "-\0left IR at the rail\0right IR at the rail\0left IR stuck\0right IR stuck\0"
                "left IR noisy\0right IR noisy\0steering saturated (a stalled motor or a stuck sensor)\0"
                "sonar not answering\0sonar stuck near (still ahead after turning away)\0"
                "line lost 5 times in 5 s");

}  // namespace

const char* run_state_flash_name(RunState s) { return flash_string_at(kRunStates, static_cast<uint8_t>(s), kRunStateCount); }

const char* state_flash_name(State s, bool running) { return run_state_flash_name(run_state(s, running)); }

const char* fault_flash_name(Fault f) { return flash_string_at(kFaults, static_cast<uint8_t>(f), 11); }

const char* cal_status_flash_name(CalStatus s) { return flash_string_at(kCalStatus, static_cast<uint8_t>(s), 6); }

const char* load_result_flash_name(LoadResult r) { return flash_string_at(kLoadResults, static_cast<uint8_t>(r), 7); }

}  // namespace lm
