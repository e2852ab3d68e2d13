// Cycles per call of the core's per-tick functions on the ATmega328P, and of
// a float PID written the straightforward way, for docs/fixed-point.md.
// Timer1 at clk/1 counts CPU cycles; each call is timed on its own with
// interrupts off; prints "C name cycles" lines, then "C done".
// tests/sim/core_cycles_test.cpp runs it in simavr and prints the table.
#include <avr/interrupt.h>
#include <avr/io.h>

#include "core/line_estimator.h"
#include "core/median_filter.h"
#include "core/motor_command.h"
#include "core/obstacle_fsm.h"
#include "core/pid.h"
#include "core/pilot.h"
#include "core/ultrasonic.h"
#include "hal/uart.h"

namespace {

void put(const char* s) {
  uint8_t n = 0;
  while (s[n]) ++n;
  while (!hal::uart_write(s, n)) {
  }
}

void emit(const char* name, uint16_t cycles) {
  char num[8];
  uint8_t i = 7;
  num[i] = '\0';
  do {
    num[--i] = static_cast<char>('0' + cycles % 10);
    cycles /= 10;
  } while (cycles);
  put("C ");
  put(name);
  put(" ");
  put(num + i);
  put("\n");
}

// The paper's algorithm in float, as one would write it first.
struct FloatPid {
  float kp = 4.8f, ki = 22.0f, kd = 0.18f, ts = 0.05f, integral = 0, prev = 0;
  float step(float e) {
    integral += e * ts;
    if (integral > 50) integral = 50;
    if (integral < -50) integral = -50;
    const float d = (e - prev) / ts;
    prev = e;
    return kp * e + ki * integral + kd * d;
  }
};

volatile int16_t sink16;
volatile float sinkf;
constexpr uint16_t kTimerOverhead = 4;  // the two TCNT1 accesses themselves

#define TIME(name, expr)                                       \
  do {                                                         \
    cli();                                                     \
    TCNT1 = 0;                                                 \
    expr;                                                      \
    const uint16_t t = TCNT1;                                  \
    sei();                                                     \
    emit(name, static_cast<uint16_t>(t - kTimerOverhead));     \
  } while (0)

}  // namespace

int main() {
  hal::uart_init();
  TCCR1A = 0;
  TCCR1B = _BV(CS10);  // clk/1: one count per cycle
  sei();

  lm::Pid pid;
  pid.configure({100000, 10000, 5000}, 50, 50000, 255, true);
  pid.reset(0);
  volatile int16_t e = 250;
  TIME("pid_step_fixed", sink16 = pid.step(e));
  TIME("pid_step_fixed_again", sink16 = pid.step(static_cast<int16_t>(-e)));
  FloatPid fpid;
  volatile float ef = 0.25f;
  TIME("pid_step_float", sinkf = fpid.step(ef));
  TIME("pid_step_float_again", sinkf = fpid.step(-ef));

  lm::MedianFilter<5> med;
  const uint16_t window[5] = {500, 12, 900, 450, 460};
  for (uint16_t v : window) med.push(v);
  TIME("median5_value", sink16 = static_cast<int16_t>(med.value()));

  lm::Calibration cal = lm::default_calibration();
  lm::LineEstimator est;
  est.configure(lm::LineMode::Weighted, cal);
  est.reset();
  TIME("line_weighted", sink16 = est.update(420, 150).error_permille);
  est.configure(lm::LineMode::Binary, cal);
  TIME("line_binary", sink16 = est.update(420, 150).error_permille);

  TIME("mix", sink16 = lm::mix(150, static_cast<int16_t>(e / 4), true, 80).left_pwm);
  TIME("echo_to_range", sink16 = static_cast<int16_t>(lm::echo_to_range({lm::EchoStatus::Ok, 1166}, 34321).distance_mm));
  TIME("speed_of_sound", sink16 = static_cast<int16_t>(lm::speed_of_sound_cm_s(200)));

  const lm::Config cfg = lm::tuned_config();
  lm::ObstacleFsm fsm;
  fsm.configure(cfg);
  fsm.start(lm::State::Follow);
  TIME("fsm_step_follow", sink16 = fsm.step({true, 100, 0}).command.left_pwm);
  fsm.start(lm::State::Recover);
  TIME("fsm_step_recover", sink16 = fsm.step({false, 0, 0}).command.left_pwm);

  lm::Pilot pilot;
  pilot.configure(cfg, cal);
  pilot.start();
  const uint16_t l[5] = {420, 418, 425, 419, 421};
  const uint16_t r[5] = {150, 151, 149, 152, 150};
  const lm::EchoSample echo{lm::EchoStatus::Ok, 5828};
  TIME("pilot_tick", sink16 = pilot.tick({l, r, 5, &echo, 1}).command.left_pwm);
  TIME("pilot_tick_again", sink16 = pilot.tick({l, r, 5, &echo, 1}).command.left_pwm);

  put("C done\n");
  for (;;) {
  }
}
