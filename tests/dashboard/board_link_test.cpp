#include "dashboard/board_link.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <string>

namespace lmsim::dashboard {
namespace {

std::string avr_bin() {
  const std::string elf = LM_FIRMWARE_ELF;
  return elf.substr(0, elf.rfind('/') + 1);
}

// Pumps until a line starting with prefix arrives (true) or timeout_ms pass.
bool pump_until(BoardLink& b, const std::string& prefix, int timeout_ms, std::string* line = nullptr) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  std::vector<LinkLine> lines;
  while (std::chrono::steady_clock::now() < until) {
    lines.clear();
    b.pump(5000, &lines);
    for (const LinkLine& l : lines)
      if (l.text.rfind(prefix, 0) == 0) {
        if (line) *line = l.text;
        return true;
      }
  }
  return false;
}

TEST(BoardLink, BootsTheFirmwareTakesTheBenchInputsAndKeepsTheFlash) {
  const std::string flash = ::testing::TempDir() + "board_link_flash_" + std::to_string(getpid()) + ".hex";
  unlink(flash.c_str());
  {
    BoardLinkOptions o;
    o.bootloader_hex = avr_bin() + "optiboot_atmega328.hex";
    o.program_hex = avr_bin() + "linemaster.hex";
    o.flash_file = flash;
    BoardLink bench(o);
    EXPECT_FALSE(bench.ready()) << "nothing is written before the banner";
    ASSERT_TRUE(pump_until(bench, "# eeprom:", 10000)) << "Optiboot, then the firmware from linemaster.hex";
    EXPECT_TRUE(bench.ready());
    bench.set_ir_mv(3000, 700);
    pump_until(bench, "never", 100);
    bench.send("cal white");
    std::string reply;
    ASSERT_TRUE(pump_until(bench, "OK cal white", 5000, &reply));
    EXPECT_NE(reply.find("l=613 "), std::string::npos) << reply;  // 3000 mV: 3000 * 1023 / 5000, truncated
    EXPECT_NE(reply.find("r=143 "), std::string::npos) << reply;  // 700 mV
  }
  struct stat st;
  ASSERT_EQ(stat(flash.c_str(), &st), 0) << "the flash is written back at the end";
  EXPECT_GT(st.st_size, 50000);
  unlink(flash.c_str());
}

TEST(BoardLink, BadBootloaderIsNamed) {
  BoardLinkOptions o;
  o.bootloader_hex = "/nonexistent/optiboot.hex";
  EXPECT_THROW(BoardLink b(o), std::exception);
}

}  // namespace
}  // namespace lmsim::dashboard
