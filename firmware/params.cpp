#include "params.h"

#include <stddef.h>
#include <string.h>

#include "hal/progmem.h"

namespace lm {
namespace {

#define LM_CFG(field) static_cast<uint8_t>(offsetof(Settings, config.field))
#define LM_CAL(field) static_cast<uint8_t>(offsetof(Settings, cal.field))

// Order matters: it is the EEPROM record layout (bump kRecordVersion in
// record.h when it changes).
const ParamInfo kParams[] LM_FLASH = {
    {"tick_ms", LM_CFG(tick_ms), ParamType::U16, EnumId::None, 10, 1000},
    {"ping_ms", LM_CFG(ping_period_ms), ParamType::U16, EnumId::None, 20, 1000},
    {"samples", LM_CFG(samples_per_tick), ParamType::U8, EnumId::None, 1, 5},
    {"line_mode", LM_CFG(line_mode), ParamType::Enum8, EnumId::LineMode, 0, 1},
    {"steer", LM_CFG(steer_toward), ParamType::U8, EnumId::None, 0, 1},
    {"lost", LM_CFG(lost_samples), ParamType::U8, EnumId::None, 1, 255},
    {"controller", LM_CFG(controller), ParamType::Enum8, EnumId::Controller, 0, 1},
    {"kp", LM_CFG(kp_milli), ParamType::Milli32, EnumId::None, 0, 1000},
    {"ki", LM_CFG(ki_milli), ParamType::Milli32, EnumId::None, 0, 1000},
    {"kd", LM_CFG(kd_milli), ParamType::Milli32, EnumId::None, 0, 100},
    {"i_limit", LM_CFG(integral_limit_milli), ParamType::Milli32, EnumId::None, 0, 1000},
    {"cond_int", LM_CFG(conditional_integration), ParamType::U8, EnumId::None, 0, 1},
    {"base_pwm", LM_CFG(base_pwm), ParamType::U8, EnumId::None, 0, 255},
    {"onoff_pwm", LM_CFG(onoff_pwm), ParamType::U8, EnumId::None, 0, 255},
    {"turn_slow", LM_CFG(turn_slowdown_pct), ParamType::U8, EnumId::None, 0, 100},
    {"obstacle_mm", LM_CFG(obstacle_mm), ParamType::U16, EnumId::None, 20, 4000},
    {"detect", LM_CFG(detect_samples), ParamType::U8, EnumId::None, 1, 50},
    {"confirm", LM_CFG(confirm_samples), ParamType::U8, EnumId::None, 0, 50},
    {"forgive", LM_CFG(echo_forgive), ParamType::U8, EnumId::None, 0, 5},
    {"temp_c", LM_CFG(temperature_dc), ParamType::Deci16, EnumId::None, -40, 85},
    {"stop_ms", LM_CFG(avoid_stop_ms), ParamType::U16, EnumId::None, 0, 10000},
    {"reverse_ms", LM_CFG(avoid_reverse_ms), ParamType::U16, EnumId::None, 0, 10000},
    {"turn_ms", LM_CFG(avoid_turn_ms), ParamType::U16, EnumId::None, 0, 10000},
    {"forward_ms", LM_CFG(avoid_forward_ms), ParamType::U16, EnumId::None, 0, 10000},
    {"return_ms", LM_CFG(avoid_return_ms), ParamType::U16, EnumId::None, 0, 10000},
    {"pass_ms", LM_CFG(avoid_pass_ms), ParamType::U16, EnumId::None, 0, 10000},
    {"avoid_pwm", LM_CFG(avoid_pwm), ParamType::U8, EnumId::None, 0, 255},
    {"turn_pwm", LM_CFG(avoid_turn_pwm), ParamType::U8, EnumId::None, 0, 255},
    {"recover_ms", LM_CFG(recover_ms), ParamType::U16, EnumId::None, 0, 30000},
    {"spiral0_mm", LM_CFG(recover_start_radius_mm), ParamType::U16, EnumId::None, 0, 2000},
    {"spiral_mm", LM_CFG(recover_radius_mm), ParamType::U16, EnumId::None, 0, 2000},
    {"recover_pwm", LM_CFG(recover_pwm), ParamType::U8, EnumId::None, 0, 255},
    {"recover_dir", LM_CFG(recover_turn), ParamType::Enum8, EnumId::Turn, 0, 2},
    {"track_mm", LM_CFG(wheel_track_mm), ParamType::U16, EnumId::None, 50, 500},
    {"search_pwm", LM_CFG(search_pwm), ParamType::U8, EnumId::None, 0, 255},
    {"search_dir", LM_CFG(search_turn), ParamType::Enum8, EnumId::Turn, 0, 2},
    {"search_ms", LM_CFG(search_timeout_ms), ParamType::U16, EnumId::None, 0, 30000},
    {"white_l", LM_CAL(left.white), ParamType::U16, EnumId::None, 0, 1023},
    {"black_l", LM_CAL(left.black), ParamType::U16, EnumId::None, 0, 1023},
    {"th_l", LM_CAL(left.threshold), ParamType::U16, EnumId::None, 0, 1023},
    {"white_r", LM_CAL(right.white), ParamType::U16, EnumId::None, 0, 1023},
    {"black_r", LM_CAL(right.black), ParamType::U16, EnumId::None, 0, 1023},
    {"th_r", LM_CAL(right.threshold), ParamType::U16, EnumId::None, 0, 1023},
};

#undef LM_CFG
#undef LM_CAL

constexpr uint8_t kParamCount = sizeof(kParams) / sizeof(kParams[0]);

// Enum choices, '|'-separated, index = stored value.
LM_FLASH_STRING(kLineModes, "binary|weighted");
LM_FLASH_STRING(kControllers, "pid|onoff");
LM_FLASH_STRING(kTurns, "left|right|last");

const char* enum_names(EnumId id) {
  switch (id) {
    case EnumId::LineMode: return kLineModes;
    case EnumId::Controller: return kControllers;
    case EnumId::Turn: return kTurns;
    case EnumId::None: break;
  }
  return nullptr;
}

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
  int32_t i = 0;
  for (const char* p = names;; ++p) {
    const char c = static_cast<char>(lm_flash_byte(p));
    if (c == '\0') break;
    if (c == '|') {
      if (i == index) break;
      ++i;
      continue;
    }
    if (i == index) out.put(c);
  }
}

int32_t scale_of(ParamType type) { return type == ParamType::Milli32 ? 1000 : (type == ParamType::Deci16 ? 10 : 1); }

uint8_t decimals_of(ParamType type) { return type == ParamType::Milli32 ? 3 : (type == ParamType::Deci16 ? 1 : 0); }

}  // namespace

