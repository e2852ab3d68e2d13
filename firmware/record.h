// The EEPROM record of lm::Settings: versioned, length-checked, CRC-protected,
// kept in two copies so that a reset or power loss during `save` never loses
// the settings saved before.
//
//   offset 0  'L' 'M'            magic
//          2  kRecordVersion     bump whenever lm::Settings (core/config.h, calibration.h) changes
//          3  payload length     sizeof(Settings)
//          4  generation         +1 (mod 256) on every save; the newer valid copy wins
//          5  payload            the lm::Settings image, little-endian, no padding
//          5+len  CRC-16/CCITT-FALSE of bytes 0..4+len, little-endian
//
// Copy 0 lives at EEPROM address 0, copy 1 at kRecordMaxSize. A save writes
// the copy that was not loaded, so the loaded one stays intact until the new
// one is complete.
//
// Writing streams the bytes one at a time (the EEPROM writes ~3.3 ms per byte
// from its interrupt), so no copy of the record is kept in SRAM; loading decodes
// into a scratch Settings and accepts it only if every check and every
// parameter's range (params.h) passes.
//
//   lm::RecordEncoder enc;
//   enc.begin(&settings, generation);
//   for (uint16_t i = 0; i < enc.size(); ++i) eeprom[record_address(slot) + i] = enc.next();
//   lm::Settings loaded;
//   lm::RecordSlot where;
//   lm::LoadResult r = lm::record_load(&eeprom_read, &loaded, &where);
#pragma once
#include <stdint.h>

#include "settings.h"

namespace lm {

constexpr uint8_t kRecordVersion = 6;
constexpr uint8_t kRecordHeader = 5;
constexpr uint8_t kRecordMaxSize = 128;  // also the distance between the two copies
constexpr uint8_t kRecordCopies = 2;
constexpr uint8_t kRecordPayload = sizeof(Settings);
constexpr uint8_t kRecordSize = kRecordHeader + kRecordPayload + 2;
static_assert(kRecordSize <= kRecordMaxSize, "the record fits its slot");

constexpr uint16_t record_address(uint8_t copy) { return static_cast<uint16_t>(copy * kRecordMaxSize); }

uint16_t crc16_ccitt(uint16_t crc, uint8_t byte);
constexpr uint16_t record_size() { return kRecordSize; }

enum class LoadResult : uint8_t { Ok = 0, Empty, BadMagic, BadVersion, BadLength, BadCrc, BadValue };

class RecordEncoder {
 public:
  void begin(const Settings* s, uint8_t generation);
  uint8_t next();  // the next byte; after size() bytes it returns 0xFF
  uint16_t size() const { return record_size(); }
  uint16_t crc() const { return crc_; }

 private:
  const Settings* s_ = nullptr;  // all set by begin()
  uint8_t pos_ = 0;
  uint8_t generation_ = 0;
  uint16_t crc_ = 0;
};

// Decodes n bytes; on Ok *out holds the record's settings (and *generation,
// if given, its generation), otherwise both are untouched.
LoadResult record_decode(const uint8_t* bytes, uint16_t n, Settings* out, uint8_t* generation = nullptr);

// Where record_load found the settings, and what the other copy held. All
// zero by default, so an App holding one stays in .bss (no flash image).
struct RecordSlot {
  uint8_t copy;        // the copy loaded; record_load sets 1 when none was, so the first save writes copy 0
  uint8_t generation;  // its generation; 0 when none was loaded
  LoadResult other;    // the other copy's result
};

// Reads both copies through read(addr, dst, n) and loads the newer valid one
// into *out. Returns Ok, or when neither copy is valid the more telling of the
// two failures (any failure beats Empty); *out is then untouched.
LoadResult record_load(void (*read)(uint16_t addr, uint8_t* dst, uint16_t n), Settings* out, RecordSlot* where);

// The copy and generation the next save writes.
inline uint8_t record_next_copy(const RecordSlot& s) { return static_cast<uint8_t>(1 - s.copy); }
inline uint8_t record_next_generation(const RecordSlot& s) { return static_cast<uint8_t>(s.generation + 1); }

}  // namespace lm
