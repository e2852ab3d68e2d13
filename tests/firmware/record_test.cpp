#include "record.h"

#include <gtest/gtest.h>

#include <stddef.h>

#include <algorithm>
#include <vector>

#include "params.h"

namespace {

// CRC of "name@offset:width," over the table; see LayoutPinnedToVersion.
constexpr uint16_t kLayoutCrc = 64860;

std::vector<uint8_t> encode(const lm::Settings& s, uint8_t generation = 7) {
  lm::RecordEncoder enc;
  enc.begin(&s, generation);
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
  s.cal.left = {111, 888};
  s.robot.trim_permille = -42;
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
  EXPECT_EQ(bytes[3], sizeof(lm::Settings));
  EXPECT_EQ(bytes[4], 7);  // the generation
  lm::Settings out = lm::default_settings();
  uint8_t generation = 0;
  ASSERT_EQ(lm::record_decode(bytes.data(), static_cast<uint16_t>(bytes.size()), &out, &generation), lm::LoadResult::Ok);
  EXPECT_TRUE(same(out, s));
  EXPECT_EQ(generation, 7);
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
  const int h = lm::kRecordHeader;
  const size_t tick = offsetof(lm::Settings, config.tick_ms);
  bytes[h + tick] = 0xFF;  // tick_ms 0x7FFF, beyond 1000
  bytes[h + tick + 1] = 0x7F;
  const uint8_t len = bytes[3];
  uint16_t crc = 0xFFFF;
  for (int i = 0; i < h + len; ++i) crc = lm::crc16_ccitt(crc, bytes[i]);
  bytes[h + len] = static_cast<uint8_t>(crc);
  bytes[h + len + 1] = static_cast<uint8_t>(crc >> 8);
  lm::Settings out = lm::default_settings();
  EXPECT_EQ(lm::record_decode(bytes.data(), static_cast<uint16_t>(bytes.size()), &out), lm::LoadResult::BadValue);
  EXPECT_TRUE(same(out, lm::default_settings()));
}

// record_load over a 1 KB EEPROM image.
std::vector<uint8_t> g_eeprom;
void read_eeprom(uint16_t addr, uint8_t* dst, uint16_t n) {
  for (uint16_t i = 0; i < n; ++i) dst[i] = g_eeprom.at(addr + i);
}
void put(uint8_t copy, const std::vector<uint8_t>& record) {
  std::copy(record.begin(), record.end(), g_eeprom.begin() + lm::record_address(copy));
}
lm::Settings with_kp(int32_t kp_milli) {
  lm::Settings s = lm::default_settings();
  s.config.kp_milli = kp_milli;
  return s;
}

TEST(RecordLoad, BothCopiesErasedIsEmptyAndTheFirstSaveGoesToCopy0) {
  g_eeprom.assign(1024, 0xFF);
  lm::Settings out = with_kp(1000);
  lm::RecordSlot where;
  EXPECT_EQ(lm::record_load(&read_eeprom, &out, &where), lm::LoadResult::Empty);
  EXPECT_EQ(out.config.kp_milli, 1000);
  EXPECT_EQ(lm::record_next_copy(where), 0);
  EXPECT_EQ(lm::record_next_generation(where), 1);
}

TEST(RecordLoad, TheNewerValidCopyWins) {
  struct Case { uint8_t gen0, gen1; int32_t expect_kp; uint8_t expect_copy; };
  for (const Case c : {Case{1, 2, 2000, 1}, Case{3, 2, 1000, 0}, Case{255, 0, 2000, 1}, Case{0, 255, 1000, 0}}) {
    g_eeprom.assign(1024, 0xFF);
    put(0, encode(with_kp(1000), c.gen0));
    put(1, encode(with_kp(2000), c.gen1));
    lm::Settings out = lm::default_settings();
    lm::RecordSlot where;
    ASSERT_EQ(lm::record_load(&read_eeprom, &out, &where), lm::LoadResult::Ok);
    EXPECT_EQ(out.config.kp_milli, c.expect_kp) << int(c.gen0) << "/" << int(c.gen1);
    EXPECT_EQ(where.copy, c.expect_copy);
    EXPECT_EQ(where.other, lm::LoadResult::Ok);
    EXPECT_EQ(lm::record_next_copy(where), 1 - c.expect_copy);
    EXPECT_EQ(lm::record_next_generation(where), static_cast<uint8_t>((c.expect_copy ? c.gen1 : c.gen0) + 1));
  }
}

// A save cut short (reset, power) leaves the newer copy half written: the
// older one is loaded, and the damage is reported.
TEST(RecordLoad, AnInterruptedSaveKeepsTheCopyBefore) {
  const std::vector<uint8_t> old_record = encode(with_kp(1000), 4), new_record = encode(with_kp(2000), 5);
  for (size_t written = 1; written < new_record.size(); ++written) {
    g_eeprom.assign(1024, 0xFF);
    put(0, old_record);
    const std::vector<uint8_t> before = encode(with_kp(500), 3);  // what copy 1 held before
    put(1, before);
    std::copy(new_record.begin(), new_record.begin() + static_cast<long>(written),
              g_eeprom.begin() + lm::record_address(1));
    const bool copy1_changed = !std::equal(before.begin(), before.end(), g_eeprom.begin() + lm::record_address(1));
    lm::Settings out = lm::default_settings();
    lm::RecordSlot where;
    ASSERT_EQ(lm::record_load(&read_eeprom, &out, &where), lm::LoadResult::Ok) << written;
    EXPECT_EQ(out.config.kp_milli, 1000) << written << " bytes of the new copy written";
    EXPECT_EQ(where.copy, 0);
    // Until the new bytes differ from the old ones, copy 1 is still the older valid record.
    EXPECT_EQ(where.other == lm::LoadResult::Ok, !copy1_changed) << written;
  }
}

TEST(RecordLoad, NeitherCopyValidReportsTheFailureNotEmpty) {
  g_eeprom.assign(1024, 0xFF);
  std::vector<uint8_t> bad = encode(with_kp(1000), 1);
  bad[lm::kRecordHeader + 2] ^= 0x10;
  put(1, bad);
  lm::Settings out = with_kp(42);
  lm::RecordSlot where;
  EXPECT_EQ(lm::record_load(&read_eeprom, &out, &where), lm::LoadResult::BadCrc);
  EXPECT_EQ(out.config.kp_milli, 42);
  EXPECT_EQ(lm::record_next_copy(where), 0);
}

// Guards the record layout: the payload is the Settings image, so moving,
// adding or resizing a field without bumping kRecordVersion would make old
// records decode into the wrong fields. The layout is the same on the host
// and the AVR (no padding: static_asserts in config.h and settings.h).
TEST(Record, LayoutPinnedToVersion) {
  std::string layout;
  for (uint8_t i = 0; i < lm::param_count(); ++i) {
    lm::ParamInfo info;
    lm::param_info(i, &info);
    layout += std::string(lm::param_flash_name(i)) + "@" + std::to_string(info.offset) + ":" +
              std::to_string(lm::param_width(info.type)) + ",";
  }
  uint16_t crc = 0xFFFF;
  for (char c : layout) crc = lm::crc16_ccitt(crc, static_cast<uint8_t>(c));
  EXPECT_EQ(sizeof(lm::Settings), 88u);
  EXPECT_EQ(lm::kRecordVersion, 6);
  EXPECT_EQ(crc, kLayoutCrc) << "Settings layout changed: bump kRecordVersion and update kLayoutCrc";
}

// Every byte of the payload belongs to exactly one parameter but the spare
// bytes that keep the struct free of padding: the image holds nothing the
// table does not check on load.
TEST(Record, EveryPayloadByteIsAParameterOrSpare) {
  std::vector<int> owner(sizeof(lm::Settings), 0);
  for (size_t b : {offsetof(lm::Settings, config.spare), offsetof(lm::Settings, robot.spare)})
    owner.at(b) = 1;
  for (uint8_t i = 0; i < lm::param_count(); ++i) {
    lm::ParamInfo info;
    lm::param_info(i, &info);
    for (uint8_t b = 0; b < lm::param_width(info.type); ++b) ++owner.at(info.offset + b);
  }
  for (size_t b = 0; b < owner.size(); ++b) EXPECT_EQ(owner[b], 1) << "byte " << b;
}

}  // namespace
