// Assembles serial bytes into command lines. CR, LF and CRLF all end a line;
// empty lines are ignored. A line longer than kMaxLine, or one holding a
// control or non-ASCII byte, is reported as such when it ends and its text
// discarded, so junk never reaches the command parser and never fills memory.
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
  static constexpr uint8_t kMaxLine = 32;  // the longest command is ~25 characters
  enum class Result : uint8_t { None = 0, Line, TooLong, BadByte };

  Result feed(uint8_t c);
  const char* line() const { return buf_; }
  char* line_buffer() { return buf_; }  // the finished line, for in-place splitting
  uint8_t bad_byte() const { return bad_byte_; }  // the first offending byte

 private:
  char buf_[kMaxLine + 1] = {};
  uint8_t len_ = 0;
  bool too_long_ = false;
  bool bad_ = false;
  uint8_t bad_byte_ = 0;
};

}  // namespace lm
