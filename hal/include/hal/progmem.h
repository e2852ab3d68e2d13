// Strings and tables in flash. On the ATmega328P a plain string literal is
// copied into SRAM at start-up, so fixed text and tables live in program
// memory and are read with these helpers. This header is the one place with a
// target switch: on the host the same code reads ordinary memory, so the
// firmware's text handling can be unit-tested.
//
//   LM_FLASH_STRING(kHello, "OK hello");
//   char c = lm_flash_byte(&kHello[0]);
//   text.put_flash(LM_F("inline literal, also in flash"));
#pragma once
#include <stdint.h>
#include <string.h>

#if defined(__AVR__)
#include <avr/pgmspace.h>
#define LM_FLASH PROGMEM
#define LM_F(text) PSTR(text)
inline uint8_t lm_flash_byte(const void* p) { return pgm_read_byte(p); }
inline uint16_t lm_flash_u16(const uint16_t* p) { return pgm_read_word(p); }
inline void lm_flash_copy(void* dst, const void* src, size_t n) { memcpy_P(dst, src, n); }
inline uintptr_t lm_flash_word(const void* p) { return pgm_read_word(p); }  // a pointer stored in flash
#else
#define LM_FLASH
#define LM_F(text) (text)
inline uint8_t lm_flash_byte(const void* p) { return *static_cast<const uint8_t*>(p); }
inline uint16_t lm_flash_u16(const uint16_t* p) { return *p; }
inline void lm_flash_copy(void* dst, const void* src, size_t n) { memcpy(dst, src, n); }
inline uintptr_t lm_flash_word(const void* p) {
  uintptr_t v;
  memcpy(&v, p, sizeof v);
  return v;
}
#endif

#define LM_FLASH_STRING(name, text) static const char name[] LM_FLASH = text
