// libFuzzer: the EEPROM record decoder (firmware/record.h) on arbitrary EEPROM
// contents: the first kRecordSize bytes as one record, the first
// 2 x kRecordMaxSize (erased beyond the input) as the two copies.
//
// Checked:
//   - record_decode leaves *out and *generation untouched unless it returns Ok;
//   - a record it accepts has every parameter within the parameter table, and
//     encoding what it decoded gives back the same bytes (a record that loads
//     is one the firmware could have written);
//   - record_load picks a copy that decodes Ok with the generation it reports,
//     loads exactly that copy's settings, and otherwise leaves *out untouched.
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cstdio>
#include <cstdlib>

#include "params.h"
#include "record.h"

namespace {

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "firmware_record_fuzz: %s\n", what);
  std::abort();
}

uint8_t g_eeprom[2 * lm::kRecordMaxSize];

void read_eeprom(uint16_t addr, uint8_t* dst, uint16_t n) {
  if (addr + n > sizeof g_eeprom) fail("record_load read past both copies");
  memcpy(dst, g_eeprom + addr, n);
}

void check_decoded(const uint8_t* record, const lm::Settings& s, uint8_t generation) {
  for (uint8_t i = 0; i < lm::param_count(); ++i) {
    lm::ParamInfo info;
    lm::param_info(i, &info);
    if (!lm::param_in_range(info, lm::param_get_raw(s, i))) fail("an accepted record holds a value out of range");
  }
  lm::RecordEncoder enc;
  enc.begin(&s, generation);
  for (uint16_t i = 0; i < enc.size(); ++i)
    if (enc.next() != record[i]) fail("re-encoding an accepted record gives other bytes");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lm::Settings out, untouched;
  memset(&out, 0xA5, sizeof out);
  untouched = out;
  uint8_t generation = 0x5A;
  const uint16_t n = static_cast<uint16_t>(size > 0xFFFF ? 0xFFFF : size);
  const lm::LoadResult r = lm::record_decode(data, n, &out, &generation);
  if (r == lm::LoadResult::Ok) {
    check_decoded(data, out, generation);
  } else if (memcmp(&out, &untouched, sizeof out) != 0 || generation != 0x5A) {
    fail("a refused record changed the output");
  }
  if (static_cast<uint8_t>(r) > static_cast<uint8_t>(lm::LoadResult::BadValue)) fail("unknown load result");

  memset(g_eeprom, 0xFF, sizeof g_eeprom);
  memcpy(g_eeprom, data, size < sizeof g_eeprom ? size : sizeof g_eeprom);
  memset(&out, 0xA5, sizeof out);
  lm::RecordSlot where;
  const lm::LoadResult loaded = lm::record_load(&read_eeprom, &out, &where);
  if (loaded != lm::LoadResult::Ok) {
    if (memcmp(&out, &untouched, sizeof out) != 0) fail("a failed load changed the settings");
    if (loaded == lm::LoadResult::Empty && where.other != lm::LoadResult::Empty) fail("empty beats a failure");
    return 0;
  }
  if (where.copy > 1) fail("loaded copy is neither 0 nor 1");
  lm::Settings copy;
  uint8_t copy_generation = 0;
  if (lm::record_decode(g_eeprom + lm::record_address(where.copy), lm::kRecordSize, &copy, &copy_generation) !=
      lm::LoadResult::Ok)
    fail("the loaded copy does not decode");
  if (memcmp(&copy, &out, sizeof out) != 0 || copy_generation != where.generation)
    fail("loaded settings or generation differ from the copy's");
  return 0;
}
