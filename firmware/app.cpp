#include "app.h"

#include "board.h"
#include "commands.h"
#include "hal/progmem.h"
#include "names.h"
#include "telemetry.h"

namespace lm {

static void put_reset_flags(Text& t, uint8_t flags) {
  if (flags == 0) t.put('-');
  for (uint8_t i = 0; i < 4; ++i)
    if (flags & (1 << i)) t.put_flash(flash_string_at(LM_F("PORF \0EXTRF \0BORF \0WDRF "), i, 4));
}

void App::boot(uint8_t reset_flags) {
  load_defaults(&settings_);
  const LoadResult r = store_.load(&settings_, true);
  cal_source_ = r == LoadResult::Ok ? CalSource::Eeprom : CalSource::Default;
  apply_settings();

  char buf[kLineMax];
  Text t(buf, sizeof buf);
  t.put_flash(LM_F("# LineMaster 0.1.0 reset="));
  put_reset_flags(t, reset_flags);
  send(t);
  Text e(buf, sizeof buf);
  e.format(LM_F("# eeprom: %s%s"), reinterpret_cast<Arg>(load_result_flash_name(r)),
           reinterpret_cast<Arg>(r == LoadResult::Ok ? LM_F(", settings loaded") : LM_F(", using built-in defaults")));
  store_.put_other_copy(e);
  send(e);
}

void App::apply_settings() {
  pilot_.configure(settings_.config, settings_.cal);
  board::apply_periods(settings_.config.tick_ms, settings_.config.ping_period_ms);
}

void App::stop_now() {
  pilot_.stop();
  const MotorCommand coast = kCoast;  // a copy on the stack: kCoast's address would put it in .data (RAM)
  board::motors_write(coast);         // now, not at the next tick
}

void App::begin_save() {
  if (!store_.begin_save(settings_)) say(LM_F("ERR busy: saving"));
  // "OK saved" follows from poll() once the last byte is written
}

void App::start_cal(CalSession::Phase phase, bool save_after) { cal_.begin(phase, save_after); }

void App::poll() {
  if (store_.finished()) say(LM_F("OK saved %u B crc=%x"), record_size(), store_.saved_crc());
  char* words[3];
  if (const uint8_t n = console_.take_line(words)) Commands::run(*this, n, words);
  if (console_.continue_listing(settings_)) streaming_ = true;
}

void App::button(bool down) {
  const ButtonGesture::Event e =
      button_.update(down, pilot_.running(), ButtonGesture::long_ticks(settings_.config.tick_ms));
  if (e == ButtonGesture::Event::None) return;
  if (e == ButtonGesture::Event::Stop) {
    stop_now();
    return say(LM_F("# button: stop"));
  }
  if (store_.saving() || cal_.active()) return say(LM_F("# button: busy, ignored"));
  if (e == ButtonGesture::Event::Long) {
    pilot_.start();
    return say(LM_F("# button: go"));
  }
  const bool black = cal_.white_done() && !cal_.black_done();
  start_cal(black ? CalSession::Phase::Black : CalSession::Phase::White, black);
  say(black ? LM_F("# button: cal black") : LM_F("# button: cal white"));
}

MotorCommand App::tick(uint32_t now_ms, const uint16_t* left, const uint16_t* right, uint8_t n,
                       const EchoSample* echoes, uint8_t n_echoes) {
  cal_.tick_led();
  if (cal_.add(left, right, n, &settings_.cal, settings_.config.tick_ms) == CalSession::Outcome::Verified) {
    cal_source_ = CalSource::Measured;
    apply_settings();
    if (cal_.save_after()) begin_save();
  }

  const PilotOutputs& out = pilot_.tick(PilotInputs{left, right, n, echoes, n_echoes});
  board::motors_write(out.command);  // first: a reply or row below may wait for the UART
  if (out.gave_up) say(LM_F("# lost: line not found within search_ms, stopped"));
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
