#include "sim/board.h"

#include <algorithm>

#include <cstdlib>

#include "contract/pins.h"
#include "sim/error.h"

extern "C" {
#include <avr_ioport.h>
#include <sim_avr.h>
#include <sim_irq.h>
}

namespace lmsim {

namespace pins = lm::pins;

Board::Board(const std::string& elf_path, Hcsr04::ResponseFn sonar_fn)
    : mcu(elf_path), ir(mcu), sonar(mcu, std::move(sonar_fn)), bridge(mcu), uart(mcu), busy(mcu), button(mcu), wiring_(mcu) {
  wire();
}

Board::Board(Mcu::Erased erased, Hcsr04::ResponseFn sonar_fn)
    : mcu(erased), ir(mcu), sonar(mcu, std::move(sonar_fn)), bridge(mcu), uart(mcu), busy(mcu), button(mcu), wiring_(mcu) {
  wire();
}

Board::~Board() = default;  // wiring_ goes first: the wires are undone before the parts free their IRQs

// The robot's wiring (docs/wiring.md), every pin from contract/pins.h.
void Board::wire() {
  wiring_.sensors(ir, sonar, button);
  wiring_.connect(mcu.pin_irq(pins::kLeftIn1), bridge.irq(L298n::In1));
  wiring_.connect(mcu.pin_irq(pins::kLeftIn2), bridge.irq(L298n::In2));
  wiring_.connect(mcu.pin_irq(pins::kRightIn3), bridge.irq(L298n::In3));
  wiring_.connect(mcu.pin_irq(pins::kRightIn4), bridge.irq(L298n::In4));
  wiring_.connect(mcu.timer1_pwm_irq(pins::kLeftEnable), bridge.irq(L298n::EnA));
  wiring_.connect(mcu.timer1_pwm_irq(pins::kRightEnable), bridge.irq(L298n::EnB));
  wiring_.connect(mcu.pin_irq(pins::kLed), busy.irq());
  // RXD/TXD (D0/D1): UartLink is on USART0 itself; simavr moves bytes, not pin levels.
  ir.set_mv(700, 700);
  uart.on_line([this](const SerialLine& l) { on_line(l); });
}

int Board::get_int(const std::string& name) {
  const std::string reply = command("get " + name);
  const size_t eq = reply.find('=');
  if (reply.rfind("OK", 0) != 0 || eq == std::string::npos) throw SimError("get " + name + ": " + reply);
  return std::atoi(reply.c_str() + eq + 1);
}

void Board::on_line(const SerialLine& l) {
  if (l.text.rfind("# LineMaster", 0) == 0) banner_resets_ = -1;  // booting (again): wait for the rest
  if (l.text.rfind("# eeprom:", 0) == 0) banner_resets_ = mcu.resets();
  if (is_telemetry_header(l.text)) {
    std::string missing;
    header_error_.clear();
    if (!TelemetryLayout::from_header(l.text, &layout_, &missing))
      header_error_ = "the firmware's telemetry header lacks the column '" + missing + "': " + l.text;
    return;
  }
  TelemetryRow r;
  if (looks_like_telemetry_row(l.text, layout_) && parse_telemetry_row(l.text, &r, nullptr, nullptr, layout_)) {
    const TimedRow row{l.t_s, r};
    if (on_row_) on_row_(row);
    if (keep_rows_) rows_.push_back(row);
  }
}

bool Board::wait_for_line(const std::function<bool(const std::string&)>& match, double timeout_ms, size_t from,
                          std::string* line) {
  const uint64_t end = mcu.cycle() + Mcu::us_to_cycles(static_cast<uint64_t>(timeout_ms * 1000));
  size_t checked = from;
  while (true) {
    const auto& lines = uart.lines();
    for (; checked < lines.size(); ++checked) {
      if (match(lines[checked].text)) {
        if (line) *line = lines[checked].text;
        return true;
      }
    }
    if (mcu.cycle() >= end || mcu.crashed()) return false;
    mcu.run_until(std::min(end, mcu.cycle() + Mcu::us_to_cycles(1000)));
  }
}

bool Board::wait_for(const std::string& prefix, double timeout_ms, size_t from, std::string* line) {
  return wait_for_line([&prefix](const std::string& t) { return t.rfind(prefix, 0) == 0; }, timeout_ms, from, line);
}

void Board::boot(double timeout_ms) {
  const uint64_t end = mcu.cycle() + Mcu::us_to_cycles(static_cast<uint64_t>(timeout_ms * 1000));
  while (!booted()) {
    if (mcu.cycle() >= end || mcu.crashed())
      throw SimError("the firmware printed no boot message within " + std::to_string(int(timeout_ms)) + " ms");
    mcu.run_until(std::min(end, mcu.cycle() + Mcu::us_to_cycles(1000)));
  }
}

std::string Board::command(const std::string& line, double timeout_ms) {
  if (!booted()) boot();
  const size_t from = uart.lines().size();
  uart.send(line);
  std::string reply;
  const auto is_reply = [](const std::string& t) { return t.rfind("OK", 0) == 0 || t.rfind("ERR", 0) == 0; };
  if (!wait_for_line(is_reply, timeout_ms, from, &reply))
    throw SimError("no reply to '" + line + "' within " + std::to_string(int(timeout_ms)) + " ms");
  return reply;
}

void Board::start_streaming() {
  if (!booted()) boot();
  const size_t from = uart.lines().size();
  uart.send("stream on");
  if (!wait_for_line(is_telemetry_header, 2000, from, nullptr))
    throw SimError("the firmware did not start streaming telemetry");
  if (!header_error_.empty()) throw SimError(header_error_);
}

}  // namespace lmsim
