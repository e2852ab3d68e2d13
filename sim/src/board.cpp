#include "sim/board.h"

#include "sim/error.h"

namespace lmsim {

Board::Board(const std::string& elf_path, Hcsr04::ResponseFn sonar_fn)
    : mcu(elf_path), ir(mcu), sonar(mcu, std::move(sonar_fn)), bridge(mcu), uart(mcu), busy(mcu), button(mcu) {
  ir.set_mv(700, 700);
  uart.on_line([this](const SerialLine& l) {
    TelemetryRow r;
    if (!l.text.empty() && l.text[0] >= '0' && l.text[0] <= '9' && parse_telemetry_row(l.text, &r)) {
      const TimedRow row{l.t_s, r};
      if (on_row_) on_row_(row);
      if (keep_rows_) rows_.push_back(row);
    }
  });
}

bool Board::wait_for(const std::string& prefix, double timeout_ms, size_t from, std::string* line) {
  const uint64_t end = mcu.cycle() + Mcu::us_to_cycles(static_cast<uint64_t>(timeout_ms * 1000));
  size_t checked = from;
  while (true) {
    const auto& lines = uart.lines();
    for (; checked < lines.size(); ++checked) {
      if (lines[checked].text.rfind(prefix, 0) == 0) {
        if (line) *line = lines[checked].text;
        return true;
      }
    }
    if (mcu.cycle() >= end || mcu.crashed()) return false;
    mcu.run_until(std::min(end, mcu.cycle() + Mcu::us_to_cycles(1000)));
  }
}

void Board::boot(double timeout_ms) {
  if (!wait_for("# eeprom:", timeout_ms))
    throw SimError("the firmware printed no boot message within " + std::to_string(int(timeout_ms)) + " ms");
}

std::string Board::command(const std::string& line, double timeout_ms) {
  const size_t from = uart.lines().size();
  uart.send(line);
  const uint64_t end = mcu.cycle() + Mcu::us_to_cycles(static_cast<uint64_t>(timeout_ms * 1000));
  size_t checked = from;
  while (true) {
    const auto& lines = uart.lines();
    for (; checked < lines.size(); ++checked) {
      const std::string& t = lines[checked].text;
      if (t.rfind("OK", 0) == 0 || t.rfind("ERR", 0) == 0) return t;
    }
    if (mcu.cycle() >= end || mcu.crashed())
      throw SimError("no reply to '" + line + "' within " + std::to_string(int(timeout_ms)) + " ms");
    mcu.run_until(std::min(end, mcu.cycle() + Mcu::us_to_cycles(1000)));
  }
}

void Board::start_streaming() {
  const size_t from = uart.lines().size();
  uart.send("stream on");
  if (!wait_for(kTelemetryHeader, 2000, from)) throw SimError("the firmware did not start streaming telemetry");
}

}  // namespace lmsim
