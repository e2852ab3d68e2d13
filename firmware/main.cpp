// LineMaster firmware for the Arduino Nano (ATmega328P, 16 MHz): main() sets up
// the hal and runs the loop; lm::App (app.h) is the behaviour, reaching the
// board through board.h (board_avr.cpp). Once per tick: read sensors -> step
// the core -> write the motors. Between ticks the CPU sleeps (idle) and serves
// the UART.
#include <avr/interrupt.h>

#include "app.h"
#include "hal/adc.h"
#include "hal/button.h"
#include "hal/motors.h"
#include "hal/system.h"
#include "hal/tick.h"
#include "hal/timebase.h"
#include "hal/uart.h"
#include "hal/ultrasonic.h"
#include "work_meter.h"

namespace lm {
WorkMeter work_meter;
}

namespace {

lm::App app;

lm::EchoStatus to_core(hal::EchoStatus s) {
  switch (s) {
    case hal::EchoStatus::Ok: return lm::EchoStatus::Ok;
    case hal::EchoStatus::NoEcho: return lm::EchoStatus::NoEcho;
    case hal::EchoStatus::NoResponse: return lm::EchoStatus::NoResponse;
    case hal::EchoStatus::StuckHigh: return lm::EchoStatus::StuckHigh;
  }
  return lm::EchoStatus::NoResponse;
}

void serve_serial() {
  uint8_t c;
  bool lost;
  while (app.accepts_input() && hal::uart_read(&c, &lost)) app.on_byte(c, lost);
  app.poll();
}

void control_tick() {
  const uint32_t start_us = hal::micros();
  hal::busy_led(true);
  hal::adc_start_burst(app.samples_per_tick());
  hal::busy_led(false);
  while (!hal::adc_burst_done()) hal::sleep_idle();  // ~1 ms of conversions, CPU asleep
  hal::busy_led(true);

  hal::Echo raw[hal::kEchoPerTick];
  const uint8_t n_echo = hal::ultrasonic_take(raw);
  lm::EchoSample echoes[hal::kEchoPerTick];
  for (uint8_t i = 0; i < n_echo; ++i) echoes[i] = {to_core(raw[i].status), raw[i].width_us};

  // Writes the motors (board::motors_write) before it prints telemetry.
  app.tick(hal::millis(), hal::adc_samples(0), hal::adc_samples(1), app.samples_per_tick(), echoes, n_echo);
  // After the tick, so its notes never delay the motors (a stop writes them itself).
  app.button(hal::button_down());
  hal::busy_led(app.led_on());  // off (the tick's work is done) unless it shows a calibration
  lm::work_meter.record(hal::micros() - start_us);
}

}  // namespace

int main() {
  hal::motors_init();  // bridges off before anything else
  hal::busy_led_init();
  hal::button_init();
  hal::timebase_init();
  hal::uart_init();
  hal::adc_init();
  hal::ultrasonic_init(50);
  hal::tick_init(50);
  sei();
  app.boot(hal::reset_flags());  // applies the loaded tick and ping periods
  hal::watchdog_enable_250ms();

  for (;;) {
    serve_serial();
    if (hal::tick_take()) control_tick();
    // Fed on every pass of the loop (it wakes at least every millisecond), so
    // any tick period up to the 1000 ms maximum is safe; a loop that stops
    // passing here, whatever the cause, resets the MCU with the motors off.
    if (!app.hang_requested()) hal::watchdog_feed();
    if (app.hang_requested()) {
      for (;;) {  // deliberate hang: the watchdog resets the MCU, motors off
      }
    }
    if (app.reset_requested() && hal::uart_tx_idle()) hal::watchdog_reset_now();
    hal::sleep_idle();
  }
}
