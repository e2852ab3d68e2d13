// EEPROM: blocking reads, background writes.
// Owns: the EEPROM, EE_READY_vect.
//
// A byte write takes ~3.3 ms, so a whole record is written from the EE_READY
// interrupt one byte at a time while the control loop keeps running; bytes
// come from a callback, so no copy of the record is held here.
//
//   hal::eeprom_read(0, buf, n);
//   hal::eeprom_write_async(0, n, &next_byte, &encoder);  // next_byte(&encoder) -> the next byte
//   while (hal::eeprom_busy()) { ... }            // or poll from the main loop
#pragma once
#include <stdint.h>

namespace hal {

using EepromSource = uint8_t (*)(void* context);  // the next byte, called once per byte in order

void eeprom_read(uint16_t addr, uint8_t* dst, uint16_t n);
bool eeprom_write_async(uint16_t addr, uint16_t n, EepromSource source, void* context);  // false if busy
bool eeprom_busy();

}  // namespace hal
