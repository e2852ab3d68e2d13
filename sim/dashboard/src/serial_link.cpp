#include "dashboard/serial_link.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "sim/error.h"

namespace lmsim::dashboard {

SerialLink::SerialLink(std::string path) : path_(std::move(path)) {
  std::string why;
  if (!reopen(&why)) throw SimError(path_ + ": " + why);
}

SerialLink::~SerialLink() {
  if (fd_ >= 0) close(fd_);
}

// Raw 115200 8N1, no flow control. Opening raises DTR: a Nano resets.
bool SerialLink::reopen(std::string* why) {
  const int fd = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *why = std::string("cannot open (") + std::strerror(errno) + ")";
    return false;
  }
  termios t{};
  if (tcgetattr(fd, &t) != 0) {
    *why = std::string("not a serial port (") + std::strerror(errno) + ")";
    ::close(fd);
    return false;
  }
  cfmakeraw(&t);
  cfsetispeed(&t, B115200);
  cfsetospeed(&t, B115200);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~CRTSCTS;
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  if (tcsetattr(fd, TCSANOW, &t) != 0) {
    *why = std::string("cannot set 115200 8N1 (") + std::strerror(errno) + ")";
    ::close(fd);
    return false;
  }
  fd_ = fd;
  opened_ms_ = wall_ms_now();
  banner_ = false;
  partial_.clear();
  lost_why_.clear();
  return true;
}

void SerialLink::lost(const std::string& why) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  lost_ms_ = wall_ms_now();
  lost_why_ = why;
}

bool SerialLink::ready() const {
  return fd_ >= 0 && (banner_ || wall_ms_now() - opened_ms_ >= kNoBannerMs);
}

std::string SerialLink::condition() const {
  if (fd_ < 0) return "port lost (" + lost_why_ + "); reopening every second";
  if (!ready()) return "waiting for the boot banner (the bootloader owns the first second after a reset)";
  if (!banner_) return "no boot banner came; writing anyway (the bootloader's second is over)";
  return "";
}

void SerialLink::pump(int64_t slice_us, std::vector<LinkLine>* out) {
  if (fd_ < 0) {
    std::string why;
    if (wall_ms_now() - lost_ms_ < kReopenMs || !reopen(&why)) {
      std::this_thread::sleep_for(std::chrono::microseconds(slice_us));
      if (!why.empty()) lost_why_ = why;
      return;
    }
  }
  pollfd p{fd_, POLLIN, 0};
  const int n = ::poll(&p, 1, static_cast<int>((slice_us + 999) / 1000));
  if (n < 0) {
    if (errno != EINTR) lost(std::string("poll: ") + std::strerror(errno));
    return;
  }
  if (n == 0) return;
  char buf[512];
  while (true) {
    const ssize_t got = ::read(fd_, buf, sizeof buf);
    // A raw tty (VMIN = VTIME = 0) reads 0 when it has nothing more; a hang-up is POLLHUP or EIO.
    if (got == 0 || (got < 0 && (errno == EAGAIN || errno == EINTR))) break;
    if (got < 0) {
      lost(std::strerror(errno));
      break;
    }
    const int64_t now = wall_ms_now();
    for (ssize_t i = 0; i < got; ++i) {
      const char c = buf[i];
      if (c == '\n') {
        if (partial_.rfind("# LineMaster", 0) == 0) banner_ = true;
        out->push_back(LinkLine{now, partial_});
        partial_.clear();
      } else if (c != '\r' && partial_.size() < 4096) {
        partial_ += c;
      }
    }
  }
  if (fd_ >= 0 && (p.revents & (POLLERR | POLLHUP | POLLNVAL))) lost("the other end hung up");  // after its last bytes
}

void SerialLink::send(const std::string& line) {
  if (!ready()) return;
  const std::string bytes = line + "\r\n";
  size_t done = 0;
  const int64_t give_up = wall_ms_now() + 500;
  while (done < bytes.size() && fd_ >= 0) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
    } else if (n < 0 && errno == EAGAIN && wall_ms_now() < give_up) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    } else {
      lost(std::string("write: ") + (n < 0 ? std::strerror(errno) : "nothing written"));
    }
  }
}

}  // namespace lmsim::dashboard
