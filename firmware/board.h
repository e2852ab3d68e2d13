// What the application needs from the board, one function each. The firmware
// implements these on the hal (board_avr.cpp); host tests implement them on
// memory (tests/firmware/fake_board.cpp). Chosen at link time: no virtuals.
#pragma once
#include <stdint.h>

#include "core/motor_command.h"
#include "text.h"

namespace board {

uint8_t serial_room();                               // free bytes in the TX buffer
bool serial_write(const char* s, uint8_t n);          // all or nothing, never blocks (telemetry)
constexpr uint8_t kSerialWriteMax = 63;               // longest n serial_write can ever take (TX ring - 1)
// Replies: writes all n bytes, waiting for the UART to drain as needed (at most
// ~n * 87 us); false only if the UART stops draining.
bool serial_write_wait(const char* s, uint8_t n);
void eeprom_read(uint16_t addr, uint8_t* dst, uint16_t n);
// Background write of n bytes from addr; byte i comes from next_byte(context),
// called once per byte in order (from an interrupt on the AVR).
using EepromSource = uint8_t (*)(void* context);
bool eeprom_write(uint16_t addr, uint16_t n, EepromSource next_byte, void* context);
bool eeprom_busy();
void apply_periods(uint16_t tick_ms, uint16_t ping_ms);
// The tick's motor command, written as soon as it is known: before the tick
// prints anything, so a full serial buffer never delays the motors.
void motors_write(const lm::MotorCommand& c);
void append_status(lm::Text& out);                    // reset cause, stack, timing, overruns
uint16_t adc_latest(uint8_t channel);                 // the last sample of a sensor (0 left, 1 right)

}  // namespace board
