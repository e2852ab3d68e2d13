#include "text.h"

#include "core/compiler.h"
#include "hal/progmem.h"

namespace lm {

LM_NOINLINE Text::Text(char* buf, uint8_t capacity) : buf_(buf), cap_(capacity) {
  if (cap_ > 0) buf_[0] = '\0';
}

Text& Text::put(char c) {
  if (len_ + 1 < cap_) {
    buf_[len_++] = c;
    buf_[len_] = '\0';
  } else {
    overflow_ = true;
  }
  return *this;
}

Text& Text::put(const char* s) {
  while (*s) put(*s++);
  return *this;
}

Text& Text::put_flash(const char* s) {
  for (char c; (c = static_cast<char>(lm_flash_byte(s))) != '\0'; ++s) put(c);
  return *this;
}

// Digits by repeated subtraction of powers of ten, in 16 bits when the value
// fits: the AVR has no divider, and dividing by 10 in 32 bits costs ~600
// cycles per digit (the telemetry row alone took ~1.5 ms that way).
static const uint16_t kPowersOfTen[] LM_FLASH = {10000, 1000, 100, 10, 1};

// The digits of w from power kPowersOfTen[first] down; with first = 1 exactly
// four, leading zeros included (the low part of a 32-bit value).
Text& Text::put_digits(uint16_t w, uint8_t first) {
  bool started = first != 0;
  for (uint8_t i = first; i < 5; ++i) {
    const uint16_t p = lm_flash_u16(&kPowersOfTen[i]);
    char d = '0';
    while (w >= p) {
      w = static_cast<uint16_t>(w - p);
      ++d;
    }
    if (d != '0' || started || i == 4) {
      put(d);
      started = true;
    }
  }
  return *this;
}

Text& Text::put_u16(uint16_t v) { return put_digits(v, 0); }

Text& Text::put_u32(uint32_t v) {
  if (v <= 0xFFFF) return put_digits(static_cast<uint16_t>(v), 0);
  // Rare (times, large values): the digits above 10^4, then four more.
  put_u32(v / 10000UL);
  return put_digits(static_cast<uint16_t>(v % 10000UL), 1);
}

Text& Text::put_i16(int16_t v) {
  if (v < 0) put('-');
  return put_digits(static_cast<uint16_t>(v < 0 ? -v : v), 0);  // -(-32768) as uint16 is 32768
}

Text& Text::put_i32(int32_t v) {
  if (v < 0) {
    put('-');
    return put_u32(static_cast<uint32_t>(-(v + 1)) + 1u);
  }
  return put_u32(static_cast<uint32_t>(v));
}

Text& Text::put_fixed(int32_t v, uint8_t decimals) {
  if (v < 0) put('-');
  char digits[11];
  Text d(digits, sizeof digits);
  d.put_u32(v < 0 ? static_cast<uint32_t>(-(v + 1)) + 1u : static_cast<uint32_t>(v));
  const uint8_t n = d.size();
  const int8_t before = static_cast<int8_t>(n - decimals);  // digits before the point
  if (before <= 0) put('0');
  for (int8_t i = 0; i < before; ++i) put(digits[i]);
  if (decimals == 0) return *this;
  put('.');
  for (int8_t z = before; z < 0; ++z) put('0');  // "5" with 3 decimals is 0.005
  for (uint8_t i = before < 0 ? 0 : static_cast<uint8_t>(before); i < n; ++i) put(digits[i]);
  return *this;
}

Text& Text::put_hex8(uint8_t v) {
  for (int8_t shift = 4; shift >= 0; shift -= 4) {
    const uint8_t nib = (v >> shift) & 0xF;
    put(static_cast<char>(nib < 10 ? '0' + nib : 'A' + nib - 10));
  }
  return *this;
}

Text& Text::put_hex16(uint16_t v) {
  put_hex8(static_cast<uint8_t>(v >> 8));
  return put_hex8(static_cast<uint8_t>(v));
}

Text& Text::format(const char* f, Arg a, Arg b, Arg c, Arg d) {
  const Arg args[4] = {a, b, c, d};
  uint8_t next = 0;
  for (char ch; (ch = static_cast<char>(lm_flash_byte(f++))) != '\0';) {
    if (ch != '%') {
      put(ch);
      continue;
    }
    ch = static_cast<char>(lm_flash_byte(f++));
    const Arg v = next < 4 ? args[next] : 0;
    ++next;
    switch (ch) {
      case 'u': put_u16(static_cast<uint16_t>(v)); break;
      case 'd': put_i16(static_cast<int16_t>(v)); break;
      case '1': put_fixed(static_cast<int16_t>(v), 1); break;
      case 'x': put_hex16(static_cast<uint16_t>(v)); break;
      case 'h': put_hex8(static_cast<uint8_t>(v)); break;
      case 's': put_flash(reinterpret_cast<const char*>(v)); break;
      case 'r': put(reinterpret_cast<const char*>(v)); break;
      case '\0': return *this;
      default:
        --next;
        put(ch);
    }
  }
  return *this;
}

Text& Text::format(const char* f, Arg a, Arg b) { return format(f, a, b, 0, 0); }
Text& Text::format(const char* f, Arg a) { return format(f, a, 0, 0, 0); }

Text& Text::end_line() {
  if (cap_ < 3) return *this;
  if (len_ + 2 >= cap_) len_ = static_cast<uint8_t>(cap_ - 3);
  buf_[len_++] = '\r';
  buf_[len_++] = '\n';
  buf_[len_] = '\0';
  return *this;
}

Parse parse_fixed(const char* s, uint8_t decimals, int32_t* out) {
  const bool negative = *s == '-';
  if (*s == '-' || *s == '+') ++s;
  uint32_t value = 0;
  int8_t places = -1;  // digits after the point; -1: no point yet
  bool digits = false, too_many = false, too_large = false;
  for (; *s; ++s) {
    if (*s == '.' && places < 0) {
      places = 0;
      continue;
    }
    const uint8_t d = static_cast<uint8_t>(*s - '0');
    if (d > 9) return Parse::NotANumber;
    digits = true;
    if (places >= 0 && ++places > static_cast<int8_t>(decimals)) {
      too_many = true;
      places = static_cast<int8_t>(decimals);  // keep reading: junk later still makes it not a number
      continue;
    }
    if (value > 200000000UL) too_large = true;
    else value = value * 10 + d;
  }
  if (!digits) return Parse::NotANumber;
  if (too_many) return Parse::TooManyDecimals;
  for (int8_t p = places < 0 ? 0 : places; p < static_cast<int8_t>(decimals); ++p) {
    if (value > 200000000UL) too_large = true;
    value *= 10;
  }
  if (too_large || value > 2000000000UL) return Parse::TooLarge;
  *out = negative ? -static_cast<int32_t>(value) : static_cast<int32_t>(value);
  return Parse::Ok;
}

const char* flash_string_at(const char* p, uint8_t index, uint8_t count) {
  if (index >= count) return LM_F("?");
  for (; index > 0; --index)
    while (lm_flash_byte(p++) != 0) {
    }
  return p;
}

bool text_equal(const char* a, const char* b) {
  while (*a && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

bool text_equal_flash(const char* ram, const char* flash) {
  for (;; ++ram, ++flash) {
    const char f = static_cast<char>(lm_flash_byte(flash));
    if (*ram != f) return false;
    if (f == '\0') return true;
  }
}

}  // namespace lm
