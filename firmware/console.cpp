#include "console.h"

#include "board.h"
#include "contract/telemetry.h"
#include "hal/progmem.h"
#include "params.h"

namespace lm {

void send(Text& t) {
  t.end_line();
  board::serial_write_wait(t.c_str(), t.size());
}

void say(const char* f, Arg a, Arg b, Arg c, Arg d) {
  char buf[kLineMax];
  Text t(buf, sizeof buf);
  t.format(f, a, b, c, d);
  send(t);
}
void say(const char* f, Arg a, Arg b) { say(f, a, b, 0, 0); }
void say(const char* f, Arg a) { say(f, a, 0, 0, 0); }
void say(const char* f) { say(f, 0, 0, 0, 0); }

void Console::feed(uint8_t c, bool lost) {
  if (!accepts_input()) return;
  if (lost) reader_.lost();
  pending_ = reader_.feed(c);
}

bool Console::pending_is(const char* word) const {
  if (pending_ != LineReader::Result::Line) return false;
  const char* p = reader_.line();
  while (*p == ' ') ++p;
  for (char c; (c = static_cast<char>(lm_flash_byte(word))) != '\0'; ++word, ++p)
    if (*p != c) return false;
  while (*p == ' ') ++p;
  return *p == '\0';
}

// Splits the line in place into space-separated words; returns their count
// (4 means "more than 3").
static uint8_t split(char* p, char* words[3]) {
  uint8_t n = 0;
  while (*p) {
    while (*p == ' ') *p++ = '\0';
    if (!*p) break;
    if (n == 3) return 4;
    words[n++] = p;
    while (*p && *p != ' ') ++p;
  }
  return n;
}

uint8_t Console::take_line(char* words[3]) {
  if (pending_ == LineReader::Result::None || listing_ != Listing::None || board::serial_room() < kRunRoom) return 0;
  const LineReader::Result r = pending_;
  pending_ = LineReader::Result::None;
  if (r == LineReader::Result::TooLong) say(LM_F("ERR line too long (max 28 characters)"));
  else if (r == LineReader::Result::BadByte) say(LM_F("ERR bad byte 0x%h in line; ignored"), reader_.bad_byte());
  else if (r == LineReader::Result::Overrun) say(LM_F("ERR input overrun; line ignored"));
  else return split(reader_.line_buffer(), words);
  return 0;
}

bool Console::continue_listing(const Settings& s) {
  while (listing_ != Listing::None && board::serial_room() >= 48) {
    char buf[48];
    Text t(buf, sizeof buf);
    if (index_ < param_count()) {
      t.put_flash(LM_F("# "));
      param_format(t, s, index_);
      if (listing_ == Listing::Params) {
        t.put_flash(LM_F(" ["));
        param_format_range(t, index_);
        t.put(']');
      }
      ++index_;
      send(t);
      continue;
    }
    if (listing_ == Listing::Header) {
      if (board::serial_room() < board::kSerialWriteMax) break;
      listing_ = Listing::None;
      return true;
    }
    const bool dump = listing_ == Listing::StreamDump;
    listing_ = dump ? Listing::Header : Listing::None;
    // Not retried if the UART stops draining: a repeated half header would garble the log.
    if (dump) say(LM_F(LM_TELEMETRY_HEADER));
  }
  return false;
}

}  // namespace lm
