// sim/src/ihex_write.cpp: what it writes reads back (sim/ihex.h) byte for byte.
#include "sim/ihex_write.h"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "sim/ihex.h"

namespace {

std::vector<uint8_t> flatten(const lmsim::HexImage& img, uint32_t size) {
  std::vector<uint8_t> out(size, 0xFF);
  for (const auto& c : img.chunks)
    for (size_t i = 0; i < c.bytes.size(); ++i) out[c.address + i] = c.bytes[i];
  return out;
}

TEST(IhexWrite, BlankFlashIsJustTheEndRecord) {
  const std::vector<uint8_t> flash(32768, 0xFF);
  std::ostringstream s;
  EXPECT_EQ(lmsim::write_ihex(s, flash.data(), 32768), 0u);
  EXPECT_EQ(s.str(), ":00000001FF\n");
}

TEST(IhexWrite, KnownLine) {
  std::vector<uint8_t> flash(32, 0xFF);
  flash[16] = 0x0C;
  flash[17] = 0x94;
  std::ostringstream s;
  lmsim::write_ihex(s, flash.data(), 32);
  EXPECT_EQ(s.str(), ":100010000C94FFFFFFFFFFFFFFFFFFFFFFFFFFFF4E\n:00000001FF\n");
}

TEST(IhexWrite, RoundTripsAFlashImageWithBlanksAndAnOddTail) {
  std::vector<uint8_t> flash(32768, 0xFF);
  for (uint32_t a = 0; a < 5000; ++a) flash[a] = static_cast<uint8_t>(a * 7);  // application
  for (uint32_t a = 0x7E00; a < 0x7FF4; ++a) flash[a] = static_cast<uint8_t>(a);  // bootloader
  flash[0x7FFE] = 0x04;
  flash[0x7FFF] = 0x04;
  std::ostringstream s;
  lmsim::write_ihex(s, flash.data(), 32768);
  EXPECT_EQ(flatten(lmsim::parse_ihex(s.str(), "dump.hex"), 32768), flash);

  const std::vector<uint8_t> odd = {1, 2, 3};  // a last record shorter than 16 bytes
  std::ostringstream t;
  EXPECT_EQ(lmsim::write_ihex(t, odd.data(), 3), 3u);
  EXPECT_EQ(flatten(lmsim::parse_ihex(t.str(), "odd.hex"), 3), odd);
}

TEST(IhexWrite, PastSixtyFourKilobytesUsesExtendedLinearAddresses) {
  std::vector<uint8_t> flash(0x20000, 0xFF);
  flash[0x0005] = 1;
  flash[0x10005] = 2;
  flash[0x1FFFF] = 3;
  std::ostringstream s;
  lmsim::write_ihex(s, flash.data(), static_cast<uint32_t>(flash.size()));
  EXPECT_NE(s.str().find(":020000040001F9\n"), std::string::npos) << s.str();
  EXPECT_EQ(flatten(lmsim::parse_ihex(s.str(), "big.hex", 0x20000), 0x20000), flash);
}

}  // namespace
