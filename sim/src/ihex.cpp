#include "sim/ihex.h"

#include <fstream>
#include <sstream>

#include "sim/error.h"

namespace lmsim {

uint32_t HexImage::lowest() const {
  uint32_t lo = UINT32_MAX;
  for (const auto& c : chunks) lo = std::min(lo, c.address);
  return chunks.empty() ? 0 : lo;
}

uint32_t HexImage::end() const {
  uint32_t hi = 0;
  for (const auto& c : chunks) hi = std::max(hi, static_cast<uint32_t>(c.address + c.bytes.size()));
  return hi;
}

size_t HexImage::size() const {
  size_t n = 0;
  for (const auto& c : chunks) n += c.bytes.size();
  return n;
}

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

}  // namespace

HexImage parse_ihex(const std::string& text, const std::string& name, uint32_t limit) {
  HexImage img;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  uint32_t base = 0;
  bool ended = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (ended) throw file_error(name, line_no, 1, "data after the end-of-file record");
    if (line[0] != ':') throw file_error(name, line_no, 1, "expected ':' to start a record");
    if ((line.size() - 1) % 2 != 0 || line.size() < 11)
      throw file_error(name, line_no, static_cast<int>(line.size()), "truncated record");
    std::vector<uint8_t> b;
    for (size_t i = 1; i + 1 < line.size(); i += 2) {
      const int hi = hex_digit(line[i]), lo = hex_digit(line[i + 1]);
      if (hi < 0 || lo < 0) throw file_error(name, line_no, static_cast<int>(hi < 0 ? i + 1 : i + 2), "not a hex digit");
      b.push_back(static_cast<uint8_t>(hi * 16 + lo));
    }
    const uint8_t count = b[0];
    if (b.size() != static_cast<size_t>(count) + 5)
      throw file_error(name, line_no, 2, "byte count " + std::to_string(count) + " does not match the record length");
    uint8_t sum = 0;
    for (uint8_t v : b) sum = static_cast<uint8_t>(sum + v);
    if (sum != 0) throw file_error(name, line_no, static_cast<int>(line.size() - 1), "checksum mismatch");
    const uint16_t offset = static_cast<uint16_t>(b[1] << 8 | b[2]);
    const uint8_t type = b[3];
    const uint8_t* data = b.data() + 4;
    switch (type) {
      case 0x00: {
        const uint32_t addr = base + offset;
        if (addr >= limit || count > limit - addr)  // no wrap-around past 2^32
          throw file_error(name, line_no, 4, "data at 0x" + [&] {
            std::ostringstream s;
            s << std::hex << addr;
            return s.str();
          }() + " runs past the end of flash (" + std::to_string(limit) + " bytes)");
        if (count == 0) break;  // an empty data record holds nothing: no empty chunk
        if (!img.chunks.empty() && img.chunks.back().address + img.chunks.back().bytes.size() == addr) {
          img.chunks.back().bytes.insert(img.chunks.back().bytes.end(), data, data + count);
        } else {
          img.chunks.push_back(HexChunk{addr, std::vector<uint8_t>(data, data + count)});
        }
        break;
      }
      case 0x01:
        if (count != 0) throw file_error(name, line_no, 2, "end-of-file record with data (its byte count must be 00)");
        ended = true;
        break;
      case 0x02:
        if (count != 2) throw file_error(name, line_no, 2, "extended segment address needs 2 bytes");
        base = static_cast<uint32_t>((data[0] << 8 | data[1]) << 4);
        break;
      case 0x03:
        if (count != 4) throw file_error(name, line_no, 2, "start segment address needs 4 bytes");
        img.start_address = static_cast<uint32_t>(((data[0] << 8 | data[1]) << 4) + (data[2] << 8 | data[3]));
        break;
      case 0x04:
        if (count != 2) throw file_error(name, line_no, 2, "extended linear address needs 2 bytes");
        base = static_cast<uint32_t>(data[0] << 24 | data[1] << 16);
        break;
      case 0x05:
        if (count != 4) throw file_error(name, line_no, 2, "start linear address needs 4 bytes");
        img.start_address = static_cast<uint32_t>(data[0]) << 24 | data[1] << 16 | data[2] << 8 | data[3];
        break;
      default: throw file_error(name, line_no, 8, "unknown record type " + std::to_string(type));
    }
  }
  if (!ended) throw file_error(name, line_no, 0, "missing end-of-file record (truncated file?)");
  return img;
}

HexImage read_ihex(const std::string& path, uint32_t limit) {
  std::ifstream f(path);
  if (!f) throw SimError(path + ": cannot open hex file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_ihex(ss.str(), path, limit);
}

}  // namespace lmsim
