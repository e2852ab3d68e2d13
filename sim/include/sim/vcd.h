// GTKWave (VCD) recording of the board's pins through simavr's VCD writer,
// named and chosen from the pin map (contract/pins.h, kPinTable): every port
// B/D pin as "<ROLE>_<Nano pin>" (TRIG_D2, ECHO_D3, IN1_D4 .. IN4_D7, BUTTON_D8,
// LED_D13), and for Timer1's outputs the duty instead ("ENA_D9_duty",
// "ENB_D10_duty": simavr reports OCR1x and never toggles the pin). Left out:
// the analog inputs (A0/A1) and USART0's RXD/TXD (simavr moves bytes there, not levels).
//
//   lmsim::VcdRecorder vcd(mcu, "run.vcd");   // records until destroyed
#pragma once
#include <memory>
#include <string>

namespace lmsim {

class Mcu;

class VcdRecorder {
 public:
  VcdRecorder(Mcu& mcu, const std::string& path);  // throws SimError if it cannot write
  ~VcdRecorder();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lmsim
