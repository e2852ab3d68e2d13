#include "text.h"

#include <gtest/gtest.h>

#include <string>

namespace {

std::string fixed(int32_t v, uint8_t d) {
  char buf[32];
  lm::Text t(buf, sizeof buf);
  t.put_fixed(v, d);
  return t.c_str();
}

TEST(Text, FixedPointFormatting) {
  EXPECT_EQ(fixed(4800, 3), "4.800");
  EXPECT_EQ(fixed(-500, 3), "-0.500");
  EXPECT_EQ(fixed(0, 3), "0.000");
  EXPECT_EQ(fixed(200, 1), "20.0");
  EXPECT_EQ(fixed(-5, 1), "-0.5");
  EXPECT_EQ(fixed(42, 0), "42");
  EXPECT_EQ(fixed(INT32_MIN, 0), "-2147483648");
  EXPECT_EQ(fixed(1000000, 3), "1000.000");
}

TEST(Text, NeverOverrunsItsBuffer) {
  char buf[8];
  lm::Text t(buf, sizeof buf);
  t.put("abcdefghijkl");
  EXPECT_TRUE(t.overflowed());
  EXPECT_EQ(std::string(t.c_str()), "abcdefg");
  EXPECT_EQ(t.size(), 7);
}

TEST(Text, Hex) {
  char buf[8];
  lm::Text t(buf, sizeof buf);
  t.put_hex16(0x1A2B);
  EXPECT_EQ(std::string(t.c_str()), "1A2B");
}

TEST(Text, ParseFixedTable) {
  using P = lm::Parse;
  struct Case { const char* s; uint8_t d; P r; int32_t v; };
  const Case cases[] = {
      {"4.8", 3, P::Ok, 4800},   {"5", 3, P::Ok, 5000},     {"-0.5", 3, P::Ok, -500},
      {"+2.25", 3, P::Ok, 2250}, {".5", 3, P::Ok, 500},     {"1.", 3, P::Ok, 1000},
      {"0.001", 3, P::Ok, 1},    {"20.5", 1, P::Ok, 205},   {"150", 0, P::Ok, 150},
      {"2000000000", 0, P::Ok, 2000000000}, {"-2000000", 3, P::Ok, -2000000000},
      {"", 3, P::NotANumber, 0},        {"-", 3, P::NotANumber, 0},       {".", 3, P::NotANumber, 0},
      {"4.8x", 3, P::NotANumber, 0},    {"abc", 3, P::NotANumber, 0},     {"1.2345", 3, P::TooManyDecimals, 0},
      {"1.5", 0, P::TooManyDecimals, 0}, {"1e3", 3, P::NotANumber, 0},     {"99999999999", 0, P::TooLarge, 0},
      {"3000000", 3, P::TooLarge, 0},   {"1 2", 0, P::NotANumber, 0},     {"--1", 0, P::NotANumber, 0},
      {"1.2.3", 3, P::NotANumber, 0},   {"1.23x4", 1, P::NotANumber, 0},  {"2000000001", 0, P::TooLarge, 0},
      {"120.5555", 3, P::TooManyDecimals, 0}, {"00000000000000000001", 0, P::Ok, 1},
  };
  for (const auto& c : cases) {
    int32_t v = -12345;
    EXPECT_EQ(lm::parse_fixed(c.s, c.d, &v), c.r) << '"' << c.s << '"';
    if (c.r == P::Ok) EXPECT_EQ(v, c.v) << '"' << c.s << '"';
    else EXPECT_EQ(v, -12345) << "output untouched on failure";
  }
}

}  // namespace

namespace {

TEST(Text, UnsignedTable) {
  struct Case { uint32_t v; const char* s; };
  const Case cases[] = {{0, "0"}, {7, "7"}, {10, "10"}, {65535, "65535"}, {65536, "65536"}, {100000, "100000"},
                        {100001, "100001"}, {1234567, "1234567"}, {4000000000UL, "4000000000"},
                        {4294967295UL, "4294967295"}, {99999, "99999"}, {1000000, "1000000"}};
  for (const auto& c : cases) {
    char buf[16];
    lm::Text t(buf, sizeof buf);
    t.put_u32(c.v);
    EXPECT_STREQ(t.c_str(), c.s);
  }
}

}  // namespace
