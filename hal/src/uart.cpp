#include "hal/uart.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

namespace hal {
namespace {

inline uint8_t next(uint8_t i, uint8_t size) { return static_cast<uint8_t>(i + 1 == size ? 0 : i + 1); }

uint8_t rx_[kUartRxSize];
volatile uint8_t rx_head_, rx_tail_;
uint8_t tx_[kUartTxSize];
volatile uint8_t tx_head_, tx_tail_;
volatile uint16_t rx_overruns_;
constexpr uint8_t kNoLoss = 0xFF;
volatile uint8_t lost_at_ = kNoLoss;  // RX index of the first byte after a loss (where the dropped one would have gone)

}  // namespace

void uart_init() {
  UCSR0A = _BV(U2X0);  // before UBRR0: simavr 1.6 works out the byte time when UBRR0 is written
  UBRR0 = 16;
  UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);                // 8N1
  UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
}

bool uart_read(uint8_t* c, bool* lost) {
  const uint8_t tail = rx_tail_;
  if (tail == rx_head_) return false;
  *lost = tail == lost_at_;
  if (*lost) lost_at_ = kNoLoss;
  *c = rx_[tail];
  rx_tail_ = next(tail, kUartRxSize);
  return true;
}

uint8_t uart_tx_room() {
  uint8_t used;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    const uint8_t head = tx_head_, tail = tx_tail_;
    used = static_cast<uint8_t>(head >= tail ? head - tail : kUartTxSize - tail + head);
  }
  return static_cast<uint8_t>(kUartTxSize - 1 - used);
}

bool uart_write(const char* s, uint8_t n) {
  if (uart_tx_room() < n) return false;
  uint8_t head = tx_head_;
  for (uint8_t i = 0; i < n; ++i) {
    tx_[head] = static_cast<uint8_t>(s[i]);
    head = next(head, kUartTxSize);
  }
  tx_head_ = head;
  UCSR0A = static_cast<uint8_t>(UCSR0A | _BV(TXC0));  // clear TX complete (write 1)
  UCSR0B |= _BV(UDRIE0);
  return true;
}

bool uart_tx_idle() {
  return tx_head_ == tx_tail_ && (UCSR0A & _BV(TXC0));
}

uint16_t uart_rx_overruns() {
  uint16_t n;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { n = rx_overruns_; }
  return n;
}

ISR(USART_RX_vect) {
  const uint8_t c = UDR0;
  const uint8_t n = next(rx_head_, kUartRxSize);
  if (n == rx_tail_) {
    rx_overruns_ = rx_overruns_ + 1;
    if (lost_at_ == kNoLoss) lost_at_ = rx_head_;
    return;
  }
  rx_[rx_head_] = c;
  rx_head_ = n;
}

ISR(USART_UDRE_vect) {
  const uint8_t tail = tx_tail_;
  if (tail == tx_head_) {
    UCSR0B &= static_cast<uint8_t>(~_BV(UDRIE0));
    return;
  }
  UDR0 = tx_[tail];
  tx_tail_ = next(tail, kUartTxSize);
}

}  // namespace hal
