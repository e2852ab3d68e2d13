// sim/src/ihex.cpp: every record type, errors with file:line, flash bounds.
#include "sim/ihex.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/error.h"

namespace {

using lmsim::HexImage;
using lmsim::parse_ihex;

// One record with its checksum: rec(0x00, 0x0100, {1, 2}) -> ":020100000102FA".
std::string rec(uint8_t type, uint16_t offset, const std::vector<uint8_t>& data) {
  std::vector<uint8_t> b = {static_cast<uint8_t>(data.size()), static_cast<uint8_t>(offset >> 8),
                            static_cast<uint8_t>(offset & 0xFF), type};
  b.insert(b.end(), data.begin(), data.end());
  uint8_t sum = 0;
  for (uint8_t v : b) sum = static_cast<uint8_t>(sum + v);
  b.push_back(static_cast<uint8_t>(0x100 - sum));
  std::string s = ":";
  char hex[3];
  for (uint8_t v : b) {
    std::snprintf(hex, sizeof hex, "%02X", v);
    s += hex;
  }
  return s + "\n";
}

const std::string kEof = ":00000001FF\n";

std::string error_of(const std::string& text, uint32_t limit = 32768) {
  try {
    parse_ihex(text, "t.hex", limit);
  } catch (const lmsim::SimError& e) {
    return e.what();
  }
  return "";
}

TEST(Ihex, RecordHelperMatchesAKnownLine) {
  // From Optiboot's hex: the start segment address record CS:IP = 0000:7E00.
  EXPECT_EQ(rec(0x03, 0, {0x00, 0x00, 0x7E, 0x00}), ":0400000300007E007B\n");
}

TEST(Ihex, ContiguousRecordsMergeAndGapsStartNewChunks) {
  const HexImage img = parse_ihex(rec(0x00, 0x0000, {1, 2, 3, 4}) + rec(0x00, 0x0004, {5, 6}) +
                                      rec(0x00, 0x7E00, {7}) + rec(0x00, 0x0100, {8, 9}) + kEof,
                                  "t.hex");
  ASSERT_EQ(img.chunks.size(), 3u);
  EXPECT_EQ(img.chunks[0].address, 0x0000u);
  EXPECT_EQ(img.chunks[0].bytes, (std::vector<uint8_t>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(img.chunks[1].address, 0x7E00u);
  EXPECT_EQ(img.chunks[2].address, 0x0100u);  // file order kept
  EXPECT_EQ(img.size(), 9u);
  EXPECT_EQ(img.lowest(), 0u);
  EXPECT_EQ(img.end(), 0x7E01u);
  EXPECT_FALSE(img.start_address.has_value());
}

struct StartCase {
  const char* what;
  uint8_t type;
  std::vector<uint8_t> data;
  uint32_t expected;
};

TEST(Ihex, StartAddressRecords) {
  const StartCase cases[] = {
      {"start segment 0000:7E00", 0x03, {0x00, 0x00, 0x7E, 0x00}, 0x7E00},
      {"start segment 07E0:0010", 0x03, {0x07, 0xE0, 0x00, 0x10}, 0x7E10},
      {"start linear 0x00007E00", 0x05, {0x00, 0x00, 0x7E, 0x00}, 0x7E00},
      {"start linear 0x12345678", 0x05, {0x12, 0x34, 0x56, 0x78}, 0x12345678},
  };
  for (const auto& c : cases) {
    const HexImage img = parse_ihex(rec(0x00, 0, {0xAA}) + rec(c.type, 0, c.data) + kEof, "t.hex");
    ASSERT_TRUE(img.start_address.has_value()) << c.what;
    EXPECT_EQ(*img.start_address, c.expected) << c.what;
    EXPECT_EQ(img.size(), 1u) << c.what << ": a start address is not data";
  }
}

TEST(Ihex, ExtendedAddressRecordsMoveTheBase) {
  // Extended linear address 0x0001 -> 0x10000 + offset; extended segment 0x1000 -> 0x10000 + offset.
  const HexImage lin = parse_ihex(rec(0x04, 0, {0x00, 0x01}) + rec(0x00, 0x0010, {1, 2}) + kEof, "t.hex", 0x20000);
  ASSERT_EQ(lin.chunks.size(), 1u);
  EXPECT_EQ(lin.chunks[0].address, 0x10010u);
  const HexImage seg = parse_ihex(rec(0x02, 0, {0x10, 0x00}) + rec(0x00, 0x0020, {3}) + kEof, "t.hex", 0x20000);
  EXPECT_EQ(seg.chunks[0].address, 0x10020u);
  // Back to 0 with a second extended linear record.
  const HexImage back = parse_ihex(rec(0x04, 0, {0x00, 0x01}) + rec(0x00, 0, {1}) + rec(0x04, 0, {0x00, 0x00}) +
                                       rec(0x00, 0, {2}) + kEof,
                                   "t.hex", 0x20000);
  ASSERT_EQ(back.chunks.size(), 2u);
  EXPECT_EQ(back.chunks[1].address, 0u);
}

TEST(Ihex, DataBeyondTheFlashIsRefused) {
  // The ATmega328P's 32 KB end at 0x8000: the last byte may be 0x7FFF, not 0x8000.
  EXPECT_EQ(error_of(rec(0x00, 0x7FF0, std::vector<uint8_t>(16, 0)) + kEof), "");
  const std::string e = error_of(rec(0x00, 0x7FF8, std::vector<uint8_t>(16, 0)) + kEof);
  EXPECT_NE(e.find("t.hex:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("past the end of flash (32768 bytes)"), std::string::npos) << e;
  // Above 64 KB through an extended linear address: refused too.
  const std::string high = error_of(rec(0x04, 0, {0x00, 0x01}) + rec(0x00, 0, {1}) + kEof);
  EXPECT_NE(high.find("t.hex:2:"), std::string::npos) << high;
}

struct BadCase {
  const char* what;
  std::string text;
  const char* where;  // "file:line" the message must start with
  const char* says;
};

TEST(Ihex, MalformedFilesNameFileAndLine) {
  std::string bad_sum = rec(0x00, 0, {1, 2});
  bad_sum[bad_sum.size() - 2] = bad_sum[bad_sum.size() - 2] == '0' ? '1' : '0';  // corrupt the checksum
  const BadCase cases[] = {
      {"checksum", rec(0x00, 0, {9}) + bad_sum + kEof, "t.hex:2:", "checksum mismatch"},
      {"no colon", "0100000001FE\n" + kEof, "t.hex:1:", "expected ':'"},
      {"bad digit", ":01000000G1FE\n" + kEof, "t.hex:1:", "not a hex digit"},
      {"short", ":0100\n" + kEof, "t.hex:1:", "truncated record"},
      {"count", ":0200000001FD\n" + kEof, "t.hex:1:", "does not match the record length"},
      {"unknown type", rec(0x06, 0, {}) + kEof, "t.hex:1:", "unknown record type 6"},
      {"after eof", kEof + rec(0x00, 0, {1}), "t.hex:2:", "after the end-of-file record"},
      {"no eof", rec(0x00, 0, {1}), "t.hex:1", "missing end-of-file record"},
      {"ela size", rec(0x04, 0, {1}) + kEof, "t.hex:1:", "extended linear address needs 2 bytes"},
      {"start size", rec(0x05, 0, {1, 2}) + kEof, "t.hex:1:", "start linear address needs 4 bytes"},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(c.text);
    EXPECT_EQ(e.rfind(c.where, 0), 0u) << c.what << ": " << e;
    EXPECT_NE(e.find(c.says), std::string::npos) << c.what << ": " << e;
  }
}

TEST(Ihex, CrLfLineEndsAndBlankLinesAreAccepted) {
  const HexImage img = parse_ihex(":0100000001FE\r\n\r\n:00000001FF\r\n", "t.hex");
  ASSERT_EQ(img.chunks.size(), 1u);
  EXPECT_EQ(img.chunks[0].bytes, std::vector<uint8_t>{1});
}

// Found by sim_ihex_fuzz in make test (22 December 2026,
// tests/fuzz/corpus/sim_ihex_fuzz/regress-empty-record-eof-with-data): an empty
// data record made an empty chunk (lowest() == end() with chunks present), and
// an end-of-file record carrying 16 bytes was taken as the end.
TEST(Ihex, EmptyDataRecordsMakeNoChunkAndAnEofRecordHasNoData) {
  const lmsim::HexImage img = parse_ihex(rec(0x00, 0x0000, {}) + rec(0x00, 0x0010, {7}) + rec(0x00, 0x0011, {}) + kEof, "t.hex", 32768);
  ASSERT_EQ(img.chunks.size(), 1u);
  EXPECT_EQ(img.lowest(), 0x10u);
  EXPECT_EQ(img.end(), 0x11u);
  EXPECT_TRUE(parse_ihex(rec(0x00, 0x0000, {}) + kEof, "t.hex", 32768).chunks.empty());
  EXPECT_EQ(error_of(rec(0x00, 0x0000, {}) + rec(0x01, 0x0000, {0, 0, 2, 3})),
            "t.hex:2:2: end-of-file record with data (its byte count must be 00)");
}

TEST(Ihex, MissingFileIsReported) {
  try {
    lmsim::read_ihex("/nonexistent/boot.hex");
    FAIL() << "no error";
  } catch (const lmsim::SimError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/boot.hex: cannot open"), std::string::npos) << e.what();
  }
}

}  // namespace

namespace {

TEST(IhexWrap, DataThatWrapsPast4GiBIsRefused) {
  // Extended linear address 0xFFFF, 32 bytes at 0xFFF0: 0xFFFFFFF0 + 32 would wrap to 0x10.
  const std::string text = ":02000004FFFFFC\n:20FFF000" + std::string(64, '0') + "F1\n:00000001FF\n";
  try {
    lmsim::parse_ihex(text, "wrap.hex");
    FAIL() << "accepted";
  } catch (const lmsim::SimError& e) {
    EXPECT_NE(std::string(e.what()).find("wrap.hex:2:4: data at 0xfffffff0 runs past the end of flash"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
