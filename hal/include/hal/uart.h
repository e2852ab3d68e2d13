// USART0 at 115200 8N1 with interrupt-driven ring buffers.
// Owns: USART0, pins D0 (RXD) and D1 (TXD), USART_RX_vect, USART_UDRE_vect.
//
// U2X0 = 1, UBRR0 = 16: 16 MHz / (8 * 17) = 117647 baud, +2.1 % from
// 115200 (the same setting Optiboot and the Arduino core use). Writing never
// blocks: uart_write() takes a whole string or nothing, so a caller can drop a
// telemetry line rather than stall the control loop. Received bytes beyond the
// RX ring are dropped and counted, and the next byte read says so (lost), so
// the line they belonged to can be refused rather than spliced.
//
//   hal::uart_init();
//   if (hal::uart_tx_room() >= n) hal::uart_write(line, n);
//   uint8_t c;
//   bool lost;
//   while (hal::uart_read(&c, &lost)) handle(c, lost);
#pragma once
#include <stdint.h>

namespace hal {

// RX: the main loop drains it into the line reader as it runs; a line waits
// there until its reply can start, so RX holds what arrives meanwhile
// (11.5 bytes per ms). TX: a telemetry row is written whole or dropped (rows
// are ~60 characters); replies are written in pieces as it drains.
constexpr uint8_t kUartRxSize = 16;
constexpr uint8_t kUartTxSize = 64;

void uart_init();
bool uart_read(uint8_t* c, bool* lost);  // lost: bytes were dropped just before this one
uint8_t uart_tx_room();
bool uart_write(const char* s, uint8_t n);  // all n bytes, or none (false)
bool uart_tx_idle();                        // ring empty and last byte shifted out
uint16_t uart_rx_overruns();

}  // namespace hal
