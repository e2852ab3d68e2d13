#include "app.h"

#include <stddef.h>

#include "board.h"
#include "hal/progmem.h"
#include "names.h"
#include "params.h"
#include "telemetry.h"

namespace lm {
namespace {

App* g_saving = nullptr;  // the App whose record the EEPROM writer is pulling

LM_FLASH_STRING(kBusySaving, "busy: saving");
LM_FLASH_STRING(kBusyCal, "busy: calibrating");
LM_FLASH_STRING(kUnknownParam, "unknown param '");
LM_FLASH_STRING(kTryParams, "' (try params)");

// Commands and words, matched by name.
LM_FLASH_STRING(wOn, "on");
LM_FLASH_STRING(wOff, "off");
LM_FLASH_STRING(wWhite, "white");
LM_FLASH_STRING(wBlack, "black");
LM_FLASH_STRING(wTuned, "tuned");
LM_FLASH_STRING(wPaper, "paper");

// Splits the line in place into space-separated words; returns their count
// (4 means "more than 3").
uint8_t split(char* line, char* words[3]) {
  uint8_t n = 0;
  char* p = line;
  while (*p) {
    while (*p == ' ') *p++ = '\0';
    if (!*p) break;
    if (n == 3) return 4;
    words[n++] = p;
    while (*p && *p != ' ') ++p;
  }
  return n;
}

void put_reset_flags(Text& t, uint8_t flags) {
  if (flags & kResetPowerOn) t.put_flash(LM_F("PORF "));
  if (flags & kResetExternal) t.put_flash(LM_F("EXTRF "));
  if (flags & kResetBrownOut) t.put_flash(LM_F("BORF "));
  if (flags & kResetWatchdog) t.put_flash(LM_F("WDRF "));
  if (flags == 0) t.put('-');
}

void put_sensor_cal(Text& t, const SensorCal& c) {
  t.put_u32(c.white).put('/').put_u32(c.black).put('/').put_u32(c.threshold);
}

// "OK " / "ERR " then flash text.
void reply(bool ok, const char* flash_text) {
  char buf[App::kReplyMax];
  Text t(buf, sizeof buf);
  t.put_flash(ok ? LM_F("OK ") : LM_F("ERR ")).put_flash(flash_text).end_line();
  board::serial_write_wait(t.c_str(), t.size());
}

void note(const char* flash_text) {
  char buf[App::kReplyMax];
  Text t(buf, sizeof buf);
  t.put_flash(flash_text).end_line();
  board::serial_write_wait(t.c_str(), t.size());
}

// Writes the line, waiting for the UART if need be; one that overflowed its
// buffer goes out truncated, never not at all.
void send(Text& t) {
  t.end_line();
  board::serial_write_wait(t.c_str(), t.size());
}

const char* cal_source_name(uint8_t source) {
  switch (source) {
    case 0: return LM_F("default");
    case 1: return LM_F("eeprom");
    case 2: return LM_F("measured");
  }
  return LM_F("manual");
}

}  // namespace

// ---------------------------------------------------------------- boot

// "; other copy bad-crc": a settings copy that is neither valid nor erased,
// which is what a reset during `save` leaves (the copy before it was loaded).
void App::put_other_copy(Text& t) const {
  if (last_load_ != LoadResult::Ok || slot_.other == LoadResult::Ok || slot_.other == LoadResult::Empty) return;
  t.put_flash(LM_F("; other copy ")).put_flash(load_result_flash_name(slot_.other));
}

void App::boot(uint8_t reset_flags) {
  settings_ = default_settings();
  last_load_ = record_load(&board::eeprom_read, &settings_, &slot_);
  cal_source_ = last_load_ == LoadResult::Ok ? CalSource::Eeprom : CalSource::Default;
  apply_settings();

  char buf[kReplyMax];
  Text t(buf, sizeof buf);
  t.put_flash(LM_F("# LineMaster 0.1.0 reset="));
  put_reset_flags(t, reset_flags);
  send(t);
  Text e(buf, sizeof buf);
  e.put_flash(LM_F("# eeprom: ")).put_flash(load_result_flash_name(last_load_));
  e.put_flash(last_load_ == LoadResult::Ok ? LM_F(", settings loaded") : LM_F(", using built-in defaults"));
  put_other_copy(e);
  send(e);
}

void App::apply_settings() {
  pilot_.configure(settings_.config, settings_.cal);
  board::apply_periods(settings_.config.tick_ms, settings_.config.ping_period_ms);
}

// ---------------------------------------------------------------- input

void App::on_byte(uint8_t c) {
  if (accepts_input()) line_kind_ = reader_.feed(c);
}

void App::poll() {
  if (saving_ && !board::eeprom_busy()) {
    saving_ = false;
    g_saving = nullptr;
    char buf[kReplyMax];
    Text t(buf, sizeof buf);
    slot_.copy = saving_copy_;
    slot_.generation = record_next_generation(slot_);
    slot_.other = LoadResult::Ok;
    t.put_flash(LM_F("OK saved ")).put_u32(record_size()).put_flash(LM_F(" B crc=")).put_hex16(encoder_.crc());
    send(t);
  }
  // A listing in progress goes out whole first: a reply between its lines
  // would break a log's parameter block (a command waits <= ~0.1 s).
  if (line_kind_ != LineReader::Result::None && job_ == Job::None && board::serial_room() >= kRunRoom) {
    run_line();
    line_kind_ = LineReader::Result::None;
  }
  while (job_ != Job::None && board::serial_room() >= 48) {
    char buf[48];
    Text t(buf, sizeof buf);
    if (job_index_ < param_count()) {
      t.put_flash(LM_F("# "));
      param_format(t, settings_, job_index_);
      if (job_ == Job::Params) {
        ParamInfo info;
        param_info(job_index_, &info);
        t.put_flash(LM_F(" ["));
        param_format_range(t, info);
        t.put(']');
      }
      ++job_index_;
      send(t);
      continue;
    }
    if (job_ == Job::StreamDump) {
      char header[96];
      Text h(header, sizeof header);
      telemetry_header(h);
      // Not retried if the UART stops draining: a repeated half header would garble the log.
      board::serial_write_wait(h.c_str(), h.size());
      streaming_ = true;
    }
    job_ = Job::None;
  }
}

// Every command as its usage line; the first word is its name, the numbers
// of arguments it takes are in kArgs. help lists the names.
enum Cmd : uint8_t { kCmdHelp, kCmdStatus, kCmdParams, kCmdGet, kCmdSet, kCmdCal, kCmdSave, kCmdLoad, kCmdDefaults,
                     kCmdGo, kCmdStop, kCmdStream, kCmdReset, kCmdTest, kCmdCount };
LM_FLASH_STRING(kUsages,
                "help\0status\0params\0get NAME\0set NAME VALUE\0cal [white|black|reset]\0save\0load\0"
                "defaults [tuned|paper]\0go\0stop\0stream on|off\0reset\0test hang\0");
static const uint8_t kArgs[kCmdCount] LM_FLASH = {0x00, 0x00, 0x00, 0x11, 0x22, 0x01, 0x00, 0x00,
                                                  0x01, 0x00, 0x00, 0x11, 0x00, 0x11};  // min << 4 | max

// The usage line of command i (a flash pointer).
static const char* usage_of(uint8_t i) {
  const char* p = kUsages;
  while (i--) {
    while (lm_flash_byte(p)) ++p;
    ++p;
  }
  return p;
}

// "ERR usage: <usage line of command c>".
static void usage(uint8_t c) {
  char buf[App::kReplyMax];
  Text t(buf, sizeof buf);
  t.put_flash(LM_F("ERR usage: ")).put_flash(usage_of(c));
  send(t);
}

// Index of the command whose name is word, or kCmdCount.
static uint8_t find_command(const char* word) {
  for (uint8_t i = 0; i < kCmdCount; ++i) {
    const char* u = usage_of(i);
    const char* w = word;
    while (*w && static_cast<char>(lm_flash_byte(u)) == *w) {
      ++u;
      ++w;
    }
    const char end = static_cast<char>(lm_flash_byte(u));
    if (*w == '\0' && (end == '\0' || end == ' ')) return i;
  }
  return kCmdCount;
}

void App::run_line() {
  char buf[kReplyMax];
  Text t(buf, sizeof buf);
  if (line_kind_ == LineReader::Result::TooLong) return reply(false, LM_F("line too long (max 32 characters)"));
  if (line_kind_ == LineReader::Result::BadByte) {
    t.put_flash(LM_F("ERR bad byte 0x")).put_hex8(reader_.bad_byte()).put_flash(LM_F(" in line; ignored"));
    return send(t);
  }
  char* words[3] = {nullptr, nullptr, nullptr};
  const uint8_t n = split(reader_.line_buffer(), words);
  if (n == 0) return;
  const uint8_t c = find_command(words[0]);
  if (c == kCmdCount) {
    t.put_flash(LM_F("ERR unknown command '")).put(words[0]).put_flash(LM_F("' (try help)"));
    return send(t);
  }
  const uint8_t args = static_cast<uint8_t>(n - 1);
  const uint8_t range = lm_flash_byte(&kArgs[c]);
  if (args < (range >> 4) || args > (range & 0x0F)) return usage(c);
  const char* a1 = words[1];
  const char* a2 = words[2];
  switch (c) {
    case kCmdHelp:
      t.put_flash(LM_F("OK"));
      for (uint8_t i = 0; i < kCmdCount; ++i) {
        t.put(' ');
        for (const char* u = usage_of(i); lm_flash_byte(u) > ' '; ++u) t.put(static_cast<char>(lm_flash_byte(u)));
      }
      return send(t);
    case kCmdStatus: return cmd_status();
    case kCmdParams:
      t.put_flash(LM_F("OK params ")).put_u32(param_count());
      send(t);
      job_ = Job::Params;
      job_index_ = 0;
      return;
    case kCmdGet: return cmd_get(a1);
    case kCmdSet: return cmd_set(a1, a2);
    case kCmdCal: return cmd_cal(a1);
    case kCmdSave: return cmd_save();
    case kCmdLoad: return cmd_load();
    case kCmdDefaults: return cmd_defaults(a1);
    case kCmdGo:
      if (cal_phase_ != CalPhase::Idle) return reply(false, kBusyCal);
      pilot_.start();
      return reply(true, LM_F("go"));
    case kCmdStop:
      stop_now();
      return reply(true, LM_F("stop"));
    case kCmdStream: return cmd_stream(a1);
    case kCmdReset:
      reset_requested_ = true;
      return reply(true, LM_F("reset"));
    case kCmdTest:
      if (!text_equal_flash(a1, LM_F("hang"))) break;
      hang_requested_ = true;
      return reply(true, LM_F("hang: the watchdog resets in 250 ms"));
  }
  usage(c);
}

bool App::busy_reply() {
  if (saving_) {
    reply(false, kBusySaving);
    return true;
  }
  if (cal_phase_ != CalPhase::Idle) {
    reply(false, kBusyCal);
    return true;
  }
  return false;
}

// ---------------------------------------------------------------- commands

void App::cmd_status() {
  char buf[kReplyMax + 32];  // the longest reply: every field at its widest
  Text t(buf, sizeof buf);
  t.put_flash(LM_F("OK state=")).put_flash(state_flash_name(pilot_.fsm().state(), pilot_.running()));
  t.put_flash(LM_F(" ee=")).put_flash(load_result_flash_name(last_load_));
  t.put_flash(LM_F(" cal=")).put_flash(cal_source_name(static_cast<uint8_t>(cal_source_)));
  if (saving_) t.put_flash(LM_F(" saving"));
  if (streaming_) t.put_flash(LM_F(" streaming"));
  t.put_flash(LM_F(" drops=")).put_u32(drops_);
  board::append_status(t);
  send(t);
}

void App::cmd_get(const char* name) {
  const int8_t i = param_find(name);
  char buf[kReplyMax];
  Text t(buf, sizeof buf);
  if (i < 0) {
    t.put_flash(LM_F("ERR ")).put_flash(kUnknownParam).put(name).put_flash(kTryParams);
  } else {
    t.put_flash(LM_F("OK "));
    param_format(t, settings_, static_cast<uint8_t>(i));
  }
  send(t);
}

void App::cmd_set(const char* name, const char* value) {
  const int8_t i = param_find(name);
  char buf[kReplyMax];
  Text t(buf, sizeof buf);
  if (i < 0) {
    t.put_flash(LM_F("ERR ")).put_flash(kUnknownParam).put(name).put_flash(kTryParams);
    return send(t);
  }
  if (busy_reply()) return;
  const uint8_t index = static_cast<uint8_t>(i);
  ParamInfo info;
  param_info(index, &info);
  switch (param_set_text(settings_, index, value)) {
    case SetResult::Ok:
      if (info.offset >= offsetof(Settings, cal)) cal_source_ = CalSource::Manual;
      apply_settings();
      t.put_flash(LM_F("OK "));
      param_format(t, settings_, index);
      break;
    case SetResult::BadValue:
      t.put_flash(LM_F("ERR bad value '")).put(value).put_flash(LM_F("' for ")).put(name).put_flash(LM_F(": expected "));
      param_format_range(t, info);
      break;
    case SetResult::OutOfRange:
    case SetResult::UnknownName:
      t.put_flash(LM_F("ERR out of range: ")).put(name).put(' ');
      param_format_range(t, info);
      break;
  }
  send(t);
}

void App::cmd_cal(const char* arg) {
  char buf[kReplyMax];
  Text t(buf, sizeof buf);
  if (!arg) {
    t.put_flash(LM_F("OK cal l="));
    put_sensor_cal(t, settings_.cal.left);
    t.put_flash(LM_F(" r="));
    put_sensor_cal(t, settings_.cal.right);
    t.put_flash(LM_F(" src=")).put_flash(cal_source_name(static_cast<uint8_t>(cal_source_)));
    return send(t);
  }
  if (busy_reply()) return;
  if (pilot_.running()) return reply(false, LM_F("busy: running, 'stop' first"));
  if (text_equal_flash(arg, wWhite)) return begin_cal(CalPhase::White);  // the reply comes when the samples are in
  if (text_equal_flash(arg, wBlack)) {
    if (calibrator_.white_count() < CalLimits{}.samples) return reply(false, LM_F("cal: run 'cal white' first"));
    return begin_cal(CalPhase::Black);  // a repeat after a failure measures afresh
  }
  if (text_equal_flash(arg, LM_F("reset"))) {
    settings_.cal = default_calibration();
    cal_source_ = CalSource::Default;
    apply_settings();
    return reply(true, LM_F("cal reset to built-in levels"));
  }
  usage(kCmdCal);
}

void App::finish_cal_white() {
  cal_phase_ = CalPhase::Idle;
  char buf[kReplyMax];
  Text t(buf, sizeof buf);
  t.put_flash(LM_F("OK cal white l=")).put_u32(calibrator_.white(0).mean());
  t.put_flash(LM_F(" sd=")).put_fixed(calibrator_.white(0).sigma_x10(), 1);
  t.put_flash(LM_F(" r=")).put_u32(calibrator_.white(1).mean());
  t.put_flash(LM_F(" sd=")).put_fixed(calibrator_.white(1).sigma_x10(), 1);
  send(t);
}

void App::finish_cal_black() {
  const bool then_save = cal_phase_ == CalPhase::BlackThenSave;
  cal_phase_ = CalPhase::Idle;
  const CalLimits limits;
  Calibration result = settings_.cal;
  const CalCheck check = calibrator_.verify(limits, &result);
  show_cal_result(check.status == CalStatus::Ok);
  char buf[kReplyMax];
  Text t(buf, sizeof buf);
  if (check.status == CalStatus::Ok) {
    settings_.cal = result;
    cal_source_ = CalSource::Measured;
    apply_settings();
    t.put_flash(LM_F("OK cal verified l="));
    put_sensor_cal(t, result.left);
    t.put_flash(LM_F(" r="));
    put_sensor_cal(t, result.right);
    t.put_flash(then_save ? LM_F(" (saving)") : LM_F(" (save to keep)"));
    send(t);
    if (then_save) cmd_save();
    return;
  }
  const uint8_t s = check.sensor;
  const bool white = check.surface == Surface::White;
  const SurfaceAccumulator& surface = white ? calibrator_.white(s) : calibrator_.black(s);
  t.put_flash(LM_F("ERR cal ")).put_flash(cal_status_flash_name(check.status));
  t.put_flash(s == 0 ? LM_F(" left") : LM_F(" right"));
  if (check.status == CalStatus::Noisy) {
    t.put_flash(white ? LM_F(" white sd=") : LM_F(" black sd=")).put_fixed(surface.sigma_x10(), 1);
    t.put_flash(LM_F(" (need < ")).put_u32(limits.max_sigma_lsb).put(')');
  } else {
    t.put_flash(LM_F(" white=")).put_u32(calibrator_.white(s).mean());
    t.put_flash(LM_F(" black=")).put_u32(calibrator_.black(s).mean());
    if (check.status == CalStatus::Inverted) t.put_flash(LM_F(" (black must read higher)"));
    else t.put_flash(LM_F(" (need black-white >= ")).put_u32(limits.min_contrast_lsb).put(')');
  }
  t.put_flash(LM_F("; unchanged"));
  send(t);
}

void App::cmd_save() {
  if (busy_reply()) return;
  saving_copy_ = record_next_copy(slot_);
  encoder_.begin(&settings_, record_next_generation(slot_));
  g_saving = this;
  if (!board::eeprom_write(record_address(saving_copy_), encoder_.size(), &App::next_record_byte)) {
    g_saving = nullptr;
    return reply(false, kBusySaving);
  }
  saving_ = true;  // "OK saved" follows from poll() once the last byte is written
}

uint8_t App::next_record_byte(uint16_t /*index*/) { return g_saving ? g_saving->encoder_.next() : 0xFF; }

void App::cmd_load() {
  if (busy_reply()) return;
  RecordSlot where;
  const LoadResult r = record_load(&board::eeprom_read, &settings_, &where);
  char buf[kReplyMax];
  Text t(buf, sizeof buf);
  if (r == LoadResult::Ok) {
    last_load_ = r;
    slot_ = where;
    cal_source_ = CalSource::Eeprom;
    apply_settings();
    t.put_flash(LM_F("OK loaded"));
    put_other_copy(t);
  } else {
    t.put_flash(LM_F("ERR eeprom ")).put_flash(load_result_flash_name(r)).put_flash(LM_F("; settings unchanged"));
  }
  send(t);
}

void App::cmd_defaults(const char* arg) {
  if (busy_reply()) return;
  const bool paper = arg && text_equal_flash(arg, wPaper);
  if (arg && !paper && !text_equal_flash(arg, wTuned)) return usage(kCmdDefaults);
  settings_.config = paper ? paper_config() : tuned_config();
  apply_settings();
  reply(true, paper ? LM_F("defaults paper (calibration kept; save to keep)")
                    : LM_F("defaults tuned (calibration kept; save to keep)"));
}

void App::cmd_stream(const char* arg) {
  if (text_equal_flash(arg, wOn)) {
    reply(true, LM_F("stream on"));
    job_ = Job::StreamDump;  // parameters as '# name=value', then the CSV header
    job_index_ = 0;
    return;
  }
  if (text_equal_flash(arg, wOff)) {
    streaming_ = false;
    return reply(true, LM_F("stream off"));
  }
  usage(kCmdStream);
}

// ---------------------------------------------------------------- button

void App::stop_now() {
  pilot_.stop();
  const MotorCommand coast = kCoast;  // a copy on the stack: kCoast's address would put it in .data (RAM)
  board::motors_write(coast);         // now, not at the next tick
}

void App::begin_cal(CalPhase phase) {
  if (phase == CalPhase::White) calibrator_.reset();
  else calibrator_.reset_black();
  cal_phase_ = phase;
  led_ = 0;  // an earlier result no longer shows
}

void App::button(bool down) {
  if (!down) {
    const uint8_t held = button_ticks_;
    button_ticks_ = 0;
    if (held >= kButtonPressTicks && held != kButtonUsed) button_released(held);
    return;
  }
  if (button_ticks_ == kButtonUsed) return;  // this press has stopped the robot
  if (button_ticks_ < kButtonUsed - 1) ++button_ticks_;
  // Running (also when `go` came while the button was already down): a press
  // stops at once, not on release.
  if (button_ticks_ >= kButtonPressTicks && pilot_.running()) {
    stop_now();
    button_ticks_ = kButtonUsed;
    note(LM_F("# button: stop"));
  }
}

void App::button_released(uint8_t held_ticks) {
  const uint16_t tick = settings_.config.tick_ms;
  uint16_t long_ticks = static_cast<uint16_t>((1000 + tick - 1) / tick);  // 1 s
  if (long_ticks <= kButtonPressTicks) long_ticks = kButtonPressTicks + 1;
  if (saving_ || cal_phase_ != CalPhase::Idle) return note(LM_F("# button: busy, ignored"));
  if (held_ticks >= long_ticks) {
    pilot_.start();
    return note(LM_F("# button: go"));
  }
  const uint8_t need = CalLimits{}.samples;
  if (calibrator_.white_count() >= need && calibrator_.black_count() < need) {
    begin_cal(CalPhase::BlackThenSave);
    return note(LM_F("# button: cal black"));
  }
  begin_cal(CalPhase::White);
  note(LM_F("# button: cal white"));
}

// 2 s of ticks, at least 4 so a blink can be told from a steady light (4 s
// at tick_ms 1000), at most 127 (1.27 s at tick_ms 10).
void App::show_cal_result(bool verified) {
  uint16_t ticks = static_cast<uint16_t>(2000 / settings_.config.tick_ms);
  if (ticks > kLedTicks) ticks = kLedTicks;
  if (ticks < 4) ticks = 4;
  led_ = static_cast<uint8_t>(ticks | (verified ? 0 : kLedBlink));
}

bool App::led_on() const {
  if (cal_phase_ != CalPhase::Idle) return true;
  const uint8_t left = led_ & kLedTicks;
  if (left == 0 || (led_ & kLedBlink) == 0) return left != 0;
  // Refused: on and off for 250 ms each (one tick each when ticks are longer),
  // counted on the countdown itself since the LED changes only once per tick.
  uint16_t half = static_cast<uint16_t>(250 / settings_.config.tick_ms);
  if (half == 0) half = 1;
  return ((left / half) & 1) != 0;
}

// ---------------------------------------------------------------- tick

MotorCommand App::tick(uint32_t now_ms, const uint16_t* left, const uint16_t* right, uint8_t n,
                       const EchoSample* echoes, uint8_t n_echoes) {
  if (led_ & kLedTicks) --led_;  // keeps kLedBlink
  if (cal_phase_ != CalPhase::Idle) {
    const bool white = cal_phase_ == CalPhase::White;
    for (uint8_t i = 0; i < n; ++i) {
      if (white) calibrator_.add_white(left[i], right[i]);
      else calibrator_.add_black(left[i], right[i]);
    }
    const uint8_t need = CalLimits{}.samples;
    if (white && calibrator_.white_count() >= need) finish_cal_white();
    else if (!white && calibrator_.black_count() >= need) finish_cal_black();
  }

  const PilotOutputs out = pilot_.tick(PilotInputs{left, right, n, echoes, n_echoes});
  board::motors_write(out.command);  // first: a reply or row below may wait for the UART
  if (out.gave_up) note(LM_F("# lost: line not found within search_ms, stopped"));
  if (streaming_) {
    char buf[112];
    Text t(buf, sizeof buf);
    telemetry_row(t, now_ms, n ? left[n - 1] : 0, n ? right[n - 1] : 0, out, echoes, n_echoes, pilot_.speed_cm_s());
    // A row that can never fit the ring (several 5-digit echoes in one tick)
    // is written in pieces, ending this tick ~10 ms later (the motors are
    // already written), rather than never.
    const bool sent = t.size() > board::kSerialWriteMax ? board::serial_write_wait(t.c_str(), t.size())
                                                        : board::serial_write(t.c_str(), t.size());
    if (t.overflowed() || !sent) ++drops_;
  }
  return out.command;
}

}  // namespace lm
