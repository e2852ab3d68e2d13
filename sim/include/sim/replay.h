// Firmware-in-the-loop replays.
//
// replay_waveform(): feeds a scripted waveform (sim/waveform.h) to the real
//   firmware: IR millivolts, the HC-SR04's target, serial commands at their
//   times. The firmware streams telemetry; every tick becomes a ReplayTick.
//
// replay_trace(): feeds a telemetry log recorded from a robot's serial port
//   back to the firmware, tick by tick (recorded inputs at the recorded ticks,
//   parameters from the log's "# name=value" dump and from "OK name=value"
//   replies to `set` while streaming, go/stop where the recorded state leaves or
//   enters IDLE), and compares the firmware's decisions (state, PWM,
//   direction) with the recorded ones. The log is checked first (trace_plan.h);
//   a row the firmware dropped is a gap: its tick gets the inputs of the row
//   before, is not compared, and the comparison carries on after it. Commands
//   other than set/go/stop typed during the recording (e.g. `defaults`) leave
//   no trace in the log and are not reproduced.
//
//   lmsim::ReplayOptions opt;
//   opt.elf = "build/avr/bin/linemaster.elf";
//   lmsim::ReplayResult r = lmsim::replay_waveform(lmsim::read_waveform(path), opt);
//   lmsim::write_replay_csv(std::cout, r.ticks);
#pragma once
#include <stdint.h>

#include <ostream>
#include <string>
#include <vector>

#include "sim/parts/uart_link.h"
#include "sim/telemetry_csv.h"
#include "sim/trace_plan.h"
#include "sim/waveform.h"
#include "sim/wheel_command.h"

namespace lmsim {

struct ReplayOptions {
  std::string elf;
  bool go = true;          // waveforms: send "go" at t = 0
  double tail_ms = 200;    // waveforms: keep running this long after the last row
  std::string vcd_path;    // GTKWave trace of the pins, if set
};

struct ReplayTick {
  double t_ms;          // tick time on the replay clock (firmware millis - start)
  TelemetryRow row;     // what the firmware reported for the tick
  WheelCommand bridge;  // what the L298N inputs showed right after it
};

struct ReplayResult {
  std::vector<ReplayTick> ticks;
  std::vector<SerialLine> serial;  // everything the firmware printed
};

ReplayResult replay_waveform(const Waveform& w, const ReplayOptions& opt);

struct Divergence {
  size_t row;        // index into the recorded rows
  int line;          // source line in the trace
  uint32_t t_ms;     // recorded time
  std::string field; // "state", "pwm_l", "pwm_r", "dir" or "missing"
  std::string recorded;
  std::string simulated;
};

struct TraceReplay {
  size_t compared = 0;
  size_t matching = 0;
  std::vector<Divergence> divergences;
  std::vector<std::string> warnings;  // e.g. parameters this firmware does not know
  std::vector<TraceGap> gaps;         // rows the recording lacks (dropped by the firmware), not compared
  size_t dropped = 0;                 // rows missing in all
  ReplayResult result;
};

TraceReplay replay_trace(const TelemetryLog& log, const std::string& name, const ReplayOptions& opt);

void write_replay_csv(std::ostream& out, const std::vector<ReplayTick>& ticks);
void write_serial_log(std::ostream& out, const std::vector<SerialLine>& lines);

}  // namespace lmsim
