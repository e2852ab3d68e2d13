// The Nano's USB serial port, seen from the host: captures every line the
// firmware prints (stamped with simulated time) and types command lines into
// it, one byte per 100 us (about the line rate) so the firmware's RX buffer is
// never overrun.
//
//   lmsim::UartLink uart(mcu);
//   uart.send("set kp 5");
//   mcu.run_for_us(20000);
//   for (const auto& l : uart.lines()) std::cout << l.t_s << " " << l.text << "\n";
#pragma once
#include <stdint.h>

#include <deque>
#include <functional>
#include <string>
#include <vector>

struct avr_irq_t;

namespace lmsim {

class Mcu;

struct SerialLine {
  double t_s;
  std::string text;
};

class UartLink {
 public:
  // One byte per 100 us: slower than the UART drains (simavr frames a byte as
  // 11 bits, 93.5 us at UBRR 16 with U2X), so its 64-byte input FIFO never overflows.
  static constexpr uint32_t kByteUs = 100;

  explicit UartLink(Mcu& mcu);
  void send(const std::string& line);        // '\n' appended
  void send_raw(const std::string& bytes);   // exactly these bytes
  bool idle() const { return queue_.empty(); }
  const std::vector<SerialLine>& lines() const { return lines_; }
  void clear() { lines_.clear(); }
  void on_line(std::function<void(const SerialLine&)> f) { on_line_ = std::move(f); }
  void keep_lines(bool keep) { keep_ = keep; }  // false: only on_line sees them
  // Raw bytes as they leave the MCU (for a pty).
  void on_byte(std::function<void(uint8_t)> f) { on_byte_ = std::move(f); }
  uint64_t bytes_out() const { return bytes_out_; }

  // Lines starting with prefix, since index `from`.
  std::vector<std::string> find(const std::string& prefix, size_t from = 0) const;

 private:
  static void on_output(avr_irq_t* irq, uint32_t value, void* self);
  void arm();

  Mcu& mcu_;
  avr_irq_t* in_ = nullptr;
  avr_irq_t* out_ = nullptr;
  std::deque<uint8_t> queue_;
  bool armed_ = false;
  std::string partial_;
  std::vector<SerialLine> lines_;
  bool keep_ = true;
  std::function<void(const SerialLine&)> on_line_;
  std::function<void(uint8_t)> on_byte_;
  uint64_t bytes_out_ = 0;
};

}  // namespace lmsim
