// The parameter table behind `get`, `set`, `params` and the EEPROM record:
// every field of lm::Settings with its type, unit scale and range, in flash,
// in the order of the names in contract/params.h (docs/serial.md lists the
// same table for users).
//
//   int8_t i = lm::param_find("kp");
//   lm::SetResult r = lm::param_set_text(settings, i, "5.2");   // kp_milli = 5200
//   char buf[32]; lm::Text t(buf, sizeof buf);
//   lm::param_format(t, settings, i);                           // "kp=5.200"
#pragma once
#include <stdint.h>

#include "settings.h"
#include "text.h"

namespace lm {

enum class ParamType : uint8_t {
  U8 = 0,    // uint8_t, integer
  U16,       // uint16_t, integer
  Deci16,    // int16_t with one decimal (0.1 units)
  Milli32,   // int32_t with three decimals (0.001 units)
  Enum8,     // uint8_t shown by name
  S16,       // int16_t, integer
};

enum class EnumId : uint8_t { None = 0, LineMode, Controller, Turn };

struct ParamInfo {
  uint8_t offset;    // into Settings
  ParamType type;
  EnumId enum_id;
  int16_t min;       // in whole display units (Milli32: x1000 when applied)
  int16_t max;
};

enum class SetResult : uint8_t { Ok = 0, UnknownName, BadValue, OutOfRange, TooManyDecimals };

uint8_t param_count();
int8_t param_find(const char* name);         // -1 when unknown
void param_info(uint8_t index, ParamInfo* out);
const char* param_flash_name(uint8_t index);  // in flash
uint8_t param_width(ParamType type);          // bytes in the EEPROM record
uint8_t param_decimals(ParamType type);       // 3 (Milli32), 1 (Deci16), else 0
int32_t param_get_raw(const Settings& s, uint8_t index);
int32_t param_raw_at(const uint8_t* settings_image, uint8_t index);  // the same from a Settings image
bool param_in_range(const ParamInfo& info, int32_t raw);
bool param_set_raw(Settings& s, uint8_t index, int32_t raw);  // false (unchanged) if out of range
SetResult param_set_text(Settings& s, uint8_t index, const char* text);
void param_format(Text& out, const Settings& s, uint8_t index);        // "name=value"
void param_format_range(Text& out, uint8_t index);                     // "0..1000" / "pid|onoff"

}  // namespace lm
