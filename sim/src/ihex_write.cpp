#include "sim/ihex_write.h"

#include <cstdio>

namespace lmsim {
namespace {

void record(std::ostream& out, uint8_t type, uint16_t offset, const uint8_t* data, uint8_t count) {
  char hex[16];
  uint8_t sum = static_cast<uint8_t>(count + (offset >> 8) + (offset & 0xFF) + type);
  std::snprintf(hex, sizeof hex, ":%02X%04X%02X", count, offset, type);
  out << hex;
  for (uint8_t i = 0; i < count; ++i) {
    std::snprintf(hex, sizeof hex, "%02X", data[i]);
    out << hex;
    sum = static_cast<uint8_t>(sum + data[i]);
  }
  std::snprintf(hex, sizeof hex, "%02X\n", static_cast<uint8_t>(0x100 - sum) & 0xFF);
  out << hex;
}

}  // namespace

uint32_t write_ihex(std::ostream& out, const uint8_t* bytes, uint32_t size) {
  constexpr uint32_t kLine = 16;  // divides 64 KB: no record crosses a boundary
  uint32_t written = 0;
  uint32_t upper = 0;  // address bits 16..31 the reader assumes so far
  for (uint32_t a = 0; a < size; a += kLine) {
    const uint8_t n = static_cast<uint8_t>(size - a < kLine ? size - a : kLine);
    bool blank = true;
    for (uint8_t k = 0; k < n; ++k) blank = blank && bytes[a + k] == 0xFF;
    if (blank) continue;
    if ((a >> 16) != upper) {
      upper = a >> 16;
      const uint8_t ela[2] = {static_cast<uint8_t>(upper >> 8), static_cast<uint8_t>(upper & 0xFF)};
      record(out, 0x04, 0, ela, 2);
    }
    record(out, 0x00, static_cast<uint16_t>(a & 0xFFFF), bytes + a, n);
    written += n;
  }
  record(out, 0x01, 0, nullptr, 0);
  return written;
}

}  // namespace lmsim
