#include "button_gesture.h"

namespace lm {

uint8_t ButtonGesture::long_ticks(uint16_t tick_ms) {
  if (tick_ms == 0) tick_ms = 1;
  const uint16_t t = static_cast<uint16_t>((1000 + tick_ms - 1) / tick_ms);
  if (t <= kPressTicks) return kPressTicks + 1;
  return t > kUsed - 1 ? kUsed - 1 : static_cast<uint8_t>(t);
}

ButtonGesture::Event ButtonGesture::update(bool down, bool running, uint8_t long_ticks) {
  if (!down) {
    const uint8_t held = held_;
    held_ = 0;
    if (held < kPressTicks || held == kUsed) return Event::None;
    return held >= long_ticks ? Event::Long : Event::Short;
  }
  if (held_ == kUsed) return Event::None;  // this press has stopped the robot
  if (held_ < kUsed - 1) ++held_;
  if (held_ >= kPressTicks && running) {
    held_ = kUsed;
    return Event::Stop;
  }
  return Event::None;
}

}  // namespace lm
