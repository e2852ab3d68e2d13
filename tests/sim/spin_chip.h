// For tests that move the MCU's pins themselves: load a few instructions into
// an erased chip (lmsim::Mcu::Erased), so simulated time passes and only the
// test drives the pins.
//
//   lmsim::Mcu mcu{lmsim::Mcu::Erased{}};
//   lmsim::test::load_program(mcu, lmsim::test::kSpin);
//   mcu.run_for_us(100);
#pragma once
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "sim/ihex_write.h"
#include "sim/mcu.h"

namespace lmsim::test {

// rjmp .-2: time passes, no pin moves.
inline const std::vector<uint8_t> kSpin = {0xFF, 0xCF};

inline void load_program(Mcu& mcu, const std::vector<uint8_t>& program) {
  const std::string hex = testing::TempDir() + "/spin_chip_" + std::to_string(getpid()) + ".hex";
  {
    std::ofstream f(hex);
    write_ihex(f, program.data(), program.size());
  }
  mcu.load_hex(hex);
  std::remove(hex.c_str());
}

}  // namespace lmsim::test
