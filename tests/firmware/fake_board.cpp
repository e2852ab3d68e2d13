#include "fake_board.h"

#include <sstream>

#include "board.h"

FakeBoard fake;

void FakeBoard::finish_eeprom() {
  while (write_left > 0) {
    eeprom.at(write_addr + write_index) = source(context);
    ++write_index;
    --write_left;
  }
}

void FakeBoard::cut_eeprom(uint16_t bytes) {
  for (uint16_t i = 0; i < bytes && write_left > 0; ++i) {
    eeprom.at(write_addr + write_index) = source(context);
    ++write_index;
    --write_left;
  }
  write_left = 0;
}

std::vector<std::string> FakeBoard::lines() const {
  std::vector<std::string> out;
  std::istringstream in(tx);
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();  // the firmware ends lines with CR LF
    out.push_back(l);
  }
  return out;
}

namespace board {

uint8_t serial_room() { return fake.room; }

bool serial_write(const char* s, uint8_t n) {
  if (n > fake.room) return false;
  fake.tx.append(s, n);
  if (fake.fill) fake.room = static_cast<uint8_t>(fake.room - n);
  return true;
}

bool serial_write_wait(const char* s, uint8_t n) {  // the UART always drains on the host
  fake.tx.append(s, n);
  if (fake.fill) fake.room = n > fake.room ? 0 : static_cast<uint8_t>(fake.room - n);
  return true;
}

void eeprom_read(uint16_t addr, uint8_t* dst, uint16_t n) {
  for (uint16_t i = 0; i < n; ++i) dst[i] = fake.eeprom.at(addr + i);
}

bool eeprom_write(uint16_t addr, uint16_t n, EepromSource next_byte, void* context) {
  if (fake.write_left > 0) return false;
  ++fake.eeprom_writes;
  fake.write_addr = addr;
  fake.write_left = n;
  fake.write_index = 0;
  fake.source = next_byte;
  fake.context = context;
  if (!fake.eeprom_async) fake.finish_eeprom();
  return true;
}

bool eeprom_busy() { return fake.write_left > 0; }

void apply_periods(uint16_t tick_ms, uint16_t ping_ms) {
  fake.tick_ms = tick_ms;
  fake.ping_ms = ping_ms;
}

void motors_write(const lm::MotorCommand& c) {
  fake.motors = c;
  ++fake.motor_writes;
  fake.tx_at_motors = fake.tx.size();
}

void append_status(lm::Text& t) { t.put(" board=fake"); }

uint16_t adc_latest(uint8_t channel) { return fake.adc[channel & 1]; }

}  // namespace board
