#include "hal/ultrasonic.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#include "contract/pins.h"
#include "hal/timebase.h"

namespace hal {
namespace {

static_assert(lm::pins::kSonarTrig.port == 'D', "TRIG is driven through PORTD");
static_assert(lm::pins::kSonarEcho.port == 'D' && lm::pins::kSonarEcho.bit == 3, "ECHO must be INT1 (PD3)");
constexpr uint8_t kTrigBit = lm::pins::kSonarTrig.bit;
constexpr uint8_t kEchoBit = lm::pins::kSonarEcho.bit;
constexpr uint8_t kRiseTimeoutMs = 30;
constexpr uint8_t kStuckMs = 60;
constexpr uint32_t kNoEchoUs = 30000;

enum class Phase : uint8_t { Idle, Trigger, WaitRise, High, Stuck };

// Everything but period_ms_ and the tick's copy is touched only from the
// interrupts (which do not nest), so it needs no volatile.
Phase phase_ = Phase::Idle;
volatile uint16_t period_ms_ = 50;
uint16_t since_ping_ms_;
uint8_t phase_ms_;
uint32_t rise_us_;

Echo pending_[kEchoPerTick];  // the pings that ended since the last ultrasonic_take()
uint8_t n_pending_;

void push(EchoStatus status, uint16_t width_us) {
  const uint8_t n = n_pending_;
  if (n >= kEchoPerTick) return;  // more pings than a tick can hold: keep the oldest
  pending_[n] = Echo{status, width_us};
  n_pending_ = static_cast<uint8_t>(n + 1);
}

bool echo_high() { return PIND & _BV(kEchoBit); }

}  // namespace

void ultrasonic_init(uint16_t period_ms) {
  DDRD |= _BV(kTrigBit);
  PORTD &= static_cast<uint8_t>(~_BV(kTrigBit));
  DDRD &= static_cast<uint8_t>(~_BV(kEchoBit));
  EICRA = (EICRA & static_cast<uint8_t>(~(_BV(ISC11) | _BV(ISC10)))) | _BV(ISC10);  // INT1 on any change
  EIFR = _BV(INT1);
  EIMSK |= _BV(INT1);
  ultrasonic_set_period(period_ms);
  since_ping_ms_ = 0xFFFF;  // first ping at the first millisecond
}

void ultrasonic_set_period(uint16_t period_ms) {
  if (period_ms == 0) period_ms = 1;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { period_ms_ = period_ms; }
}

uint8_t ultrasonic_take(Echo* out) {
  uint8_t n;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    n = n_pending_;
    for (uint8_t i = 0; i < n; ++i) out[i] = pending_[i];
    n_pending_ = 0;
  }
  return n;
}

void ultrasonic_on_ms() {
  uint16_t since = since_ping_ms_;
  if (since < 0xFFFF) ++since;
  const bool due = since >= period_ms_;
  uint8_t ms = static_cast<uint8_t>(phase_ms_ + 1);
  switch (phase_) {
    case Phase::Idle:
      if (!due) break;
      if (echo_high()) {
        phase_ = Phase::Stuck;  // still high from before: never trigger into it
        ms = 0;
        break;
      }
      since = 0;  // ping: TRIG high, Timer0 compare B drops it 12..16 us later
      phase_ = Phase::Trigger;
      PORTD |= _BV(kTrigBit);
      OCR0B = static_cast<uint8_t>(timebase_count() + 4);
      TIFR0 = _BV(OCF0B);
      TIMSK0 |= _BV(OCIE0B);
      break;
    case Phase::Trigger: break;
    case Phase::WaitRise:
      if (ms > kRiseTimeoutMs) {
        push(EchoStatus::NoResponse, 0);
        phase_ = Phase::Idle;
      }
      break;
    case Phase::High:
      if (ms > kStuckMs) {
        push(EchoStatus::StuckHigh, 0);
        phase_ = Phase::Stuck;
        since = 0;
      }
      break;
    case Phase::Stuck:
      if (!echo_high()) {
        phase_ = Phase::Idle;
      } else if (due) {
        push(EchoStatus::StuckHigh, 0);
        since = 0;
      }
      break;
  }
  since_ping_ms_ = since;
  phase_ms_ = ms;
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
