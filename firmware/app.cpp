#include "app.h"

#include "board.h"
#include "commands.h"
#include "contract/params.h"
#include "hal/progmem.h"
#include "names.h"
#include "params.h"
#include "telemetry.h"

namespace lm {
namespace {

constexpr uint8_t kNoteRoom = 56;      // TX room before a note is printed (it then never waits long)
constexpr uint8_t kTestPwm = 120;      // bring-up: each motor at this duty...
constexpr uint16_t kTestStepMs = 600;  // ...this long, each way
constexpr uint16_t kSensorsMs = 3000;  // `test sensors`: readings for this long, 4 per second

// "PORF", "BORF,WDRF", "-" for none.
void put_reset_flags(Text& t, uint8_t flags) {
  if (flags == 0) t.put('-');
  for (uint8_t i = 0; i < 4; ++i) {
    if (!(flags & (1 << i))) continue;
    t.put_flash(flash_string_at(LM_F("PORF\0EXTRF\0BORF\0WDRF"), i, 4));
    if ((flags & 0x0F) >> (i + 1)) t.put(',');
  }
}

}  // namespace

void App::boot(uint8_t reset_flags) {
  load_defaults(&settings_);
  const LoadResult r = store_.load(&settings_, true);
  cal_source_ = r == LoadResult::Ok ? CalSource::Eeprom : CalSource::Default;
  apply_settings();

  char buf[kLineMax];
  Text t(buf, sizeof buf);
  t.put_flash(LM_F("# LineMaster 0.2.0 reset="));
  put_reset_flags(t, reset_flags);
  send(t);
  Text e(buf, sizeof buf);
  e.format(LM_F("# eeprom: %s%s"), reinterpret_cast<Arg>(load_result_flash_name(r)),
           reinterpret_cast<Arg>(r == LoadResult::Ok ? LM_F(", settings loaded") : LM_F(", using built-in defaults")));
  store_.put_other_copy(e);
  send(e);
}

void App::apply_settings() {
  pilot_.configure(settings_.config, settings_.cal, settings_.robot);
  board::apply_periods(settings_.config.tick_ms, settings_.config.ping_period_ms);
}

void App::stop_now() {
  pilot_.stop();
  cal_.cancel();
  test_ = Test::None;
  const MotorCommand coast = kCoast;  // a copy on the stack: kCoast's address would put it in .data (RAM)
  board::motors_write(coast);         // now, not at the next tick
}

void App::begin_save() {
  if (!store_.begin_save(settings_)) note(Note::SaveBusy);
  // "OK saved" follows from poll() once the last byte is written
}

void App::note(Note n) {
  if (note_count_ < kNotes) ++note_count_;
  notes_[note_count_ - 1] = static_cast<uint8_t>(n);  // full: the newest replaces the last
}

bool App::led_on() const { return cal_.led_on(settings_.config.tick_ms); }

void App::poll() {
  // `stop` acts the moment its line is in, even while a listing is being
  // sent or the line waits for room to answer; the reply comes in its turn.
  if (console_.pending_is(LM_F("stop"))) stop_now();
  if (store_.finished()) say(LM_F("OK saved %u B crc=%x"), record_size(), store_.saved_crc());
  if (note_count_ > 0 && board::serial_room() >= kNoteRoom && !console_.listing()) {
    const Note n = static_cast<Note>(notes_[0]);
    for (uint8_t i = 1; i < note_count_; ++i) notes_[i - 1] = notes_[i];
    --note_count_;
    say_note(n);
  }
  char* words[3];
  if (const uint8_t n = console_.take_line(words)) Commands::run(*this, n, words);
  if (console_.continue_listing(settings_)) stream_ = stream_ == Stream::Off ? Stream::Csv : stream_;
}

void App::say_note(Note n) {
  switch (n) {
    case Note::Cal: return cal_.say_result(settings_.cal);
    case Note::Stopped: return Commands::say_stopped(*this);
    case Note::SaveBusy: return say(LM_F("ERR busy: saving"));
    case Note::ButtonStop: return say(LM_F("# button: stop"));
    case Note::ButtonBusy: return say(LM_F("# button: busy, ignored"));
    case Note::ButtonGo: return say(LM_F("# button: go"));
    case Note::ButtonCal: return say(LM_F("# button: cal auto"));
    case Note::Test: return Commands::say_test(*this);
  }
}

void App::button(bool down) {
  const ButtonGesture::Event e =
      button_.update(down, pilot_.running() || test_ != Test::None, ButtonGesture::long_ticks(settings_.config.tick_ms));
  if (e == ButtonGesture::Event::None) return;
  if (e == ButtonGesture::Event::Stop) {
    stop_now();
    return note(Note::ButtonStop);
  }
  if (store_.saving() || cal_.active()) return note(Note::ButtonBusy);
  if (e == ButtonGesture::Event::Long) {
    pilot_.start(Pilot::Mode::Follow);
    return note(Note::ButtonGo);
  }
  // A short press calibrates: `cal auto`, saved when it is verified.
  save_after_cal_ = true;
  pilot_.start_auto_cal(cal_.calibrator(), &settings_.cal, &settings_.robot);
  note(Note::ButtonCal);
}

void App::finished(const PilotOutputs& out) {
  stopped_ = out.stopped;
  stopped_in_ = out.stopped_in & 3;
  fault_ = out.fault;
  const AutoCal& a = pilot_.auto_cal();
  if (out.stopped == Stop::CalDone || (out.stopped == Stop::CalFailed && a.step() == AutoCal::Step::LostLine)) {
    cal_source_ = CalSource::Measured;  // the levels were verified and applied
    apply_settings();
  }
  if (out.stopped == Stop::CalDone || out.stopped == Stop::CalFailed)
    cal_.show_result(out.stopped == Stop::CalDone, settings_.config.tick_ms);  // the button's save: say_stopped
  if (out.stopped == Stop::TuneDone) {
    // The gains were measured at base_pwm; kept as at gain_ref_pwm (pilot.h).
    // All three or none: a fast weave can give a Ki past its range, which the
    // EEPROM record would then refuse on the next boot (found by the fuzzer).
    const PidGains g = pilot_.tune().gains();
    Config& c = settings_.config;
    const int32_t ref = c.gain_ref_pwm, base = c.base_pwm ? c.base_pwm : 1;
    const int32_t v[3] = {ref ? g.kp_milli * ref / base : g.kp_milli, ref ? g.ki_milli * ref / base : g.ki_milli,
                          g.kd_milli};
    tune_refused_ = 0;
    for (uint8_t i = 0; i < 3; ++i) {
      ParamInfo info;
      param_info(static_cast<uint8_t>(static_cast<uint8_t>(Param::Kp) + i), &info);
      if (!param_in_range(info, v[i])) tune_refused_ = 1;
    }
    if (!tune_refused_) {
      c.kp_milli = v[0];
      c.ki_milli = v[1];
      c.kd_milli = v[2];
      apply_settings();
    }
  }
  note(Note::Stopped);
}

// Bring-up (`test motors`): one wheel at a time, forward then reverse.
MotorCommand App::test_tick() {
  const uint16_t step = ms_to_ticks(kTestStepMs, settings_.config.tick_ms);
  const uint16_t t = test_ticks_++;
  if (test_ == Test::Sensors) {
    if (t % ms_to_ticks(250, settings_.config.tick_ms) == 0) note(Note::Test);
    if (t >= ms_to_ticks(kSensorsMs, settings_.config.tick_ms)) test_ = Test::None;
    return kCoast;
  }
  const uint8_t phase = static_cast<uint8_t>(step ? t / step : 4);
  if (phase >= 4) {
    test_ = Test::None;
    note(Note::Test);
    return kCoast;
  }
  if (t % step == 0) note(Note::Test);
  const int16_t p = phase & 1 ? -static_cast<int16_t>(kTestPwm) : static_cast<int16_t>(kTestPwm);
  return phase < 2 ? MotorCommand{p, 0, false} : MotorCommand{0, p, false};
}

MotorCommand App::tick(uint32_t now_ms, const uint16_t* left, const uint16_t* right, uint8_t n,
                       const EchoSample* echoes, uint8_t n_echoes) {
  cal_.tick_led();
  const CalSession::Outcome cal = cal_.add(left, right, n, &settings_.cal);
  if (cal == CalSession::Outcome::Verified) {
    cal_source_ = CalSource::Measured;
    apply_settings();
  }
  if (cal == CalSession::Outcome::Verified || cal == CalSession::Outcome::Refused || cal == CalSession::Outcome::WhiteRefused)
    cal_.show_result(cal == CalSession::Outcome::Verified, settings_.config.tick_ms);
  if (cal != CalSession::Outcome::None) note(Note::Cal);

  PilotOutputs out;
  pilot_.tick(PilotInputs{left, right, n, echoes, n_echoes}, out);
  const MotorCommand command = test_ != Test::None ? test_tick() : out.command;
  board::motors_write(command);  // first: nothing below waits for the UART
  if (out.stopped != Stop::None) finished(out);
  if (stream_ != Stream::Off) {
    char buf[112];
    Text t(buf, sizeof buf);
    if (stream_ == Stream::Plot) telemetry_plot_row(t, out);
    else telemetry_row(t, now_ms, n ? left[n - 1] : 0, n ? right[n - 1] : 0, out, echoes, n_echoes, pilot_.speed_cm_s());
    // Never waited for: a row that does not fit the TX buffer now is dropped.
    // A row longer than the buffer (two pings in one tick) goes out when the
    // buffer is empty, waiting only for its last bytes (< 1.2 ms at 115200).
    bool sent = false;
    if (!t.overflowed()) {
      if (t.size() <= board::kSerialWriteMax) sent = board::serial_write(t.c_str(), t.size());
      else if (board::serial_room() >= board::kSerialWriteMax) sent = board::serial_write_wait(t.c_str(), t.size());
    }
    if (!sent) ++drops_;
  }
  return command;
}

}  // namespace lm
