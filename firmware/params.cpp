#include "params.h"

#include <stddef.h>
#include <string.h>

#include "contract/params.h"
#include "hal/progmem.h"

namespace lm {
namespace {

#define LM_CFG(field) static_cast<uint8_t>(offsetof(Settings, config.field))
#define LM_CAL(field) static_cast<uint8_t>(offsetof(Settings, cal.field))
#define LM_ROB(field) static_cast<uint8_t>(offsetof(Settings, robot.field))

LM_FLASH_STRING(kNames, LM_PARAM_NAMES);

// One row per name of contract/params.h, in its order. The EEPROM record is
// the Settings image (record.h), so every byte of it has a row here.
const ParamInfo kParams[] LM_FLASH = {
    {LM_CFG(tick_ms), ParamType::U16, EnumId::None, 10, 1000},
    {LM_CFG(ping_period_ms), ParamType::U16, EnumId::None, 20, 1000},
    {LM_CFG(samples_per_tick), ParamType::U8, EnumId::None, 1, 5},
    {LM_CFG(line_mode), ParamType::Enum8, EnumId::LineMode, 0, 1},
    {LM_CFG(steer_toward), ParamType::U8, EnumId::None, 0, 1},
    {LM_CFG(lost_samples), ParamType::U8, EnumId::None, 1, 255},
    {LM_CFG(controller), ParamType::Enum8, EnumId::Controller, 0, 1},
    {LM_CFG(kp_milli), ParamType::Milli32, EnumId::None, 0, 1000},
    {LM_CFG(ki_milli), ParamType::Milli32, EnumId::None, 0, 1000},
    {LM_CFG(kd_milli), ParamType::Milli32, EnumId::None, 0, 100},
    {LM_CFG(integral_limit_milli), ParamType::Milli32, EnumId::None, 0, 1000},
    {LM_CFG(conditional_integration), ParamType::U8, EnumId::None, 0, 1},
    {LM_CFG(base_pwm), ParamType::U8, EnumId::None, 0, 255},
    {LM_CFG(onoff_pwm), ParamType::U8, EnumId::None, 0, 255},
    {LM_CFG(turn_slowdown_pct), ParamType::U8, EnumId::None, 0, 100},
    {LM_CFG(gain_ref_pwm), ParamType::U8, EnumId::None, 0, 255},
    {LM_CFG(obstacle_mm), ParamType::U16, EnumId::None, 20, 4000},
    {LM_CFG(detect_samples), ParamType::U8, EnumId::None, 1, 50},
    {LM_CFG(confirm_samples), ParamType::U8, EnumId::None, 0, 50},
    {LM_CFG(echo_forgive), ParamType::U8, EnumId::None, 0, 5},
    {LM_CFG(near_window), ParamType::U8, EnumId::None, 0, 8},
    {LM_CFG(avoid_tries), ParamType::U8, EnumId::None, 0, 20},
    {LM_CFG(temperature_dc), ParamType::Deci16, EnumId::None, -40, 85},
    {LM_CFG(avoid_stop_ms), ParamType::U16, EnumId::None, 0, 10000},
    {LM_CFG(avoid_reverse_mm), ParamType::U16, EnumId::None, 0, 2000},
    {LM_CFG(avoid_turn_deg), ParamType::U16, EnumId::None, 0, 360},
    {LM_CFG(avoid_aside_mm), ParamType::U16, EnumId::None, 0, 2000},
    {LM_CFG(avoid_return_deg), ParamType::U16, EnumId::None, 0, 360},
    {LM_CFG(avoid_pass_mm), ParamType::U16, EnumId::None, 0, 2000},
    {LM_CFG(avoid_pwm), ParamType::U8, EnumId::None, 0, 255},
    {LM_CFG(avoid_turn_pwm), ParamType::U8, EnumId::None, 0, 255},
    {LM_CFG(recover_ms), ParamType::U16, EnumId::None, 0, 30000},
    {LM_CFG(recover_start_radius_mm), ParamType::U16, EnumId::None, 0, 2000},
    {LM_CFG(recover_radius_mm), ParamType::U16, EnumId::None, 0, 2000},
    {LM_CFG(recover_pwm), ParamType::U8, EnumId::None, 0, 255},
    {LM_CFG(recover_turn), ParamType::Enum8, EnumId::Turn, 0, 2},
    {LM_CFG(search_pwm), ParamType::U8, EnumId::None, 0, 255},
    {LM_CFG(search_turn), ParamType::Enum8, EnumId::Turn, 0, 2},
    {LM_CFG(search_timeout_ms), ParamType::U16, EnumId::None, 0, 30000},
    {LM_CFG(watch), ParamType::U8, EnumId::None, 0, 1},
    {LM_CFG(avoid_align_deg), ParamType::U8, EnumId::None, 0, 180},
    {LM_ROB(spin_slow_ms), ParamType::U16, EnumId::None, 100, 30000},
    {LM_ROB(spin_fast_ms), ParamType::U16, EnumId::None, 100, 30000},
    {LM_ROB(trim_permille), ParamType::S16, EnumId::None, -500, 500},
    {LM_ROB(wheel_track_mm), ParamType::U16, EnumId::None, 50, 500},
    {LM_ROB(cal_pwm), ParamType::U8, EnumId::None, 20, 255},
    {LM_ROB(cal_fast_pwm), ParamType::U8, EnumId::None, 20, 255},
    {LM_ROB(measured), ParamType::U8, EnumId::None, 0, 1},
    {LM_CAL(left.white), ParamType::U16, EnumId::None, 0, 1023},
    {LM_CAL(left.black), ParamType::U16, EnumId::None, 0, 1023},
    {LM_CAL(right.white), ParamType::U16, EnumId::None, 0, 1023},
    {LM_CAL(right.black), ParamType::U16, EnumId::None, 0, 1023},
};

#undef LM_CFG
#undef LM_CAL
#undef LM_ROB

static_assert(sizeof(kParams) / sizeof(kParams[0]) == kParamCount, "one row per name in contract/params.h");

// Enum choices, '|'-separated, index = stored value.
LM_FLASH_STRING(kEnumNames, "binary|weighted\0pid|onoff\0left|right|last");

const char* enum_names(EnumId id) { return flash_string_at(kEnumNames, static_cast<uint8_t>(static_cast<uint8_t>(id) - 1), 3); }

// Index of `word` in a flash '|' list, or -1.
int8_t enum_lookup(const char* names, const char* word) {
  int8_t index = 0;
  const char* w = word;
  bool match = true;
  for (const char* p = names;; ++p) {
    const char c = static_cast<char>(lm_flash_byte(p));
    if (c == '|' || c == '\0') {
      if (match && *w == '\0' && w != word) return index;
      if (c == '\0') return -1;
      ++index;
      w = word;
      match = true;
    } else if (match && *w == c) {
      ++w;
    } else {
      match = false;
    }
  }
}

void put_enum_name(Text& out, const char* names, int32_t index) {
  for (const char* p = names;; ++p) {
    const char c = static_cast<char>(lm_flash_byte(p));
    if (c == '\0' || (c == '|' && index-- == 0)) break;
    if (c != '|' && index == 0) out.put(c);
  }
}

}  // namespace

uint8_t param_decimals(ParamType type) { return type == ParamType::Milli32 ? 3 : (type == ParamType::Deci16 ? 1 : 0); }

uint8_t param_count() { return kParamCount; }

void param_info(uint8_t index, ParamInfo* out) { lm_flash_copy(out, &kParams[index], sizeof(ParamInfo)); }

const char* param_flash_name(uint8_t index) { return flash_string_at(kNames, index, kParamCount); }

int8_t param_find(const char* name) {
  for (uint8_t i = 0; i < kParamCount; ++i)
    if (text_equal_flash(name, param_flash_name(i))) return static_cast<int8_t>(i);
  return -1;
}

uint8_t param_width(ParamType type) {
  return type == ParamType::Milli32 ? 4 : (type == ParamType::U16 || type == ParamType::Deci16 || type == ParamType::S16 ? 2 : 1);
}

int32_t param_get_raw(const Settings& s, uint8_t index) { return param_raw_at(reinterpret_cast<const uint8_t*>(&s), index); }

int32_t param_raw_at(const uint8_t* image, uint8_t index) {
  ParamInfo info;
  param_info(index, &info);
  const uint8_t* field = image + info.offset;
  int32_t v = 0;
  memcpy(&v, field, param_width(info.type));  // little-endian on both targets
  if (info.type == ParamType::Deci16 || info.type == ParamType::S16) v = static_cast<int16_t>(v);
  return v;
}

bool param_in_range(const ParamInfo& info, int32_t raw) {
  const int32_t scale = info.type == ParamType::Milli32 ? 1000 : (info.type == ParamType::Deci16 ? 10 : 1);
  return raw >= static_cast<int32_t>(info.min) * scale && raw <= static_cast<int32_t>(info.max) * scale;
}

bool param_set_raw(Settings& s, uint8_t index, int32_t raw) {
  ParamInfo info;
  param_info(index, &info);
  if (!param_in_range(info, raw)) return false;
  memcpy(reinterpret_cast<uint8_t*>(&s) + info.offset, &raw, param_width(info.type));
  return true;
}

SetResult param_set_text(Settings& s, uint8_t index, const char* text) {
  if (index >= kParamCount) return SetResult::UnknownName;
  ParamInfo info;
  param_info(index, &info);
  int32_t raw;
  if (info.type == ParamType::Enum8) {
    const int8_t e = enum_lookup(enum_names(info.enum_id), text);
    if (e < 0) return SetResult::BadValue;
    raw = e;
  } else {
    const Parse p = parse_fixed(text, param_decimals(info.type), &raw);
    if (p == Parse::TooManyDecimals) return SetResult::TooManyDecimals;  // its own error, not "bad value"
    if (p == Parse::TooLarge) return SetResult::OutOfRange;
    if (p != Parse::Ok) return SetResult::BadValue;
  }
  return param_set_raw(s, index, raw) ? SetResult::Ok : SetResult::OutOfRange;
}

void param_format(Text& out, const Settings& s, uint8_t index) {
  ParamInfo info;
  param_info(index, &info);
  out.put_flash(param_flash_name(index)).put('=');
  const int32_t raw = param_get_raw(s, index);
  if (info.type == ParamType::Enum8) put_enum_name(out, enum_names(info.enum_id), raw);
  else out.put_fixed(raw, param_decimals(info.type));
}

void param_format_range(Text& out, uint8_t index) {
  ParamInfo info;
  param_info(index, &info);
  if (info.type == ParamType::Enum8) {
    out.put_flash(enum_names(info.enum_id));
    return;
  }
  out.format(LM_F("%d..%d"), static_cast<uint16_t>(info.min), static_cast<uint16_t>(info.max));
}

}  // namespace lm