uint8_t param_count() { return kParamCount; }

void param_info(uint8_t index, ParamInfo* out) { lm_flash_copy(out, &kParams[index], sizeof(ParamInfo)); }

int8_t param_find(const char* name) {
  for (uint8_t i = 0; i < kParamCount; ++i) {
    if (text_equal_flash(name, kParams[i].name)) return static_cast<int8_t>(i);
  }
  return -1;
}

uint8_t param_width(ParamType type) {
  switch (type) {
    case ParamType::U8:
    case ParamType::Enum8: return 1;
    case ParamType::U16:
    case ParamType::Deci16: return 2;
    case ParamType::Milli32: return 4;
  }
  return 0;
}

int32_t param_get_raw(const Settings& s, uint8_t index) {
  ParamInfo info;
  param_info(index, &info);
  const uint8_t* field = reinterpret_cast<const uint8_t*>(&s) + info.offset;
  switch (info.type) {
    case ParamType::U8:
    case ParamType::Enum8: return *field;
    case ParamType::U16: { uint16_t v; memcpy(&v, field, 2); return v; }
    case ParamType::Deci16: { int16_t v; memcpy(&v, field, 2); return v; }
    case ParamType::Milli32: { int32_t v; memcpy(&v, field, 4); return v; }
  }
  return 0;
}

bool param_in_range(const ParamInfo& info, int32_t raw) {
  const int32_t scale = scale_of(info.type);
  return raw >= static_cast<int32_t>(info.min) * scale && raw <= static_cast<int32_t>(info.max) * scale;
}

bool param_set_raw(Settings& s, uint8_t index, int32_t raw) {
  ParamInfo info;
  param_info(index, &info);
  if (!param_in_range(info, raw)) return false;
  uint8_t* field = reinterpret_cast<uint8_t*>(&s) + info.offset;
  switch (info.type) {
    case ParamType::U8:
    case ParamType::Enum8: *field = static_cast<uint8_t>(raw); break;
    case ParamType::U16: { const uint16_t v = static_cast<uint16_t>(raw); memcpy(field, &v, 2); break; }
    case ParamType::Deci16: { const int16_t v = static_cast<int16_t>(raw); memcpy(field, &v, 2); break; }
    case ParamType::Milli32: memcpy(field, &raw, 4); break;
  }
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
  } else if (!parse_fixed(text, decimals_of(info.type), &raw)) {
    return SetResult::BadValue;
  }
  return param_set_raw(s, index, raw) ? SetResult::Ok : SetResult::OutOfRange;
}

void param_format_value(Text& out, const ParamInfo& info, int32_t raw) {
  if (info.type == ParamType::Enum8) put_enum_name(out, enum_names(info.enum_id), raw);
  else out.put_fixed(raw, decimals_of(info.type));
}

void param_format(Text& out, const Settings& s, uint8_t index) {
  ParamInfo info;
  param_info(index, &info);
  out.put(info.name).put('=');
  param_format_value(out, info, param_get_raw(s, index));
}

void param_format_range(Text& out, const ParamInfo& info) {
  if (info.type == ParamType::Enum8) {
    out.put_flash(enum_names(info.enum_id));
    return;
  }
  out.put_i32(info.min).put("..").put_i32(info.max);
}

}  // namespace lm
