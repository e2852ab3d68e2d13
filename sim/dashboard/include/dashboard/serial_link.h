// A robot on a serial port: a Nano's USB serial (/dev/ttyUSB0, /dev/ttyACM0)
// or `lmsim board`'s pty, 115200 8N1, raw. Opening the port resets a Nano
// (DTR); the link then holds every write back until the firmware's boot
// banner ("# LineMaster ...") arrives, or kNoBannerMs have passed (a board
// that does not reset on open: Optiboot's window is 1 s). A port that goes
// away (cable pulled, board stopped) is reopened every kReopenMs; a line
// sent meanwhile is refused, never queued for later.
//
//   lmsim::dashboard::SerialLink nano("/dev/ttyUSB0");   // throws SimError if it cannot be opened
//   nano.pump(10000, &lines);
#pragma once
#include <string>

#include "dashboard/robot_link.h"

namespace lmsim::dashboard {

class SerialLink : public RobotLink {
 public:
  static constexpr int64_t kNoBannerMs = 3000;
  static constexpr int64_t kReopenMs = 1000;

  explicit SerialLink(std::string path);
  ~SerialLink() override;
  SerialLink(const SerialLink&) = delete;
  SerialLink& operator=(const SerialLink&) = delete;

  std::string describe() const override { return path_; }
  void pump(int64_t slice_us, std::vector<LinkLine>* out) override;
  bool ready() const override;
  void send(const std::string& line) override;
  std::string condition() const override;

 private:
  bool reopen(std::string* why);
  void lost(const std::string& why);

  std::string path_;
  int fd_ = -1;
  int64_t opened_ms_ = 0;
  int64_t lost_ms_ = 0;
  bool banner_ = false;
  std::string partial_;
  std::string lost_why_;
};

}  // namespace lmsim::dashboard
