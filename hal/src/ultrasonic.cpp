#include "hal/ultrasonic.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#include "hal/timebase.h"

namespace hal {
namespace {

constexpr uint8_t kTrigBit = PD2;
constexpr uint8_t kEchoBit = PD3;
constexpr uint8_t kRiseTimeoutMs = 30;
constexpr uint8_t kStuckMs = 60;
constexpr uint32_t kNoEchoUs = 30000;

enum class Phase : uint8_t { Idle, Trigger, WaitRise, High, Stuck };

volatile Phase phase_ = Phase::Idle;
volatile uint16_t period_ms_ = 50;
volatile uint16_t since_ping_ms_;
volatile uint8_t phase_ms_;
volatile uint32_t rise_us_;

Echo pending_[kEchoPerTick];
volatile uint8_t n_pending_;
Echo tick_[kEchoPerTick];
volatile uint8_t n_tick_;

void push(EchoStatus status, uint16_t width_us) {
  if (n_pending_ >= kEchoPerTick) return;  // more pings than a tick can hold: keep the oldest
  pending_[n_pending_].status = status;
  pending_[n_pending_].width_us = width_us;
  n_pending_ = n_pending_ + 1;
}

bool echo_high() { return PIND & _BV(kEchoBit); }

void start_ping() {
  since_ping_ms_ = 0;
  phase_ = Phase::Trigger;
  PORTD |= _BV(kTrigBit);
  OCR0B = static_cast<uint8_t>(timebase_count() + 4);  // 12..16 us
  TIFR0 = _BV(OCF0B);
  TIMSK0 |= _BV(OCIE0B);
}

}  // namespace

void ultrasonic_init(uint16_t period_ms) {
  DDRD |= _BV(kTrigBit);
  PORTD &= static_cast<uint8_t>(~_BV(kTrigBit));
  DDRD &= static_cast<uint8_t>(~_BV(kEchoBit));
  EICRA = (EICRA & static_cast<uint8_t>(~(_BV(ISC11) | _BV(ISC10)))) | _BV(ISC10);  // INT1 on any change
  EIFR = _BV(INTF1);
  EIMSK |= _BV(INT1);
  ultrasonic_set_period(period_ms);
  since_ping_ms_ = period_ms_;  // first ping at the first millisecond
}

void ultrasonic_set_period(uint16_t period_ms) {
  if (period_ms == 0) period_ms = 1;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { period_ms_ = period_ms; }
}

uint8_t ultrasonic_take(Echo* out) {
  uint8_t n;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    n = n_tick_;
    for (uint8_t i = 0; i < n; ++i) out[i] = tick_[i];
    n_tick_ = 0;
  }
  return n;
}

void ultrasonic_snapshot() {
  for (uint8_t i = 0; i < n_pending_; ++i) tick_[i] = pending_[i];
  n_tick_ = n_pending_;
  n_pending_ = 0;
}

void ultrasonic_on_ms() {
  if (since_ping_ms_ < 0xFFFF) since_ping_ms_ = since_ping_ms_ + 1;
  switch (phase_) {
    case Phase::Idle:
      if (since_ping_ms_ >= period_ms_) {
        if (echo_high()) {
          phase_ = Phase::Stuck;  // still high from before: never trigger into it
          phase_ms_ = 0;
        } else {
          start_ping();
        }
      }
      break;
    case Phase::Trigger:
      break;
    case Phase::WaitRise:
      if (++phase_ms_ > kRiseTimeoutMs) {
        push(EchoStatus::NoResponse, 0);
        phase_ = Phase::Idle;
      }
      break;
    case Phase::High:
      if (++phase_ms_ > kStuckMs) {
        push(EchoStatus::StuckHigh, 0);
        phase_ = Phase::Stuck;
        since_ping_ms_ = 0;
      }
      break;
    case Phase::Stuck:
      if (!echo_high()) {
        phase_ = Phase::Idle;
      } else if (since_ping_ms_ >= period_ms_) {
        push(EchoStatus::StuckHigh, 0);
        since_ping_ms_ = 0;
      }
      break;
  }
}

ISR(TIMER0_COMPB_vect) {
  PORTD &= static_cast<uint8_t>(~_BV(kTrigBit));
  TIMSK0 &= static_cast<uint8_t>(~_BV(OCIE0B));
  phase_ = Phase::WaitRise;
  phase_ms_ = 0;
}

ISR(INT1_vect) {
  const uint32_t now = micros();
  if (echo_high()) {
    if (phase_ == Phase::WaitRise) {
      rise_us_ = now;
      phase_ = Phase::High;
      phase_ms_ = 0;
    }
  } else if (phase_ == Phase::High) {
    const uint32_t width = now - rise_us_;
    if (width > kNoEchoUs) push(EchoStatus::NoEcho, 0);
    else push(EchoStatus::Ok, static_cast<uint16_t>(width));
    phase_ = Phase::Idle;
  }
}

}  // namespace hal
