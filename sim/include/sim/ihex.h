// Intel hex reader: every record type (data, end, extended segment/linear
// address, start segment/linear address), checksums verified, errors with
// file:line. Used to put Optiboot and application images into simulated flash.
//
//   lmsim::HexImage img = lmsim::read_ihex("optiboot.hex");
//   for (const auto& c : img.chunks) flash.write(c.address, c.bytes);
#pragma once
#include <stdint.h>

#include <optional>
#include <string>
#include <vector>

namespace lmsim {

struct HexChunk {
  uint32_t address;
  std::vector<uint8_t> bytes;
};

struct HexImage {
  std::vector<HexChunk> chunks;          // contiguous runs, in file order
  std::optional<uint32_t> start_address;  // from a type 03 or 05 record
  uint32_t lowest() const;
  uint32_t end() const;                   // one past the highest byte
  size_t size() const;                    // data bytes
};

// Throws SimError("file:line: ...") on malformed input; data at or beyond
// limit (the flash size) is refused.
HexImage read_ihex(const std::string& path, uint32_t limit = 32768);
HexImage parse_ihex(const std::string& text, const std::string& name, uint32_t limit = 32768);

}  // namespace lmsim
