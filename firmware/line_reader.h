// Assembles serial bytes into command lines. CR, LF and CRLF all end a line;
// empty lines are ignored. Backspace (BS 0x08, or DEL 0x7F as most terminals
// send it) erases the last character, so a line typed with corrections in a
// terminal with local echo reads as it looks. A line longer than kMaxLine, one
// holding another control or non-ASCII byte, or one during which received
// bytes were lost (lost(), the UART's receive buffer was full) is reported
// as such when it ends and its text discarded, so junk or a line spliced
// from two never reaches the command parser and never fills memory.
//
//   lm::LineReader r;
//   switch (r.feed(c)) {
//     case lm::LineReader::Result::Line: run(r.line()); break;
//     case lm::LineReader::Result::TooLong: reply("ERR line too long"); break;
//     ...
//   }
#pragma once
#include <stdint.h>

namespace lm {

class LineReader {
 public:
  static constexpr uint8_t kMaxLine = 28;  // the longest command, "set spin_fast_ms 30000", is 22
  enum class Result : uint8_t { None = 0, Line, TooLong, BadByte, Overrun };

  Result feed(uint8_t c);
  void lost() { lost_ = 1; }  // bytes were lost before the next one fed
  const char* line() const { return buf_; }
  char* line_buffer() { return buf_; }  // the finished line, for in-place splitting
  uint8_t bad_byte() const { return bad_byte_; }  // the first offending byte

  constexpr LineReader() : len_(0), too_long_(0), bad_(0), lost_(0) {}  // constant: the App needs no start-up code

 private:
  char buf_[kMaxLine + 1] = {};
  uint8_t len_ : 6;
  uint8_t too_long_ : 1;
  uint8_t bad_ : 1;
  uint8_t lost_ : 1;
  uint8_t bad_byte_ = 0;
};

}  // namespace lm
