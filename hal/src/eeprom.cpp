#include "hal/eeprom.h"

#include <avr/interrupt.h>
#include <avr/io.h>

namespace hal {
namespace {

volatile bool busy_;
uint16_t addr_;
uint16_t index_;
uint16_t count_;
EepromSource source_;
void* context_;

// Starts one byte write; EEPE is clear whenever this runs.
void write_next() {
  EEAR = static_cast<uint16_t>(addr_ + index_);
  EEDR = source_(context_);
  ++index_;
  EECR = static_cast<uint8_t>((EECR & ~(_BV(EEPM1) | _BV(EEPM0))) | _BV(EEMPE));  // erase + write
  EECR |= _BV(EEPE);  // within 4 cycles of EEMPE
}

}  // namespace

void eeprom_read(uint16_t addr, uint8_t* dst, uint16_t n) {
  while (EECR & _BV(EEPE)) {
  }
  for (uint16_t i = 0; i < n; ++i) {
    EEAR = static_cast<uint16_t>(addr + i);
    EECR |= _BV(EERE);
    dst[i] = EEDR;
  }
}

bool eeprom_write_async(uint16_t addr, uint16_t n, EepromSource source, void* context) {
  if (busy_ || (EECR & _BV(EEPE)) || n == 0) return false;
  addr_ = addr;
  index_ = 0;
  count_ = n;
  source_ = source;
  context_ = context;
  busy_ = true;
  const uint8_t sreg = SREG;
  cli();
  write_next();
  SREG = sreg;
  EECR |= _BV(EERIE);  // EE_READY fires when the byte is done
  return true;
}

bool eeprom_busy() { return busy_; }

ISR(EE_READY_vect) {
  if (index_ < count_) {
    write_next();
  } else {
    EECR &= static_cast<uint8_t>(~_BV(EERIE));
    busy_ = false;
  }
}

}  // namespace hal
