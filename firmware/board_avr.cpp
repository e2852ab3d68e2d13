// board.h on the ATmega328P hal.
#include "board.h"

#include "hal/adc.h"
#include "hal/eeprom.h"
#include "hal/motors.h"
#include "hal/progmem.h"
#include "hal/system.h"
#include "hal/tick.h"
#include "hal/uart.h"
#include "hal/ultrasonic.h"
#include "work_meter.h"

namespace board {

uint8_t serial_room() { return hal::uart_tx_room(); }
static_assert(kSerialWriteMax == hal::kUartTxSize - 1, "board.h must know the TX ring's size");
bool serial_write(const char* s, uint8_t n) { return hal::uart_write(s, n); }

bool serial_write_wait(const char* s, uint8_t n) {
  const uint32_t start = hal::millis();
  while (n > 0) {
    uint8_t room = hal::uart_tx_room();
    if (room > n) room = n;
    if (room > 0 && hal::uart_write(s, room)) {
      s += room;
      n = static_cast<uint8_t>(n - room);
    } else if (hal::millis() - start > 50) {
      return false;  // nothing drains: give up rather than hang the loop
    } else {
      hal::sleep_idle();  // the UDRE interrupt wakes us
    }
  }
  return true;
}
void eeprom_read(uint16_t addr, uint8_t* dst, uint16_t n) { hal::eeprom_read(addr, dst, n); }
bool eeprom_write(uint16_t addr, uint16_t n, EepromSource next_byte, void* context) {
  return hal::eeprom_write_async(addr, n, next_byte, context);
}
bool eeprom_busy() { return hal::eeprom_busy(); }

void motors_write(const lm::MotorCommand& c) { hal::motors_set(c.left_pwm, c.right_pwm, c.brake); }

void apply_periods(uint16_t tick_ms, uint16_t ping_ms) {
  hal::tick_set_period(tick_ms);
  hal::ultrasonic_set_period(ping_ms);
}

uint16_t adc_latest(uint8_t channel) { return hal::adc_samples(channel)[0]; }

void append_status(lm::Text& t) {
  t.format(LM_F(" stack=%u work=%u/%uus"), hal::stack_unused(), lm::work_meter.last_us(), lm::work_meter.max_us(), 0);
  t.format(LM_F(" miss=%u rxov=%u"), hal::ticks_missed(), hal::uart_rx_overruns());
}

}  // namespace board
