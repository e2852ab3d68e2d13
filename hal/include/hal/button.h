// The optional push-button (docs/wiring.md): a momentary switch from D8 to GND.
// Owns: pin D8 (PB0), an input with the internal pull-up (~35 kOhm), so an
// open (or absent) button reads released. No interrupt, no timer: main.cpp
// samples it once per control tick, and the application debounces by asking
// for two ticks in a row (contact bounce lasts < 10 ms, a tick 10..1000 ms).
//
//   hal::button_init();
//   app.button(hal::button_down());   // once per tick
#pragma once

namespace hal {

void button_init();
bool button_down();  // true while the button closes D8 to GND

}  // namespace hal
