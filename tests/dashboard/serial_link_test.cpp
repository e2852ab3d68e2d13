#include "dashboard/serial_link.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <thread>

#include "sim/error.h"

namespace lmsim::dashboard {
namespace {

// The far end of a pty plays the Nano.
class Nano {
 public:
  Nano() {
    int slave = -1;
    char name[128];
    if (openpty(&master_, &slave, name, nullptr, nullptr) != 0) throw std::runtime_error("openpty");
    path_ = name;
    close(slave);
    fcntl(master_, F_SETFL, O_NONBLOCK);
  }
  ~Nano() { hang_up(); }
  const std::string& path() const { return path_; }
  void print(const std::string& bytes) { ASSERT_EQ(write(master_, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size())); }
  std::string received() {
    std::string s;
    char buf[256];
    ssize_t n;
    while ((n = read(master_, buf, sizeof buf)) > 0) s.append(buf, static_cast<size_t>(n));
    return s;
  }
  void hang_up() {
    if (master_ >= 0) close(master_);
    master_ = -1;
  }

 private:
  int master_ = -1;
  std::string path_;
};

std::vector<LinkLine> pump_for(SerialLink& link, int ms) {
  std::vector<LinkLine> out;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < until) link.pump(5000, &out);
  return out;
}

TEST(SerialLink, WritesNothingBeforeTheBootBanner) {
  Nano nano;
  SerialLink link(nano.path());
  EXPECT_FALSE(link.ready());
  EXPECT_NE(link.condition().find("boot banner"), std::string::npos);
  link.send("go");  // the bootloader's second: dropped, not queued
  pump_for(link, 20);
  EXPECT_EQ(nano.received(), "");
  nano.print("# LineMaster 1.0 reset=-\r\n# eeprom: ok\r\n");
  const std::vector<LinkLine> lines = pump_for(link, 50);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].text, "# LineMaster 1.0 reset=-");
  EXPECT_EQ(lines[1].text, "# eeprom: ok");
  EXPECT_TRUE(link.ready());
  EXPECT_EQ(link.condition(), "");
  link.send("set kp 120");
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(nano.received(), "set kp 120\r\n");
}

TEST(SerialLink, HoldsAPartialLineUntilItsEnd) {
  Nano nano;
  SerialLink link(nano.path());
  nano.print("OK st");
  EXPECT_TRUE(pump_for(link, 30).empty());
  nano.print("op\nOK go\r\n");
  const std::vector<LinkLine> lines = pump_for(link, 30);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].text, "OK stop");
  EXPECT_EQ(lines[1].text, "OK go");
}

TEST(SerialLink, WithoutABannerWritesOnceTheBootloadersTimeIsOver) {
  Nano nano;
  SerialLink link(nano.path());
  pump_for(link, static_cast<int>(SerialLink::kNoBannerMs) + 100);
  EXPECT_TRUE(link.ready());
  EXPECT_NE(link.condition().find("no boot banner"), std::string::npos);
  link.send("status");
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(nano.received(), "status\r\n");
}

TEST(SerialLink, AVanishedPortIsReportedAndNotWritten) {
  Nano nano;
  SerialLink link(nano.path());
  nano.print("# LineMaster 1.0\n");
  pump_for(link, 30);
  ASSERT_TRUE(link.ready());
  nano.hang_up();
  pump_for(link, 50);
  EXPECT_FALSE(link.ready());
  EXPECT_NE(link.condition().find("port lost"), std::string::npos) << link.condition();
  link.send("go");  // nowhere to go: refused quietly, no crash
}

TEST(SerialLink, MissingPortNamesThePath) {
  try {
    SerialLink link("/dev/no-such-robot");
    FAIL() << "opened a port that does not exist";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/no-such-robot"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lmsim::dashboard
