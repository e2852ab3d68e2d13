// The simulated LineMaster board, as a simavr board file: the MCU and every
// part, wired pin for pin from the pin map (contract/pins.h, docs/wiring.md).
// The parts only name their own IRQ lines; the board alone connects them:
//   IR sensors (TCRT5000)  left, right  -> ADC inputs of A0, A1
//   HC-SR04                TRIG <- D2, ECHO -> D3
//   L298N                  IN1..IN4 <- D4..D7, ENA/ENB <- Timer1 OC1A (D9) / OC1B (D10) duty
//   push-button            -> D8
//   busy LED watcher       <- D13
//   USB serial             USART0 (UartLink)
// plus helpers to talk to the firmware.
//
//   lmsim::Board b(elf);
//   b.boot();
//   b.command("set base_pwm 120");        // "OK base_pwm=120"
//   b.ir.set_mv(2200, 700);
//   b.run_ms(500);
//   const auto& rows = b.telemetry();     // rows the firmware streamed
#pragma once
#include <stdint.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sim/mcu.h"
#include "sim/parts/busy_pin.h"
#include "sim/parts/button.h"
#include "sim/wiring.h"
#include "sim/parts/hcsr04.h"
#include "sim/parts/ir_sensors.h"
#include "sim/parts/l298n.h"
#include "sim/parts/uart_link.h"
#include "sim/telemetry_csv.h"

struct avr_irq_t;

namespace lmsim {

struct TimedRow {
  double t_s;  // simulated time the row arrived
  TelemetryRow row;
};

class Board {
 public:
  explicit Board(const std::string& elf_path, Hcsr04::ResponseFn sonar = nullptr);
  // An erased chip with every part wired: for tests that drive the pins
  // themselves (load a program with mcu.load_hex() first).
  explicit Board(Mcu::Erased, Hcsr04::ResponseFn sonar = nullptr);
  ~Board();
  Board(const Board&) = delete;
  Board& operator=(const Board&) = delete;

  void run_ms(double ms) { mcu.run_for_us(static_cast<uint64_t>(ms * 1000)); }
  // Runs until the firmware has printed its boot lines, "# LineMaster ..."
  // then "# eeprom: ..." (throws after timeout). Nothing may be written to it
  // before: on a Nano, Optiboot reads whatever arrives in its first second as
  // programming commands; command() and start_streaming() wait for the banner
  // themselves, also after a reset.
  void boot(double timeout_ms = 500);
  bool booted() const { return banner_resets_ == mcu.resets(); }  // the banner since the last reset
  // Sends a line and runs until a line starting "OK" or "ERR" arrives; returns
  // it (throws SimError on timeout).
  std::string command(const std::string& line, double timeout_ms = 3000);
  // A parameter's value from `get NAME` ("OK NAME=VALUE"); throws SimError on any other reply.
  int get_int(const std::string& name);
  // Runs until a line starting with prefix arrives after index `from`.
  bool wait_for(const std::string& prefix, double timeout_ms, size_t from = 0, std::string* line = nullptr);
  // `stream on` and wait for the header; throws SimError when none comes or
  // it lacks one of the contract's columns.
  void start_streaming();

  const std::vector<TimedRow>& telemetry() const { return rows_; }
  // Called for every telemetry row as it arrives.
  void on_row(std::function<void(const TimedRow&)> f) { on_row_ = std::move(f); }
  // false: rows are passed to on_row only, not kept (long runs).
  void keep_rows(bool keep) { keep_rows_ = keep; }
  void clear_telemetry() { rows_.clear(); }
  const TelemetryRow* last_row() const { return rows_.empty() ? nullptr : &rows_.back().row; }
  // The columns as the firmware's last header line laid them out (the contract's before one arrives).
  const TelemetryLayout& telemetry_layout() const { return layout_; }

  Mcu mcu;
  IrSensors ir;
  Hcsr04 sonar;
  L298n bridge;
  UartLink uart;
  BusyPin busy;
  Button button;

 private:
  bool wait_for_line(const std::function<bool(const std::string&)>& match, double timeout_ms, size_t from,
                     std::string* line);
  void wire();
  void on_line(const SerialLine& l);

  Wiring wiring_;  // after the parts: destroyed first
  TelemetryLayout layout_;
  std::string header_error_;  // the last header lacked a column: why
  std::vector<TimedRow> rows_;
  std::function<void(const TimedRow&)> on_row_;
  bool keep_rows_ = true;
  int banner_resets_ = -1;  // mcu.resets() when "# eeprom:" last came
};

}  // namespace lmsim
