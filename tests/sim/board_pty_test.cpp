// sim/src/board_pty.cpp: the bootloader hex is checked, Optiboot (the AVR
// build's) answers STK500 on the pty after the open resets it, and simulated
// time is held to wall time meanwhile. (avrdude itself: flash_test.sh.)
#include "sim/board_pty.h"

#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/error.h"
#include "sim/ihex.h"

namespace {

std::string optiboot_hex() {
  const std::string elf = LM_FIRMWARE_ELF;
  return elf.substr(0, elf.rfind('/') + 1) + "optiboot_atmega328.hex";
}

std::string write_temp(const std::string& text) {
  char name[] = "/tmp/lmsim_boot_XXXXXX";
  const int fd = mkstemp(name);
  EXPECT_GE(fd, 0);
  EXPECT_EQ(write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  close(fd);
  return name;
}

std::string construction_error(const std::string& hex_text) {
  const std::string path = write_temp(hex_text);
  std::string what;
  try {
    lmsim::PtyBoard nano(path);
  } catch (const lmsim::SimError& e) {
    what = e.what();
  }
  std::remove(path.c_str());
  return what;
}

TEST(PtyBoard, RefusesAnApplicationHexAsTheBootloader) {
  const std::string e = construction_error(":0400000001020304F2\n:00000001FF\n");
  EXPECT_NE(e.find("below the boot section"), std::string::npos) << e;
}

TEST(PtyBoard, RefusesDataThatWrapsPastTheAddressSpace) {
  // Extended linear address 0xFFFF, 32 bytes at 0xFFF0: 0xFFFFFFF0 + 32 wraps to 0x10.
  std::string rec = ":20FFF000" + std::string(64, '0') + "F1\n";
  const std::string e = construction_error(":02000004FFFFFC\n" + rec + ":00000001FF\n");
  // The hex reader itself refuses it (no 32-bit wrap-around), before PtyBoard's own check.
  EXPECT_NE(e.find("runs past the end of flash"), std::string::npos) << e;
}

TEST(PtyBoard, StartsInOptibootWithAnErasedApplication) {
  lmsim::PtyBoard nano(optiboot_hex());
  EXPECT_TRUE(nano.in_bootloader());
  EXPECT_TRUE(nano.application_blank());
  std::ostringstream dump;
  nano.write_flash_hex(dump);
  const lmsim::HexImage img = lmsim::parse_ihex(dump.str(), "dump.hex");
  ASSERT_FALSE(img.chunks.empty());
  EXPECT_GE(img.lowest(), lmsim::PtyBoard::kBootStart);
  EXPECT_LE(img.size(), 512u);
}

// The host side of avrdude's first two STK500 exchanges, driven from keep_going().
TEST(PtyBoard, OptibootAnswersSyncAndSignatureInWallTime) {
  lmsim::PtyBoard nano(optiboot_hex());
  int fd = -1;
  int reset_count = -1;
  uint64_t reset_us = 0;
  int step = 0;
  std::string got;
  const int64_t wall0 = lmsim::wall_clock_us();
  int64_t wall_at_reset = 0;
  nano.run(
      [&] {
        if (fd < 0) {
          fd = open(nano.port().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
          reset_count = nano.mcu.resets();
          return fd >= 0;
        }
        if (reset_us == 0 && nano.mcu.resets() > reset_count) {
          reset_us = nano.mcu.time_us();
          wall_at_reset = lmsim::wall_clock_us();
        }
        char buf[64];
        ssize_t n;
        while ((n = read(fd, buf, sizeof buf)) > 0) got.append(buf, static_cast<size_t>(n));
        // Like avrdude: wait out Optiboot's LED flashes (375 ms), then talk.
        if (step == 0 && reset_us && nano.mcu.time_us() > reset_us + 500000) {
          EXPECT_EQ(write(fd, "\x30\x20", 2), 2);  // STK_GET_SYNC, CRC_EOP
          step = 1;
        }
        if (step == 1 && got.size() >= 2) {
          EXPECT_EQ(write(fd, "\x75\x20", 2), 2);  // STK_READ_SIGN, CRC_EOP
          step = 2;
        }
        return got.size() < 7 && lmsim::wall_clock_us() - wall0 < 5000000;
      },
      {});
  close(fd);
  EXPECT_EQ(got, std::string("\x14\x10\x14\x1E\x95\x0F\x10", 7));  // INSYNC OK, INSYNC m328p OK
  EXPECT_TRUE(nano.mcu.last_reset_flags() & (1 << 1)) << "EXTRF";
  EXPECT_TRUE(nano.in_bootloader());
  const double sim_s = (nano.mcu.time_us() - reset_us) / 1e6;
  const double wall_s = (lmsim::wall_clock_us() - wall_at_reset) / 1e6;
  EXPECT_GT(sim_s, 0.5);
  // Paced: never ahead of the wall clock (a loaded host may lag behind it).
  EXPECT_GE(wall_s, sim_s - 0.01) << "simulated " << sim_s << " s in " << wall_s << " s";
  EXPECT_LT(wall_s, sim_s + 0.5) << "simulated " << sim_s << " s in " << wall_s << " s";
}

TEST(WallPacer, SleepsUntilWallTimeCatchesUp) {
  lmsim::WallPacer pacer;
  const int64_t t0 = lmsim::wall_clock_us();
  pacer.pace(1000000);  // anchors
  pacer.pace(1020000);  // 20 ms of simulated time later
  EXPECT_GE(lmsim::wall_clock_us() - t0, 20000);
}

TEST(WallPacer, AHostThatFellBehindStartsAfreshInsteadOfRushing) {
  lmsim::WallPacer pacer;
  pacer.pace(0);
  usleep(lmsim::WallPacer::kMaxLagUs + 30000);  // the host stalled
  pacer.pace(1000);                              // far behind: re-anchor here
  const int64_t t0 = lmsim::wall_clock_us();
  pacer.pace(11000);  // 10 ms after the new anchor
  const int64_t waited = lmsim::wall_clock_us() - t0;
  EXPECT_GE(waited, 9000);
  EXPECT_LT(waited, 100000);
}

}  // namespace
