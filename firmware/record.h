// The EEPROM record of lm::Settings: versioned, length-checked, CRC-protected.
//
//   offset 0  'L' 'M'            magic
//          2  kRecordVersion     bump whenever the parameter table changes
//          3  payload length
//          4  payload            every parameter in table order, little-endian,
//                                1/2/4 bytes by type (params.cpp)
//          4+len  CRC-16/CCITT-FALSE of bytes 0..3+len, little-endian
//
// Writing streams the bytes one at a time (the EEPROM writes ~3.3 ms per byte
// from its interrupt), so no copy of the record is kept in SRAM; loading decodes
// into a scratch Settings and accepts it only if every check and every range
// passes.
//
//   lm::RecordEncoder enc;
//   enc.begin(&settings);
//   for (uint16_t i = 0; i < enc.size(); ++i) eeprom[i] = enc.next();
//   lm::Settings loaded;
//   lm::LoadResult r = lm::record_decode(eeprom, n, &loaded);
#pragma once
#include <stdint.h>

#include "settings.h"

namespace lm {

constexpr uint8_t kRecordVersion = 2;
constexpr uint8_t kRecordHeader = 4;
constexpr uint8_t kRecordMaxSize = 128;

uint16_t crc16_ccitt(uint16_t crc, uint8_t byte);
uint8_t record_payload_size();
uint16_t record_size();

enum class LoadResult : uint8_t { Ok = 0, Empty, BadMagic, BadVersion, BadLength, BadCrc, BadValue };

class RecordEncoder {
 public:
  void begin(const Settings* s);
  uint8_t next();  // the next byte; after size() bytes it returns 0xFF
  uint16_t size() const { return record_size(); }
  uint16_t crc() const { return crc_; }

 private:
  const Settings* s_ = nullptr;  // all set by begin()
  uint16_t payload_end_ = 0;
  uint16_t pos_ = 0;
  uint8_t param_ = 0;
  uint8_t byte_ = 0;
  uint16_t crc_ = 0;
};

// Decodes n bytes; on Ok *out holds the record's settings, otherwise *out is untouched.
LoadResult record_decode(const uint8_t* bytes, uint16_t n, Settings* out);

}  // namespace lm
