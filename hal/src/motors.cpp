#include "hal/motors.h"

#include <avr/io.h>

#include "contract/pins.h"

namespace hal {
namespace {

using namespace lm::pins;
static_assert(kLeftIn1.port == 'D' && kLeftIn2.port == 'D' && kRightIn3.port == 'D' && kRightIn4.port == 'D',
              "the direction pins share PORTD (one write sets all four)");
static_assert(kLeftEnable == Pin{'B', 1} && kRightEnable == Pin{'B', 2}, "ENA/ENB are Timer1's OC1A/OC1B");
constexpr uint8_t kIn1 = _BV(kLeftIn1.bit), kIn2 = _BV(kLeftIn2.bit), kIn3 = _BV(kRightIn3.bit), kIn4 = _BV(kRightIn4.bit);
constexpr uint8_t kDirMask = kIn1 | kIn2 | kIn3 | kIn4;

uint8_t magnitude(int16_t pwm) {
  if (pwm < 0) pwm = static_cast<int16_t>(-pwm);
  return pwm > 255 ? 255 : static_cast<uint8_t>(pwm);
}

// Direction bits for one side: a = IN1/IN3, b = IN2/IN4.
uint8_t dir_bits(int16_t pwm, uint8_t a, uint8_t b) {
  if (pwm > 0) return a;
  if (pwm < 0) return b;
  return 0;
}

}  // namespace

void motors_init() {
  PORTD &= static_cast<uint8_t>(~kDirMask);
  DDRD |= kDirMask;
  PORTB &= static_cast<uint8_t>(~(_BV(kLeftEnable.bit) | _BV(kRightEnable.bit)));
  DDRB |= _BV(kLeftEnable.bit) | _BV(kRightEnable.bit);
  TCCR1A = _BV(WGM10);                          // fast PWM 8-bit: WGM13:0 = 0101
  TCCR1B = _BV(WGM12) | _BV(CS11) | _BV(CS10);  // clk/64
  OCR1A = 0;
  OCR1B = 0;
}

void motors_set(int16_t left_pwm, int16_t right_pwm, bool brake) {
  uint8_t duty_l = magnitude(left_pwm);
  uint8_t duty_r = magnitude(right_pwm);
  uint8_t dir = static_cast<uint8_t>(dir_bits(left_pwm, kIn1, kIn2) | dir_bits(right_pwm, kIn3, kIn4));
  if (brake) {
    duty_l = duty_r = 255;  // enable high, both inputs low: short the windings
    dir = 0;
  }
  PORTD = static_cast<uint8_t>((PORTD & ~kDirMask) | dir);
  uint8_t com = 0;
  if (duty_l) com |= _BV(COM1A1);
  if (duty_r) com |= _BV(COM1B1);
  TCCR1A = static_cast<uint8_t>(_BV(WGM10) | com);
  OCR1A = duty_l;
  OCR1B = duty_r;
}

void motors_off() { motors_set(0, 0, false); }

}  // namespace hal
