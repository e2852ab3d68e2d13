// Names the firmware prints, as flash strings (the core's *_name() functions
// return ordinary strings, which on the AVR would be copied into SRAM).
#pragma once
#include "core/calibration.h"
#include "core/obstacle_fsm.h"
#include "record.h"

namespace lm {

const char* state_flash_name(State s, bool running);  // "IDLE" when not running
const char* cal_status_flash_name(CalStatus s);
const char* load_result_flash_name(LoadResult r);

}  // namespace lm
