// Small text building and number parsing for the serial protocol: no printf,
// no float, no heap. Fixed-point values print with their decimals
// (4800 with 3 decimals -> "4.800").
//
//   char buf[32];
//   lm::Text t(buf, sizeof buf);
//   t.put("kp=").put_fixed(4800, 3);   // "kp=4.800", NUL-terminated
//   t.format(LM_F(" l=%u sd=%1"), 143, 25);  // " l=143 sd=2.5"
//   int32_t v;
//   bool ok = lm::parse_fixed("4.8", 3, &v);   // v = 4800
#pragma once
#include <stdint.h>

#include "core/compiler.h"

namespace lm {

// A format() argument: a number, or a pointer for %s and %r (16 bits on the
// AVR, so every argument travels in registers).
using Arg = uintptr_t;

class Text {
 public:
  LM_NOINLINE Text(char* buf, uint8_t capacity);  // capacity includes the terminating NUL (one copy: LTO would paste it ~30 times)
  Text& put(char c);
  Text& put(const char* s);
  Text& put_flash(const char* flash_s);
  Text& put_u16(uint16_t v);
  Text& put_i16(int16_t v);
  Text& put_u32(uint32_t v);
  Text& put_i32(int32_t v);
  Text& put_fixed(int32_t v, uint8_t decimals);  // decimals 0..3
  Text& put_hex16(uint16_t v);
  Text& put_hex8(uint8_t v);
  // Flash text with % fields filled from a..d in order: %u unsigned, %d signed,
  // %1 signed with one decimal (25 -> 2.5), %x four hex digits, %h two, %s a
  // flash string, %r a RAM string. Any other character after % is printed.
  Text& format(const char* flash_fmt, Arg a, Arg b, Arg c, Arg d);
  Text& format(const char* flash_fmt, Arg a, Arg b);  // short call sites: no zeros to load
  Text& format(const char* flash_fmt, Arg a);
  // Terminates the line with CR LF (as Arduino's Serial.println and every
  // serial monitor expect), overwriting the last characters if full.
  Text& end_line();
  const char* c_str() const { return buf_; }
  uint8_t size() const { return len_; }
  bool overflowed() const { return overflow_; }

 private:
  Text& put_digits(uint16_t w, uint8_t first);

  char* buf_;
  uint8_t cap_;
  uint8_t len_ = 0;
  bool overflow_ = false;
};

// Parses an optionally signed decimal with at most `decimals` fraction digits
// into value * 10^decimals; *out is written only on Ok. Not a number: empty,
// junk, no digit; TooManyDecimals: a number with more fraction digits than
// allowed; TooLarge: magnitude beyond 2e9.
enum class Parse : uint8_t { Ok = 0, NotANumber, TooManyDecimals, TooLarge };
Parse parse_fixed(const char* s, uint8_t decimals, int32_t* out);

// The index-th of `count` NUL-separated strings in flash ("a\0bc\0d", 1 -> "bc"),
// "?" when index >= count.
const char* flash_string_at(const char* packed, uint8_t index, uint8_t count);

bool text_equal(const char* a, const char* b);
bool text_equal_flash(const char* ram, const char* flash);

}  // namespace lm
