// The serial console: lines in (LineReader), replies and notes out, and the
// listings (`params`, the `stream on` dump) that go out a few lines per poll.
// A finished line waits until the TX buffer has kRunRoom bytes free and no
// listing is under way, so no reply lands between a listing's lines.
//
//   lm::say(LM_F("OK saved %u B crc=%x"), size, crc);   // one line, waits for the UART
//   lm::Console c;
//   c.feed(byte, lost);                                   // while c.accepts_input()
//   char* w[3];
//   if (uint8_t n = c.take_line(w)) run(n, w);            // from the main loop
#pragma once
#include <stdint.h>

#include "line_reader.h"
#include "settings.h"
#include "text.h"

namespace lm {

constexpr uint8_t kLineMax = 96;  // longest line but `status` and telemetry rows (stack buffers)

// One line, formatted (Text::format) and written whole, waiting for the UART.
// The overloads keep call sites short: no zeros loaded for unused arguments.
void say(const char* flash_fmt, Arg a, Arg b, Arg c, Arg d);
void say(const char* flash_fmt, Arg a, Arg b);
void say(const char* flash_fmt, Arg a);
void say(const char* flash_fmt);
// Ends the line and writes it, waiting for the UART.
void send(Text& t);

class Console {
 public:
  static constexpr uint8_t kRunRoom = 56;  // TX room before a command runs: replies seldom wait for the UART
  // Header: the stream dump's header is out; the stream starts once the TX
  // buffer has drained, so that its first row is not dropped for the header.
  enum class Listing : uint8_t { None = 0, Params, StreamDump, Header };

  bool accepts_input() const { return pending_ == LineReader::Result::None; }
  void feed(uint8_t c, bool lost);  // lost: bytes were dropped before c
  // The finished line waiting to run is this one word (spaces around it allowed).
  bool pending_is(const char* flash_word) const;
  bool listing() const { return listing_ != Listing::None; }
  // The finished line split in place into words, once there is room to answer
  // it: the number of words (4: more than 3), 0 when there is nothing to run.
  // Lines that were too long or held a bad byte are answered here.
  uint8_t take_line(char* words[3]);
  void start(Listing l) {
    listing_ = l;
    index_ = 0;
  }
  // Continues a listing while there is room; true when a stream dump has just
  // finished (its header sent: rows may start).
  bool continue_listing(const Settings& s);

 private:
  LineReader reader_{};
  LineReader::Result pending_{};  // a completed line waiting for room
  Listing listing_{};
  uint8_t index_{};
};

}  // namespace lm
