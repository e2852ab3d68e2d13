#include "text.h"

#include "hal/progmem.h"

namespace lm {

Text::Text(char* buf, uint8_t capacity) : buf_(buf), cap_(capacity) {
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

Text& Text::put_u32(uint32_t v) {
  uint8_t first = 0;  // index of the first power to print; 1 = exactly four digits
  if (v > 0xFFFF) {   // rare (times, large values): the digits above 10^4, then four more
    put_u32(v / 10000UL);
    v %= 10000UL;
    first = 1;
  }
  uint16_t w = static_cast<uint16_t>(v);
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

Text& Text::put_i32(int32_t v) {
  if (v < 0) {
    put('-');
    return put_u32(static_cast<uint32_t>(-(v + 1)) + 1u);
  }
  return put_u32(static_cast<uint32_t>(v));
}

Text& Text::put_fixed(int32_t v, uint8_t decimals) {
  if (decimals == 0) return put_i32(v);
  uint32_t scale = 1;
  for (uint8_t i = 0; i < decimals; ++i) scale *= 10;
  uint32_t mag = v < 0 ? static_cast<uint32_t>(-(v + 1)) + 1u : static_cast<uint32_t>(v);
  if (v < 0) put('-');
  put_u32(mag / scale).put('.');
  uint32_t frac = mag % scale;
  for (uint32_t s = scale / 10; s > 0; s /= 10) {
    put(static_cast<char>('0' + frac / s));
    frac %= s;
  }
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
      case 'u': put_u32(static_cast<uint16_t>(v)); break;
      case 'd': put_i32(static_cast<int16_t>(v)); break;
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

Text& Text::end_line() {
  if (cap_ < 2) return *this;
  if (len_ + 1 >= cap_) len_ = static_cast<uint8_t>(cap_ - 2);
  buf_[len_++] = '\n';
  buf_[len_] = '\0';
  return *this;
}

bool parse_fixed(const char* s, uint8_t decimals, int32_t* out) {
  bool negative = false;
  if (*s == '-' || *s == '+') negative = *s++ == '-';
  const uint32_t kMax = 2000000000UL;
  uint32_t value = 0;
  uint8_t int_digits = 0;
  for (; *s >= '0' && *s <= '9'; ++s, ++int_digits) {
    if (value > (kMax - 9) / 10) return false;
    value = value * 10 + static_cast<uint32_t>(*s - '0');
  }
  uint8_t frac_digits = 0;
  if (*s == '.') {
    ++s;
    for (; *s >= '0' && *s <= '9'; ++s, ++frac_digits) {
      if (frac_digits >= decimals) return false;
      if (value > (kMax - 9) / 10) return false;
      value = value * 10 + static_cast<uint32_t>(*s - '0');
    }
    if (frac_digits == 0 && int_digits == 0) return false;
  }
  if (*s != '\0' || (int_digits == 0 && frac_digits == 0)) return false;
  for (; frac_digits < decimals; ++frac_digits) {
    if (value > kMax / 10) return false;
    value *= 10;
  }
  *out = negative ? -static_cast<int32_t>(value) : static_cast<int32_t>(value);
  return true;
}

int8_t decimal_places(const char* s) {
  if (*s == '-' || *s == '+') ++s;
  uint8_t digits = 0;
  int8_t places = -1;
  for (; *s; ++s) {
    if (*s == '.' && places < 0) places = 0;
    else if (*s < '0' || *s > '9' || places >= 100) return -1;
    else if (places >= 0) ++places;
    else ++digits;
  }
  if (digits == 0 && places <= 0) return -1;
  return places < 0 ? 0 : places;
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
