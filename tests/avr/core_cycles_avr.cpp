// Cycles per call of the core's per-tick functions on the ATmega328P, and of
// two reference PIDs for docs/fixed-point.md: the int32 version lm::Pid was
// before (commit 10f358c) and a float PID written the straightforward way.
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

// lm::Pid's step as it was in int32 (milli-gains, micro-PWM integral), kept to
// measure what the switch to float saved.
struct Int32Pid {
  int32_t kp_milli = 100000, ki_milli = 10000, kd_milli = 10000;
  int32_t dt_ms = 50, i_limit_upwm = 500000000, i_upwm = 0;
  int16_t limit = 255, prev = 0;
  bool sat_hi = false, sat_lo = false;
  static int32_t clamp(int32_t v, int32_t lo, int32_t hi) { return v < lo ? lo : (v > hi ? hi : v); }
  int16_t step(int16_t error_permille) {
    const int32_t e = clamp(error_permille, -1000, 1000);
    const int32_t ki_e = ki_milli * e;
    const int32_t inc = (ki_e / 1000) * dt_ms + (ki_e % 1000) * dt_ms / 1000;
    if (!((inc > 0 && sat_hi) || (inc < 0 && sat_lo))) i_upwm = clamp(i_upwm + inc, -i_limit_upwm, i_limit_upwm);
    const int32_t p_mpwm = kp_milli * e / 1000;
    const int32_t d_mpwm = kd_milli * (e - prev) / dt_ms;
    prev = static_cast<int16_t>(e);
    const int32_t u_mpwm = p_mpwm + i_upwm / 1000 + d_mpwm;
    const int32_t u = u_mpwm >= 0 ? (u_mpwm + 500) / 1000 : -((-u_mpwm + 500) / 1000);
    sat_hi = u >= limit;
    sat_lo = u <= -limit;
    return static_cast<int16_t>(clamp(u, -limit, limit));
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
  TIME("pid_step", sink16 = pid.step(e));
  TIME("pid_step_again", sink16 = pid.step(static_cast<int16_t>(-e)));
  Int32Pid ipid;
  TIME("pid_int32_reference", sink16 = ipid.step(e));
  TIME("pid_int32_reference_again", sink16 = ipid.step(static_cast<int16_t>(-e)));
  FloatPid fpid;
  volatile float ef = 0.25f;
  TIME("pid_plain_float", sinkf = fpid.step(ef));
  TIME("pid_plain_float_again", sinkf = fpid.step(-ef));

  lm::MedianFilter<5> med;
  const uint16_t window[5] = {500, 12, 900, 450, 460};
  for (uint16_t v : window) med.push(v);
  TIME("median5_value", sink16 = static_cast<int16_t>(med.value()));

  lm::Calibration cal = lm::default_calibration();
  lm::LineEstimator est;
  est.configure(lm::LineMode::Weighted, cal, 20);
  est.reset();
  TIME("line_weighted", sink16 = est.update(420, 150).error_permille);
  est.configure(lm::LineMode::Binary, cal, 20);
  TIME("line_binary", sink16 = est.update(420, 150).error_permille);

  TIME("mix", sink16 = lm::mix(150, static_cast<int16_t>(e / 4), true, 80).left_pwm);
  volatile uint16_t width_us = 1166;  // volatile: not folded at compile time
  volatile uint16_t speed_cm_s = 34321;
  TIME("echo_to_range", sink16 = static_cast<int16_t>(lm::echo_to_range({lm::EchoStatus::Ok, width_us}, speed_cm_s).distance_mm));
  volatile int16_t temperature_dc = 200;
  TIME("speed_of_sound", sink16 = static_cast<int16_t>(lm::speed_of_sound_cm_s(temperature_dc)));

  const lm::Config cfg = lm::tuned_config();
  const lm::Robot robot = lm::nominal_robot();
  lm::ObstacleFsm fsm;
  fsm.configure(cfg, robot);
  fsm.start(lm::State::Follow);
  TIME("fsm_step_follow", sink16 = fsm.step({true, 100, 0, true}).command.left_pwm);
  fsm.start(lm::State::Recover);
  TIME("fsm_step_recover", sink16 = fsm.step({false, 0, 0, false}).command.left_pwm);

  lm::Pilot pilot;
  pilot.configure(cfg, cal, robot);
  pilot.start(lm::Pilot::Mode::Follow);
  const uint16_t l[5] = {420, 418, 425, 419, 421};
  const uint16_t r[5] = {150, 151, 149, 152, 150};
  const lm::EchoSample echo{lm::EchoStatus::Ok, 5828};
  lm::PilotOutputs out;
  TIME("pilot_tick", pilot.tick({l, r, 5, &echo, 1}, out); sink16 = out.command.left_pwm);
  TIME("pilot_tick_again", pilot.tick({l, r, 5, &echo, 1}, out); sink16 = out.command.left_pwm);

  put("C done\n");
  for (;;) {
  }
}
