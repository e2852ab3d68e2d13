// The core on both targets: tests/avr/core_vectors_avr.cpp runs the shared
// vectors on the simulated ATmega328P; this test computes them on the host
// and requires identical hashes, component by component.
#include "core_vectors.h"

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>

#include "sim/mcu.h"
#include "sim/parts/uart_link.h"

#ifndef LM_AVR_BIN_DIR
#error "LM_AVR_BIN_DIR must point at build/avr/bin"
#endif

namespace {

std::map<std::string, uint32_t> g_host;

TEST(CoreVectors, AvrAndHostAgree) {
  g_host.clear();
  lm::run_core_vectors([](const char* name, uint32_t hash) { g_host[name] = hash; });
  ASSERT_EQ(g_host.size(), 14u);

  lmsim::Mcu mcu(std::string(LM_AVR_BIN_DIR) + "/core_vectors.elf");
  lmsim::UartLink uart(mcu);
  bool done = false;
  for (int i = 0; i < 200 && !done; ++i) {  // at most 20 simulated seconds
    mcu.run_for_us(100000);
    done = !uart.find("V done").empty();
  }
  ASSERT_TRUE(done) << "the AVR program did not finish; simulated " << mcu.time_s() << " s";
  std::map<std::string, uint32_t> avr;
  for (const std::string& line : uart.find("V ")) {
    std::istringstream in(line.substr(2));
    std::string name, hex;
    in >> name >> hex;
    if (name != "done") avr[name] = static_cast<uint32_t>(std::stoul(hex, nullptr, 16));
  }
  for (const auto& [name, hash] : g_host) {
    ASSERT_TRUE(avr.count(name)) << name << " missing from the AVR output";
    EXPECT_EQ(avr[name], hash) << name << ": AVR and host disagree";
  }
  std::cout << "[ vectors ] " << avr.size() << " components identical; AVR took " << mcu.time_s()
            << " simulated s\n";
}

}  // namespace
