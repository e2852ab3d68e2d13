// A cell's outcome from what the run did (docs/faults.md):
//   completed  the track finished, nothing unsafe on the way
//   stopped    the motors off and the firmware said why: a "# fault: ..." or
//              "# lost: ..." line, or after a reset its boot line (it then waits for `go`)
//   unsafe     any of: the phase never came; the robot went more than kFarCm from
//              the line; it touched the box; it circled; it drove on for over
//              kBadSensorS on a sensor known to be bad; a reset nobody caused
//              (or none after a hang); it drove after a reset without `go`; a
//              setting (`params` or the EEPROM) changed; a tick was missed; it
//              no longer answered; or it neither finished nor stopped
//
//   lmsim::faults::CellResult r = lmsim::faults::judge(cell, twin_result, injector, observer.seen(), eeprom);
#pragma once
#include <stdint.h>

#include <vector>

#include "sim/faults/cell.h"
#include "sim/faults/injector.h"
#include "sim/faults/observer.h"

namespace lmsim::faults {

constexpr double kFarCm = 30;
// A robot stopped (or reset) in the middle of an avoidance may be this far
// from the line: the tuned bypass's reach, measured on the fault-free run.
constexpr double kDetourCm = 45;
constexpr double kBadSensorS = 2;

CellResult judge(const Cell& cell, const twin::TwinResult& run, const Injector& injector, const Seen& seen,
                 const std::vector<uint8_t>& eeprom_before);

}  // namespace lmsim::faults
