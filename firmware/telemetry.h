// The telemetry CSV, one row per control tick while streaming. It is also the
// format of recorded traces: `lmsim replay` feeds the recorded inputs back to
// the firmware and compares its decisions (state, PWM) with the recorded ones.
//
// Columns (docs/serial.md):
//   t_ms      firmware clock at the tick
//   raw_l/r   last ADC sample of the tick (0..1023)
//   filt_l/r  5-sample median the controller used
//   echo_us   echo widths of the pings that ended since the previous row,
//             ';'-separated; '-' none ended; 'none' no echo; 'noresp'; 'stuck'
//   dist_mm   distance of each of those pings, ';'-separated in the same order
//             (the latest, kept, when none ended): mm, '<20', '>4000', 'none', 'fault'
//   state     FOLLOW DETECT AVOID RECOVER SEARCH, IDLE when stopped, CAL, TUNE
//   seen      1 when the line is seen (or tracked between the sensors)
//   err       line error in permille (+ = line to the left)
//   u         controller output, PWM counts
//   pwm_l/r   duty 0..255
//   dir       left then right: F forward, R reverse, B brake, C coast
//
//   lm::Text t(buf, sizeof buf);
//   lm::telemetry_row(t, now_ms, raw_l, raw_r, out, echoes, n);
#pragma once
#include <stdint.h>

#include "core/pilot.h"
#include "text.h"

namespace lm {

void telemetry_header(Text& out);
void telemetry_row(Text& out, uint32_t t_ms, uint16_t raw_l, uint16_t raw_r, const PilotOutputs& p,
                   const EchoSample* echoes, uint8_t echo_count, uint16_t speed_cm_s);
// `stream plot`: the same tick for the Arduino IDE's Serial Plotter, numbers
// only as label:value pairs (docs/serial.md): line error (permille),
// controller output, both duties signed by direction (0 braking), the latest
// distance in cm (400: nothing in range), the state as its contract number.
//   err:151 u:17 pwm_l:127 pwm_r:161 dist_cm:400 state:0
void telemetry_plot_row(Text& out, const PilotOutputs& p);

}  // namespace lm
