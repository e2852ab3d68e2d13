// sim/src/parts/pty_serial.cpp with the real firmware: opening the pty resets
// the MCU (EXTRF), bytes flow both ways, nothing stale reaches a new session,
// and every session starts in raw mode.
#include "sim/parts/pty_serial.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <string>

#include "sim/mcu.h"

namespace {

constexpr uint8_t kExtrf = 1 << 1;

class PtySerialTest : public ::testing::Test {
 protected:
  PtySerialTest() : mcu(LM_FIRMWARE_ELF), port(mcu) {}
  ~PtySerialTest() override {
    if (fd >= 0) close(fd);
  }

  void open_port() {
    fd = open(port.path().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    ASSERT_GE(fd, 0);
  }
  void close_port() {
    close(fd);
    fd = -1;
  }
  // Runs in the slices lmsim board uses, collecting what reaches the host.
  void run_ms(double ms) {
    const uint64_t end = mcu.cycle() + lmsim::Mcu::us_to_cycles(static_cast<uint64_t>(ms * 1000));
    while (mcu.cycle() < end) {
      mcu.run_for_us(250);
      port.service();
      char buf[512];
      ssize_t n;
      while (fd >= 0 && (n = read(fd, buf, sizeof buf)) > 0) received.append(buf, static_cast<size_t>(n));
    }
  }
  bool run_until_received(const std::string& text, double timeout_ms) {
    for (double t = 0; t < timeout_ms; t += 10) {
      if (received.find(text) != std::string::npos) return true;
      run_ms(10);
    }
    return received.find(text) != std::string::npos;
  }

  lmsim::Mcu mcu;
  lmsim::PtySerial port;
  int fd = -1;
  std::string received;
};

TEST_F(PtySerialTest, OpeningThePortResetsTheMcuWithExtrf) {
  run_ms(50);
  EXPECT_FALSE(port.host_open());
  const int before = mcu.resets();
  open_port();
  run_ms(5);  // a slice can run past 1 ms when the firmware sleeps
  EXPECT_TRUE(port.host_open());
  EXPECT_EQ(port.opens(), 1u);
  EXPECT_EQ(mcu.resets(), before + 1);
  EXPECT_TRUE(mcu.last_reset_flags() & kExtrf) << "MCUSR " << int(mcu.last_reset_flags());
  close_port();
  run_ms(5);
  EXPECT_FALSE(port.host_open());
  EXPECT_EQ(mcu.resets(), before + 1) << "closing does not reset";
}

TEST_F(PtySerialTest, AnOpenAndCloseBetweenTwoServicesStillResets) {
  run_ms(50);
  const int before = mcu.resets();
  open_port();  // like `stty -F`: gone before the part looks
  close_port();
  run_ms(5);
  EXPECT_EQ(mcu.resets(), before + 1);
  EXPECT_EQ(port.opens(), 1u);
  EXPECT_FALSE(port.host_open());
}

TEST_F(PtySerialTest, ASecondOpenWhileOpenDoesNotReset) {
  open_port();
  run_ms(5);
  const int before = mcu.resets();
  const int second = open(port.path().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(second, 0);
  run_ms(5);
  close(second);
  run_ms(5);
  EXPECT_EQ(mcu.resets(), before) << "DTR is already up";
  EXPECT_TRUE(port.host_open());
}

TEST_F(PtySerialTest, FirmwareBootsAndAnswersOverThePty) {
  open_port();
  ASSERT_TRUE(run_until_received("# eeprom:", 1000)) << received;
  EXPECT_EQ(received.rfind("# LineMaster", 0), 0u) << "a session starts with the boot lines: " << received;
  const std::string sent = "status\n";
  ASSERT_EQ(write(fd, sent.data(), sent.size()), static_cast<ssize_t>(sent.size()));
  ASSERT_TRUE(run_until_received("OK state=", 1000)) << received;
  EXPECT_EQ(port.bytes_to_mcu(), sent.size());
}

TEST_F(PtySerialTest, OutputWhileClosedIsDroppedNotDeliveredLater) {
  run_ms(300);  // boot lines with nobody listening
  EXPECT_GT(port.bytes_dropped(), 20u);
  EXPECT_EQ(port.bytes_to_host(), 0u);
  open_port();  // resets: the new session sees only the new boot lines
  ASSERT_TRUE(run_until_received("# eeprom:", 1000));
  EXPECT_EQ(received.rfind("# LineMaster", 0), 0u) << received;
  EXPECT_EQ(received.find("# LineMaster", 1), std::string::npos) << "stale boot lines: " << received;
}

TEST_F(PtySerialTest, EverySessionStartsRaw) {
  open_port();
  termios t;
  ASSERT_EQ(tcgetattr(fd, &t), 0);
  EXPECT_FALSE(t.c_lflag & (ECHO | ICANON)) << "first session raw";
  t.c_lflag |= ECHO | ICANON;  // a client that leaves the line cooked
  ASSERT_EQ(tcsetattr(fd, TCSANOW, &t), 0);
  close_port();
  run_ms(5);
  open_port();
  ASSERT_EQ(tcgetattr(fd, &t), 0);
  EXPECT_FALSE(t.c_lflag & (ECHO | ICANON)) << "echo would feed the MCU its own output";
}

}  // namespace
