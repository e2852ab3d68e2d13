// The LineMaster pin map: the one place that says which Nano pin does what.
// The HAL drives these pins, the simulator's board file (sim/src/board.cpp)
// wires its parts to them, the VCD writer names them, and a test checks
// docs/wiring.md's table against kPinTable. Dependency-free: plain constexpr
// data, usable from avr-g++ 5.4 (C++14) and the host alike.
//
//   constexpr lm::pins::Pin p = lm::pins::kSonarTrig;   // {'D', 2}
//   lm::pins::arduino_name(p, buf);                      // "D2"
#pragma once
#include <stdint.h>

namespace lm {
namespace pins {

// An ATmega328P port pin: port letter 'B', 'C' or 'D' and bit 0..7.
struct Pin {
  char port;
  uint8_t bit;
};

constexpr bool operator==(Pin a, Pin b) { return a.port == b.port && a.bit == b.bit; }

// Analog inputs: port C bit n is ADC channel n (A0 = PC0 = ADC0).
constexpr Pin kIrLeft{'C', 0};        // A0: TCRT5000 left, analog out
constexpr Pin kIrRight{'C', 1};       // A1: TCRT5000 right
// HC-SR04. ECHO must be an external-interrupt pin: PD3 is INT1.
constexpr Pin kSonarTrig{'D', 2};     // D2
constexpr Pin kSonarEcho{'D', 3};     // D3 = INT1
// L298N direction inputs (IN1/IN2 left motor, IN3/IN4 right).
constexpr Pin kLeftIn1{'D', 4};       // D4
constexpr Pin kLeftIn2{'D', 5};       // D5
constexpr Pin kRightIn3{'D', 6};      // D6
constexpr Pin kRightIn4{'D', 7};      // D7
// L298N enables: Timer1's compare outputs carry the PWM (PB1 = OC1A, PB2 = OC1B).
constexpr Pin kLeftEnable{'B', 1};    // D9 = OC1A (ENA)
constexpr Pin kRightEnable{'B', 2};   // D10 = OC1B (ENB)
constexpr Pin kButton{'B', 0};        // D8: push-button to GND, internal pull-up
constexpr Pin kLed{'B', 5};           // D13: the Nano's LED
constexpr Pin kRxd{'D', 0};           // D0: USART0 RXD (USB serial)
constexpr Pin kTxd{'D', 1};           // D1: USART0 TXD

// The ADC channel of an analog input (port C only).
constexpr uint8_t adc_channel(Pin p) { return p.bit; }
// Which Timer1 compare output drives the pin: 0 = OC1A (PB1), 1 = OC1B (PB2).
constexpr uint8_t timer1_output(Pin p) { return p.bit == 1 ? 0 : 1; }
constexpr bool is_timer1_output(Pin p) { return p.port == 'B' && (p.bit == 1 || p.bit == 2); }
// The Arduino pin number: D0..D7 on port D, D8..D13 on port B, A0.. (14 + n) on port C.
constexpr uint8_t arduino_number(Pin p) {
  return static_cast<uint8_t>(p.port == 'D' ? p.bit : (p.port == 'B' ? 8 + p.bit : 14 + p.bit));
}

// Every pin with its Arduino name and role, in docs/wiring.md's order. For
// tools and tests (the strings would cost SRAM on the AVR; the firmware does
// not use this table).
struct PinRole {
  Pin pin;
  const char* nano;   // "A0", "D9", ...
  const char* role;   // short signal name, also the VCD signal's name
};

constexpr PinRole kPinTable[] = {
    {kIrLeft, "A0", "IR_LEFT"},        {kIrRight, "A1", "IR_RIGHT"},
    {kSonarTrig, "D2", "TRIG"},        {kSonarEcho, "D3", "ECHO"},
    {kLeftIn1, "D4", "IN1"},           {kLeftIn2, "D5", "IN2"},
    {kRightIn3, "D6", "IN3"},          {kRightIn4, "D7", "IN4"},
    {kLeftEnable, "D9", "ENA"},        {kRightEnable, "D10", "ENB"},
    {kButton, "D8", "BUTTON"},         {kLed, "D13", "LED"},
    {kRxd, "D0", "RXD"},               {kTxd, "D1", "TXD"},
};
constexpr uint8_t kPinCount = sizeof(kPinTable) / sizeof(kPinTable[0]);

}  // namespace pins
}  // namespace lm
