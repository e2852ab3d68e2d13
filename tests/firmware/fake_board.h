// board.h on memory, for host tests of the firmware logic.
#pragma once
#include <stdint.h>

#include <string>
#include <vector>

#include "board.h"
#include "core/motor_command.h"

struct FakeBoard {
  std::string tx;                      // everything the firmware wrote
  uint8_t room = 127;                  // what serial_room() reports
  bool fill = false;                   // true: writes use up room (nothing drains until a test adds room)
  std::vector<uint8_t> eeprom = std::vector<uint8_t>(1024, 0xFF);
  bool eeprom_async = false;           // true: writes wait for finish_eeprom()
  uint16_t write_addr = 0, write_left = 0, write_index = 0;
  board::EepromSource source = nullptr;
  void* context = nullptr;
  uint16_t tick_ms = 0, ping_ms = 0;
  int eeprom_writes = 0;
  lm::MotorCommand motors{};           // the last motors_write
  int motor_writes = 0;
  size_t tx_at_motors = 0;             // tx.size() when it came
  uint16_t adc[2] = {0, 0};            // what adc_latest() reports (the fixture sets it each tick)

  void finish_eeprom();                // completes a pending background write
  void cut_eeprom(uint16_t bytes);     // writes that many bytes of it, then power is lost
  std::vector<std::string> lines() const;
  void reset() { *this = FakeBoard(); }
};

extern FakeBoard fake;
