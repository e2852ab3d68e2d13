// Prints the cycles the core's per-tick functions take on the ATmega328P
// (tests/avr/core_cycles_avr.cpp in simavr) beside a float PID: the figures
// behind docs/fixed-point.md. A benchmark, so it checks that the program ran
// and printed every figure, not how fast it was.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

#include "sim/mcu.h"
#include "sim/parts/uart_link.h"

namespace {

TEST(CoreCycles, PrintsTheCostOfEachStep) {
  const std::string elf = std::string(LM_FIRMWARE_ELF).substr(0, std::string(LM_FIRMWARE_ELF).rfind('/')) +
                          "/core_cycles.elf";
  lmsim::Mcu mcu(elf);
  lmsim::UartLink uart(mcu);
  for (int i = 0; i < 50 && uart.find("C done").empty(); ++i) mcu.run_for_us(20000);
  ASSERT_FALSE(uart.find("C done").empty());
  int figures = 0;
  std::printf("[ cycles ] %-26s %7s %8s\n", "function", "cycles", "us@16MHz");
  for (const std::string& line : uart.find("C ")) {
    std::istringstream in(line.substr(2));
    std::string name;
    long cycles = -1;
    in >> name >> cycles;
    if (name == "done") continue;
    ASSERT_GT(cycles, 0) << line;
    std::printf("[ cycles ] %-26s %7ld %8.1f\n", name.c_str(), cycles, cycles / 16.0);
    ++figures;
  }
  EXPECT_EQ(figures, 16);
}

}  // namespace
