#include "commands.h"

#include <stddef.h>

#include "app.h"
#include "contract/params.h"
#include "board.h"
#include "hal/progmem.h"
#include "names.h"
#include "params.h"

namespace lm {
namespace {

using Handler = void (*)(App&, const char*, const char*);

struct Command {
  const char* usage;  // flash: "set NAME VALUE"; the first word is the name
  uint8_t words;      // words after the name: min << 4 | max
  Handler run;
};

LM_FLASH_STRING(uHelp, "help [COMMAND|params]");
LM_FLASH_STRING(uStatus, "status");
LM_FLASH_STRING(uParams, "params");
LM_FLASH_STRING(uGet, "get NAME");
LM_FLASH_STRING(uSet, "set NAME VALUE");
LM_FLASH_STRING(uCal, "cal [auto|white|black|reset]");
LM_FLASH_STRING(uSave, "save");
LM_FLASH_STRING(uLoad, "load");
LM_FLASH_STRING(uDefaults, "defaults [tuned|paper]");
LM_FLASH_STRING(uGo, "go");
LM_FLASH_STRING(uStop, "stop");
LM_FLASH_STRING(uStream, "stream on|plot|off");
LM_FLASH_STRING(uTune, "tune");
LM_FLASH_STRING(uReset, "reset");
LM_FLASH_STRING(uTest, "test motors|sensors|hang");

const Command kCommands[] LM_FLASH = {
    {uHelp, 0x01, &Commands::help},         {uStatus, 0x00, &Commands::status},
    {uParams, 0x00, &Commands::params},     {uGet, 0x11, &Commands::get},
    {uSet, 0x22, &Commands::set},           {uCal, 0x01, &Commands::cal},
    {uSave, 0x00, &Commands::save},         {uLoad, 0x00, &Commands::load},
    {uDefaults, 0x01, &Commands::defaults}, {uGo, 0x00, &Commands::go},
    {uStop, 0x00, &Commands::stop},         {uStream, 0x11, &Commands::stream},
    {uTune, 0x00, &Commands::tune},         {uReset, 0x00, &Commands::reset},
    {uTest, 0x11, &Commands::test},
};
constexpr uint8_t kCommandCount = sizeof(kCommands) / sizeof(kCommands[0]);

// The command currently running, for usage().
const Command* g_running = nullptr;

const char* usage_of(const Command* c) { return reinterpret_cast<const char*>(lm_flash_word(&c->usage)); }

// "ERR usage: <usage line of the command running>".
void usage() { say(LM_F("ERR usage: %s"), reinterpret_cast<Arg>(usage_of(g_running))); }

// True when the flash usage line starts with word and then a space or its end.
bool names(const char* usage, const char* word) {
  while (*word && static_cast<char>(lm_flash_byte(usage)) == *word) {
    ++usage;
    ++word;
  }
  const char end = static_cast<char>(lm_flash_byte(usage));
  return *word == '\0' && (end == '\0' || end == ' ');
}

const Command* find(const char* word) {
  for (const Command* c = kCommands; c < kCommands + kCommandCount; ++c)
    if (names(usage_of(c), word)) return c;
  return nullptr;
}

bool is(const char* word, const char* flash_word) { return word && text_equal_flash(word, flash_word); }

}  // namespace

void Commands::run(App& app, uint8_t n, char* words[3]) {
  const Command* c = find(words[0]);
  if (!c) return say(LM_F("ERR unknown command '%r' (try help)"), reinterpret_cast<Arg>(words[0]));
  g_running = c;
  const uint8_t args = static_cast<uint8_t>(n - 1), range = lm_flash_byte(&c->words);
  if (args < (range >> 4) || args > (range & 0x0F)) return usage();
  const Handler h = reinterpret_cast<Handler>(lm_flash_word(&c->run));
  h(app, n > 1 ? words[1] : nullptr, n > 2 ? words[2] : nullptr);
}

bool Commands::busy(const App& app) {
  const Pilot::Mode m = app.pilot_.mode();
  if (app.store_.saving()) say(LM_F("ERR busy: saving"));
  else if (app.cal_.active() || m == Pilot::Mode::AutoCal) say(LM_F("ERR busy: calibrating"));
  else if (m == Pilot::Mode::Tune) say(LM_F("ERR busy: tuning"));
  else if (app.test_ != App::Test::None) say(LM_F("ERR busy: testing"));
  else return false;
  return true;
}

const char* Commands::cal_source_name(const App& app) {
  return flash_string_at(LM_F("default\0eeprom\0measured\0manual"), static_cast<uint8_t>(app.cal_source_), 4);
}

void Commands::help(App& app, const char* word, const char*) {
  if (is(word, LM_F("params"))) return params(app, nullptr, nullptr);
  if (word) {
    const Command* c = find(word);
    if (!c) return say(LM_F("ERR no command '%r' (try help)"), reinterpret_cast<Arg>(word));
    return say(LM_F("OK usage: %s"), reinterpret_cast<Arg>(usage_of(c)));
  }
  char buf[kLineMax];
  Text t(buf, sizeof buf);
  t.put_flash(LM_F("OK"));
  for (const Command* c = kCommands; c < kCommands + kCommandCount; ++c) {
    t.put(' ');
    for (const char* u = usage_of(c); lm_flash_byte(u) > ' '; ++u) t.put(static_cast<char>(lm_flash_byte(u)));
  }
  send(t);
}

void Commands::status(App& app, const char*, const char*) {
  char buf[kLineMax + 32];  // the longest reply: every field at its widest
  Text t(buf, sizeof buf);
  t.format(LM_F("OK state=%s ee=%s cal=%s"), reinterpret_cast<Arg>(run_state_flash_name(app.pilot_.shown())),
           reinterpret_cast<Arg>(load_result_flash_name(app.store_.last_load())),
           reinterpret_cast<Arg>(cal_source_name(app)), 0);
  if (app.store_.saving()) t.put_flash(LM_F(" saving"));
  if (app.stream_ != App::Stream::Off) t.put_flash(LM_F(" streaming"));
  t.format(LM_F(" drops=%u"), app.drops_);
  board::append_status(t);
  send(t);
}

void Commands::params(App& app, const char*, const char*) {
  say(LM_F("OK params %u"), param_count());
  app.console_.start(Console::Listing::Params);
}

// The parameter named, or -1 after replying that there is none.
static int8_t find_param(const char* name) {
  const int8_t i = param_find(name);
  if (i < 0) say(LM_F("ERR unknown param '%r' (try params)"), reinterpret_cast<Arg>(name));
  return i;
}

void Commands::get(App& app, const char* name, const char*) {
  const int8_t i = find_param(name);
  if (i < 0) return;
  char buf[kLineMax];
  Text t(buf, sizeof buf);
  t.put_flash(LM_F("OK "));
  param_format(t, app.settings_, static_cast<uint8_t>(i));
  send(t);
}

void Commands::set(App& app, const char* name, const char* value) {
  const int8_t i = find_param(name);
  if (i < 0 || busy(app)) return;
  const uint8_t index = static_cast<uint8_t>(i);
  char buf[kLineMax];
  Text t(buf, sizeof buf);
  const SetResult r = param_set_text(app.settings_, index, value);
  ParamInfo info;
  param_info(index, &info);
  if (r == SetResult::Ok) {
    if (info.offset >= offsetof(Settings, cal) && info.offset < offsetof(Settings, robot)) app.cal_source_ = App::CalSource::Manual;
    app.apply_settings();
    t.put_flash(LM_F("OK "));
    param_format(t, app.settings_, index);
  } else if (r == SetResult::OutOfRange) {
    t.format(LM_F("ERR out of range: %r "), reinterpret_cast<Arg>(name));
    param_format_range(t, index);
  } else if (r == SetResult::TooManyDecimals) {
    t.format(LM_F("ERR too many decimals in '%r' for %r (at most %u)"), reinterpret_cast<Arg>(value),
             reinterpret_cast<Arg>(name), param_decimals(info.type), 0);
  } else {
    t.format(LM_F("ERR bad value '%r' for %r: expected "), reinterpret_cast<Arg>(value), reinterpret_cast<Arg>(name));
    param_format_range(t, index);
  }
  send(t);
}

void Commands::cal(App& app, const char* word, const char*) {
  if (!word) {
    char buf[kLineMax];
    Text t(buf, sizeof buf);
    t.put_flash(LM_F("OK cal"));
    put_calibration(t, app.settings_.cal);
    t.format(LM_F(" src=%s"), reinterpret_cast<Arg>(cal_source_name(app)));
    return send(t);
  }
  if (busy(app)) return;
  if (app.pilot_.running()) return say(LM_F("ERR busy: running, 'stop' first"));
  if (is(word, LM_F("auto"))) {  // replies when it is done (say_stopped)
    app.save_after_cal_ = false;
    return app.pilot_.start_auto_cal(app.cal_.calibrator(), &app.settings_.cal, &app.settings_.robot);
  }
  if (is(word, LM_F("white"))) return app.cal_.begin(CalSession::Phase::White, false);  // replies when the samples are in
  if (is(word, LM_F("black"))) {
    if (!app.cal_.white_done()) return say(LM_F("ERR cal: run 'cal white' first"));
    return app.cal_.begin(CalSession::Phase::Black, false);  // a repeat after a failure measures afresh
  }
  if (!is(word, LM_F("reset"))) return usage();
  load_default_calibration(&app.settings_.cal);
  app.cal_source_ = App::CalSource::Default;
  app.apply_settings();
  say(LM_F("OK cal reset to built-in levels"));
}

void Commands::save(App& app, const char*, const char*) {
  if (!busy(app)) app.begin_save();
}

void Commands::load(App& app, const char*, const char*) {
  if (busy(app)) return;
  const LoadResult r = app.store_.load(&app.settings_, false);
  if (r != LoadResult::Ok)
    return say(LM_F("ERR eeprom %s; settings unchanged"), reinterpret_cast<Arg>(load_result_flash_name(r)));
  app.cal_source_ = App::CalSource::Eeprom;
  app.apply_settings();
  char buf[kLineMax];
  Text t(buf, sizeof buf);
  t.put_flash(LM_F("OK loaded"));
  app.store_.put_other_copy(t);
  send(t);
}

void Commands::defaults(App& app, const char* word, const char*) {
  if (busy(app)) return;
  const bool paper = is(word, LM_F("paper"));
  if (word && !paper && !is(word, LM_F("tuned"))) return usage();
  load_preset(&app.settings_.config, paper);
  app.apply_settings();
  say(LM_F("OK defaults %s (calibration and robot kept; save to keep)"),
      reinterpret_cast<Arg>(paper ? LM_F("paper") : LM_F("tuned")));
}

void Commands::go(App& app, const char*, const char*) {
  if (busy(app)) return;
  app.pilot_.start(Pilot::Mode::Follow);
  say(LM_F("OK go"));
}

void Commands::stop(App& app, const char*, const char*) {
  app.stop_now();
  say(LM_F("OK stop"));
}

void Commands::stream(App& app, const char* word, const char*) {
  const bool plot = is(word, LM_F("plot"));
  if (plot || is(word, LM_F("on"))) {
    say(plot ? LM_F("OK stream plot") : LM_F("OK stream on"));
    if (plot) app.stream_ = App::Stream::Plot;  // numbers only, from the next tick
    else app.console_.start(Console::Listing::StreamDump);  // parameters as '# name=value', then the header
    return;
  }
  if (!is(word, LM_F("off"))) return usage();
  app.stream_ = App::Stream::Off;
  say(LM_F("OK stream off"));
}

void Commands::tune(App& app, const char*, const char*) {
  if (busy(app)) return;
  if (app.pilot_.running()) return say(LM_F("ERR busy: running, 'stop' first"));
  app.pilot_.start(Pilot::Mode::Tune);  // replies when it is done (say_stopped)
}

void Commands::reset(App& app, const char*, const char*) {
  app.reset_requested_ = true;
  say(LM_F("OK reset"));
}

void Commands::test(App& app, const char* word, const char*) {
  if (is(word, LM_F("hang"))) {
    app.hang_requested_ = true;
    return say(LM_F("OK hang: the watchdog stops the motors in 250 ms and resets"));
  }
  const bool motors = is(word, LM_F("motors"));
  if (!motors && !is(word, LM_F("sensors"))) return usage();
  if (busy(app)) return;
  if (app.pilot_.running()) return say(LM_F("ERR busy: running, 'stop' first"));
  app.test_ = motors ? App::Test::Motors : App::Test::Sensors;
  app.test_ticks_ = 0;
  say(motors ? LM_F("OK test motors: each wheel forward, then reverse, 0.6 s each")
             : LM_F("OK test sensors: 3 s of readings, 4 a second"));
}

void Commands::say_test(App& app) {
  if (app.test_ == App::Test::Sensors) {
    const Range r = app.pilot_.last_range();
    char buf[kLineMax];
    Text t(buf, sizeof buf);
    t.format(LM_F("# test: ir l=%u r=%u sonar="), board::adc_latest(0), board::adc_latest(1));
    if (r.status == RangeStatus::Ok) t.format(LM_F("%u mm"), r.distance_mm);
    else t.put_flash(flash_string_at(LM_F("none\0\0<20 mm\0>4000 mm\0fault"), static_cast<uint8_t>(r.status), 5));
    return send(t);
  }
  if (app.test_ == App::Test::None) return say(LM_F("# test: done"));
  const uint16_t step = ms_to_ticks(600, app.settings_.config.tick_ms);
  const uint8_t phase = static_cast<uint8_t>(step ? (app.test_ticks_ - 1) / step : 0);
  say(flash_string_at(LM_F("# test: left forward\0# test: left reverse\0# test: right forward\0# test: right reverse"),
                      phase, 4));
}

void Commands::say_stopped(App& app) {
  char buf[kLineMax];
  Text t(buf, sizeof buf);
  switch (app.stopped_) {
    case Stop::None: return;
    case Stop::LineLost: return say(LM_F("# lost: line not found within search_ms, stopped"));
    case Stop::Obstacle:
      return say(LM_F("# fault: obstacle still ahead after %u tries, stopped"), app.settings_.config.avoid_tries);
    case Stop::Fault: {
      say(LM_F("# fault: %s, stopped"), reinterpret_cast<Arg>(fault_flash_name(app.fault_)));
      // The fault ended a command that answers when it is done: it gets its answer.
      app.save_after_cal_ = 0;
      if (app.stopped_in_ == static_cast<uint8_t>(Pilot::Mode::AutoCal))
        return say(LM_F("ERR cal auto: stopped by that fault"));
      if (app.stopped_in_ == static_cast<uint8_t>(Pilot::Mode::Tune))
        return say(LM_F("ERR tune: stopped by that fault; gains unchanged"));
      return;
    }
    case Stop::CalDone: {
      const Robot& r = app.settings_.robot;
      t.put_flash(LM_F("OK cal auto"));
      put_calibration(t, app.settings_.cal);
      t.format(LM_F(" turn=%u/%ums trim=%d"), r.spin_slow_ms, r.spin_fast_ms, static_cast<uint16_t>(r.trim_permille), 0);
      // The button's calibration is saved once it is verified: after this line.
      const bool save = app.save_after_cal_;
      app.save_after_cal_ = 0;
      t.put_flash(save ? LM_F(" (saving)") : LM_F(" (save to keep)"));
      send(t);
      if (save) app.begin_save();
      return;
    }
    case Stop::CalFailed: {
      app.save_after_cal_ = 0;
      const AutoCal& a = app.pilot_.auto_cal();
      if (a.step() == AutoCal::Step::LostLine)
        return say(LM_F("ERR cal auto: lost the line on the straight; levels and turn timing set, trim unchanged"));
      if (a.step() != AutoCal::Step::Refused)
        return say(LM_F("ERR cal auto: no line crossed while turning (put it on a straight line); unchanged"));
      t.put_flash(LM_F("ERR cal auto"));
      put_refusal(t, a.calibrator(), a.check(), AutoCal::limits());
      return send(t);
    }
    case Stop::TuneDone: {
      const RelayTune& r = app.pilot_.tune();
      t.put_flash(app.tune_refused_ ? LM_F("ERR tune Ku=") : LM_F("OK tune Ku="));
      t.put_fixed(r.ku_milli(), 3).format(LM_F(" Tu=%ums:"), r.tu_ms());
      if (app.tune_refused_) {
        t.put_flash(LM_F(" gains outside kp/ki/kd's ranges; gains unchanged"));
        return send(t);
      }
      for (uint8_t i = static_cast<uint8_t>(Param::Kp); i <= static_cast<uint8_t>(Param::Kd); ++i)
        param_format(t.put(' '), app.settings_, i);
      t.put_flash(LM_F(" (save to keep)"));
      return send(t);
    }
    case Stop::TuneFailed:
      return say(app.pilot_.tune().lost_line() ? LM_F("ERR tune: lost the line; gains unchanged")
                                               : LM_F("ERR tune: no steady weave within 15 s; gains unchanged"));
  }
}

}  // namespace lm
