#include "sim/parts/uart_link.h"

#include "sim/mcu.h"

extern "C" {
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_cycle_timers.h>
#include <sim_time.h>
#include <sim_irq.h>
}

namespace lmsim {

UartLink::UartLink(Mcu& mcu) : mcu_(mcu) {
  avr_t* avr = mcu.avr();
  uint32_t flags = 0;
  avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
  flags &= ~(AVR_UART_FLAG_POLL_SLEEP | AVR_UART_FLAG_STDIO);  // no usleep, no console echo
  avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
  in_ = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
  out_ = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT);
  avr_irq_register_notify(out_, &UartLink::on_output, this);
  mcu.on_reset([this] {
    armed_ = false;  // simavr dropped our timer
    if (!queue_.empty()) arm();
  });
}

void UartLink::send(const std::string& line) { send_raw(line + "\n"); }

void UartLink::send_raw(const std::string& bytes) {
  for (char c : bytes) queue_.push_back(static_cast<uint8_t>(c));
  if (!armed_) arm();
}

void UartLink::arm() {
  armed_ = true;
  avr_cycle_timer_register_usec(
      mcu_.avr(), kByteUs,
      [](avr_t* avr, avr_cycle_count_t when, void* s) -> avr_cycle_count_t {
        auto* self = static_cast<UartLink*>(s);
        if (self->queue_.empty()) {
          self->armed_ = false;
          return 0;
        }
        avr_raise_irq(self->in_, self->queue_.front());
        self->queue_.pop_front();
        if (self->queue_.empty()) {
          self->armed_ = false;
          return 0;
        }
        return when + avr_usec_to_cycles(avr, kByteUs);
      },
      this);
}

void UartLink::on_output(avr_irq_t* /*irq*/, uint32_t value, void* self) {
  auto* p = static_cast<UartLink*>(self);
  const char c = static_cast<char>(value & 0xFF);
  ++p->bytes_out_;
  if (p->on_byte_) p->on_byte_(static_cast<uint8_t>(c));
  if (c == '\n') {
    SerialLine l{p->mcu_.time_s(), p->partial_};
    if (!l.text.empty() && l.text.back() == '\r') l.text.pop_back();
    p->partial_.clear();
    if (p->on_line_) p->on_line_(l);
    if (p->keep_) p->lines_.push_back(std::move(l));
  } else {
    p->partial_ += c;
  }
}

std::vector<std::string> UartLink::find(const std::string& prefix, size_t from) const {
  std::vector<std::string> out;
  for (size_t i = from; i < lines_.size(); ++i)
    if (lines_[i].text.rfind(prefix, 0) == 0) out.push_back(lines_[i].text);
  return out;
}

}  // namespace lmsim
