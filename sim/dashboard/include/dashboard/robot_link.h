// What the dashboard talks to: one robot's serial line. Three kinds: a real
// Nano or `lmsim board`'s pty (SerialLink), the twin in this process
// (TwinLink), a bench board in this process reached through its pty
// (BoardLink). The session (session.h) pumps one from its own thread; nothing
// here is called from two threads.
//
//   std::vector<lmsim::dashboard::LinkLine> lines;
//   link->pump(10000, &lines);             // about 10 ms of wall time
//   if (link->ready()) link->send("go");   // never before the boot banner
#pragma once
#include <stdint.h>

#include <string>
#include <vector>

namespace lmsim::dashboard {

struct LinkLine {
  int64_t wall_ms;  // when it arrived: milliseconds since 1970 (the browser's Date.now())
  std::string text; // without the line end
};

int64_t wall_ms_now();

class RobotLink {
 public:
  virtual ~RobotLink() = default;
  virtual std::string describe() const = 0;  // "twin on paper, nominal robot", "/dev/ttyUSB0"
  // Runs for about slice_us of wall time: waits for the robot's bytes (a
  // serial line) or runs the simulation that long, paced; appends the
  // complete lines that arrived.
  virtual void pump(int64_t slice_us, std::vector<LinkLine>* out) = 0;
  // Writes are allowed: the firmware's boot banner came (after a reset,
  // Optiboot takes whatever arrives in its first second as programming
  // commands), or the bootloader's window has certainly passed.
  virtual bool ready() const = 0;
  // One command line; the link adds the line end. Only when ready().
  virtual void send(const std::string& line) = 0;
  // In words, when not plainly connected and ready ("waiting for the boot banner", "port lost: ...").
  virtual std::string condition() const = 0;
};

}  // namespace lmsim::dashboard
