// GTKWave (VCD) recording of the board's pins through simavr's VCD writer:
// TRIG, ECHO, IN1-IN4, the busy LED and both PWM duties.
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
