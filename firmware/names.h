// Names the firmware prints, as flash strings: the run states from
// contract/states.h, calibration and EEPROM results.
#pragma once
#include "contract/states.h"
#include "core/calibration.h"
#include "core/sensor_watch.h"
#include "record.h"

namespace lm {

const char* state_flash_name(State s, bool running);  // "IDLE" when not running
const char* run_state_flash_name(RunState s);
const char* fault_flash_name(Fault f);                // "left IR at the rail" ...
const char* cal_status_flash_name(CalStatus s);
const char* load_result_flash_name(LoadResult r);

}  // namespace lm
