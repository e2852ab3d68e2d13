// The telemetry CSV the firmware streams (`stream on`): its columns, defined
// once. The firmware prints kTelemetryHeader-text before the first row; host
// tools find columns by these names in the header the firmware printed.
// docs/serial.md says what each column holds.
//
//   lm::TelemetryColumn c = lm::TelemetryColumn::State;
//   // host: the index of "state" in the header line the ELF printed
#pragma once
#include <stdint.h>

namespace lm {

enum class TelemetryColumn : uint8_t {
  TMs = 0,   // t_ms      firmware clock at the tick
  RawL,      // raw_l     last ADC sample of the tick, left (0..1023)
  RawR,      // raw_r
  FiltL,     // filt_l    median the controller used
  FiltR,     // filt_r
  EchoUs,    // echo_us   widths of the pings that ended since the last row, ';'-separated
  DistMm,    // dist_mm   the firmware's distance for each of those pings, same order
  State,     // state     FOLLOW .. SEARCH, IDLE (contract/states.h)
  Seen,      // seen      1 when the line is seen or tracked between the sensors
  Err,       // err       line error, permille (+ = line to the left)
  U,         // u         controller output, PWM counts
  PwmL,      // pwm_l     duty 0..255
  PwmR,      // pwm_r
  Dir,       // dir       left then right: F forward, R reverse, B brake, C coast
};
constexpr uint8_t kTelemetryColumns = 14;

// The header line, without its line ending.
#define LM_TELEMETRY_HEADER "t_ms,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,state,seen,err,u,pwm_l,pwm_r,dir"

}  // namespace lm
