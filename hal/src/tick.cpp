#include "hal/tick.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <util/atomic.h>

#include "hal/ultrasonic.h"

namespace hal {
namespace {
volatile uint32_t millis_;
volatile uint16_t period_ms_ = 50;
volatile uint16_t countdown_ = 50;
volatile bool tick_flag_;
volatile uint16_t missed_;
}  // namespace

void tick_init(uint16_t period_ms) {
  tick_set_period(period_ms);
  countdown_ = period_ms_;
  TCCR2A = _BV(WGM21);               // CTC, TOP = OCR2A
  TCCR2B = _BV(CS22) | _BV(CS20);    // clk/128
  OCR2A = 124;                       // 125 counts = 1 ms
  TIMSK2 = _BV(OCIE2A);
  set_sleep_mode(SLEEP_MODE_IDLE);
}

void tick_set_period(uint16_t period_ms) {
  if (period_ms == 0) period_ms = 1;
  if (period_ms > 1000) period_ms = 1000;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { period_ms_ = period_ms; }
}

bool tick_take() {
  bool taken;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    taken = tick_flag_;
    tick_flag_ = false;
  }
  return taken;
}

uint32_t millis() {
  uint32_t ms;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { ms = millis_; }
  return ms;
}

uint16_t ticks_missed() {
  uint16_t m;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { m = missed_; }
  return m;
}

void sleep_idle() {
  // Interrupts stay enabled; any ISR (tick, UART, ADC, echo) wakes the CPU.
  sleep_enable();
  sleep_cpu();
  sleep_disable();
}

ISR(TIMER2_COMPA_vect) {
  millis_ = millis_ + 1;
  ultrasonic_on_ms();
  if (--countdown_ == 0) {
    countdown_ = period_ms_;
    if (tick_flag_) missed_ = missed_ + 1;
    tick_flag_ = true;
  }
}

}  // namespace hal
