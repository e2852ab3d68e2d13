// The push-button's gestures from one sample per control tick: pure and
// tick-driven, so it is tested like the core (docs/serial.md, "Push-button").
//
//   down for >= 2 ticks while running          -> Stop, at once (not on release)
//   released after 2 .. long_ticks - 1 ticks   -> Short (the next calibration step)
//   released after >= long_ticks ticks         -> Long (go)
//   a one-tick glitch                          -> nothing
//
// A press that stopped the robot does nothing more when it is released, also
// when `go` came while the button was already down.
//
//   lm::ButtonGesture g;
//   switch (g.update(hal::button_down(), pilot.running(), lm::ButtonGesture::long_ticks(tick_ms))) { ... }
#pragma once
#include <stdint.h>

namespace lm {

class ButtonGesture {
 public:
  enum class Event : uint8_t { None = 0, Stop, Short, Long };
  static constexpr uint8_t kPressTicks = 2;  // held this long it is a press, not a glitch

  // Ticks a press must last to be long: 1 s, and at least kPressTicks + 1.
  static uint8_t long_ticks(uint16_t tick_ms);

  Event update(bool down, bool running, uint8_t long_ticks);
  uint8_t held_ticks() const { return held_; }

 private:
  static constexpr uint8_t kUsed = 0xFF;  // held_ once the press has acted (stop)
  uint8_t held_ = 0;                      // ticks the button has been down, or kUsed
};

}  // namespace lm
