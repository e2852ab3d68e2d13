#include "line_reader.h"

namespace lm {

LineReader::Result LineReader::feed(uint8_t c) {
  if (c == '\r' || c == '\n') {
    Result r = Result::Line;
    if (lost_) r = Result::Overrun;
    else if (bad_) r = Result::BadByte;
    else if (too_long_) r = Result::TooLong;
    else if (len_ == 0) r = Result::None;
    buf_[len_] = '\0';
    len_ = 0;
    too_long_ = bad_ = lost_ = 0;
    return r;
  }
  if (c == 0x08 || c == 0x7F) {  // backspace: erase the last character
    if (len_ > 0 && !too_long_) --len_;
    return Result::None;
  }
  if (c < 0x20 || c > 0x7E) {
    if (c == '\t') c = ' ';
    else {
      if (!bad_) bad_byte_ = c;
      bad_ = 1;
      return Result::None;
    }
  }
  if (len_ >= kMaxLine) {
    too_long_ = 1;
    return Result::None;
  }
  buf_[len_++] = static_cast<char>(c);
  return Result::None;
}

}  // namespace lm
