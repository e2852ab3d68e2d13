#include "record.h"

#include <gtest/gtest.h>

#include <vector>

#include "params.h"

namespace {

// CRC of "name:width," over the table; see LayoutPinnedToVersion.
constexpr uint16_t kLayoutCrc = 57598;

std::vector<uint8_t> encode(const lm::Settings& s) {
  lm::RecordEncoder enc;
  enc.begin(&s);
  std::vector<uint8_t> out;
  for (uint16_t i = 0; i < enc.size(); ++i) out.push_back(enc.next());
  EXPECT_EQ(enc.next(), 0xFF);  // past the end
  return out;
}

lm::Settings custom() {
  lm::Settings s = lm::default_settings();
  s.config.kp_milli = 123456;
  s.config.temperature_dc = -105;
  s.config.controller = lm::ControllerKind::OnOff;
  s.cal.left = {111, 888, 499};
  return s;
}

bool same(const lm::Settings& a, const lm::Settings& b) {
  for (uint8_t i = 0; i < lm::param_count(); ++i)
    if (lm::param_get_raw(a, i) != lm::param_get_raw(b, i)) return false;
  return true;
}

TEST(Record, RoundTrip) {
  const lm::Settings s = custom();
  const std::vector<uint8_t> bytes = encode(s);
  EXPECT_EQ(bytes.size(), lm::record_size());
  EXPECT_LE(bytes.size(), lm::kRecordMaxSize);
  EXPECT_EQ(bytes[0], 'L');
  EXPECT_EQ(bytes[1], 'M');
  EXPECT_EQ(bytes[2], lm::kRecordVersion);
  lm::Settings out = lm::default_settings();
  ASSERT_EQ(lm::record_decode(bytes.data(), static_cast<uint16_t>(bytes.size()), &out), lm::LoadResult::Ok);
  EXPECT_TRUE(same(out, s));
  EXPECT_EQ(out.config.temperature_dc, -105);
}

TEST(Record, Crc16CcittFalseKnownValue) {
  uint16_t crc = 0xFFFF;
  for (char c : std::string("123456789")) crc = lm::crc16_ccitt(crc, static_cast<uint8_t>(c));
  EXPECT_EQ(crc, 0x29B1);  // the standard check value
}

// Every single-byte corruption is detected and leaves the settings untouched.
TEST(Record, EveryCorruptedByteIsRejected) {
  const std::vector<uint8_t> good = encode(custom());
  for (size_t i = 0; i < good.size(); ++i) {
    for (uint8_t flip : {0x01, 0x80, 0xFF}) {
      std::vector<uint8_t> bad = good;
      bad[i] ^= flip;
      lm::Settings out = lm::default_settings();
      const lm::LoadResult r = lm::record_decode(bad.data(), static_cast<uint16_t>(bad.size()), &out);
      ASSERT_NE(r, lm::LoadResult::Ok) << "byte " << i << " ^ " << int(flip);
      ASSERT_TRUE(same(out, lm::default_settings())) << "byte " << i;
    }
  }
}

TEST(Record, DistinctFailures) {
  std::vector<uint8_t> bytes = encode(custom());
  const uint16_t n = static_cast<uint16_t>(bytes.size());
  lm::Settings out = lm::default_settings();

  std::vector<uint8_t> erased(n, 0xFF);
  EXPECT_EQ(lm::record_decode(erased.data(), n, &out), lm::LoadResult::Empty);

  std::vector<uint8_t> b = bytes;
  b[0] = 'X';
  EXPECT_EQ(lm::record_decode(b.data(), n, &out), lm::LoadResult::BadMagic);
  b = bytes;
  b[2] = lm::kRecordVersion + 1;
  EXPECT_EQ(lm::record_decode(b.data(), n, &out), lm::LoadResult::BadVersion);
  b = bytes;
  b[3] = static_cast<uint8_t>(b[3] - 1);
  EXPECT_EQ(lm::record_decode(b.data(), n, &out), lm::LoadResult::BadLength);
  EXPECT_EQ(lm::record_decode(bytes.data(), static_cast<uint16_t>(n - 1), &out), lm::LoadResult::BadLength);
  b = bytes;
  b[10] ^= 0x5A;
  EXPECT_EQ(lm::record_decode(b.data(), n, &out), lm::LoadResult::BadCrc);
}

// A record whose CRC is right but whose value is out of range (e.g. written by
// a build with other limits) is refused too.
TEST(Record, OutOfRangeValueWithValidCrcIsRejected) {
  std::vector<uint8_t> bytes = encode(custom());
  bytes[4] = 0xFF;  // tick_ms low byte -> 0x..FF, beyond 1000
  bytes[5] = 0x7F;
  const uint8_t len = bytes[3];
  uint16_t crc = 0xFFFF;
  for (int i = 0; i < 4 + len; ++i) crc = lm::crc16_ccitt(crc, bytes[i]);
  bytes[4 + len] = static_cast<uint8_t>(crc);
  bytes[5 + len] = static_cast<uint8_t>(crc >> 8);
  lm::Settings out = lm::default_settings();
  EXPECT_EQ(lm::record_decode(bytes.data(), static_cast<uint16_t>(bytes.size()), &out), lm::LoadResult::BadValue);
  EXPECT_TRUE(same(out, lm::default_settings()));
}

// Guards the record layout: changing the parameter table without bumping
// kRecordVersion would make old records decode into the wrong fields.
TEST(Record, LayoutPinnedToVersion) {
  std::string names;
  for (uint8_t i = 0; i < lm::param_count(); ++i) {
    lm::ParamInfo info;
    lm::param_info(i, &info);
    names += info.name;
    names += ':';
    names += std::to_string(lm::param_width(info.type));
    names += ',';
  }
  uint16_t crc = 0xFFFF;
  for (char c : names) crc = lm::crc16_ccitt(crc, static_cast<uint8_t>(c));
  EXPECT_EQ(lm::kRecordVersion, 2);
  EXPECT_EQ(crc, kLayoutCrc) << "parameter table changed: bump kRecordVersion and update kLayoutCrc";
}

}  // namespace
