#include "sim/parts/pty_serial.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/inotify.h>
#include <termios.h>
#include <unistd.h>

#include <cstring>

#include "sim/error.h"
#include "sim/mcu.h"

extern "C" {
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_cycle_timers.h>
#include <sim_irq.h>
#include <sim_time.h>
}

namespace lmsim {
namespace {

SimError pty_error(const std::string& what) { return SimError("pty: " + what + ": " + std::strerror(errno)); }

}  // namespace

PtySerial::PtySerial(Mcu& mcu) : mcu_(mcu) {
  master_fd_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (master_fd_ < 0) throw pty_error("posix_openpt");
  if (grantpt(master_fd_) != 0 || unlockpt(master_fd_) != 0) {
    close(master_fd_);
    throw pty_error("grantpt/unlockpt");
  }
  const char* name = ptsname(master_fd_);
  if (!name) {
    close(master_fd_);
    throw pty_error("ptsname");
  }
  path_ = name;
  // The master reports POLLHUP only once a slave has been opened and closed:
  // do that once, so that "no POLLHUP" means "a program has the port open".
  const int slave = open(path_.c_str(), O_RDWR | O_NOCTTY);
  if (slave < 0) {
    close(master_fd_);
    throw pty_error("open " + path_);
  }
  close(slave);
  set_raw();
  inotify_fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (inotify_fd_ >= 0 && inotify_add_watch(inotify_fd_, path_.c_str(), IN_OPEN) < 0) {
    close(inotify_fd_);
    inotify_fd_ = -1;
  }

  avr_t* avr = mcu.avr();
  // simavr's default flags: usleep() on every poll of an empty receiver, which
  // would stretch simulated time unpredictably (lmsim board paces to wall time
  // itself), and echo to the console.
  uint32_t flags = 0;
  avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
  flags &= ~(AVR_UART_FLAG_POLL_SLEEP | AVR_UART_FLAG_STDIO);
  avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
  in_ = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
  out_ = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT);
  avr_irq_register_notify(out_, &PtySerial::on_output, this);
  mcu.on_reset([this] {
    armed_ = false;  // simavr dropped our timer
    if (!to_mcu_.empty()) arm();
  });
}

PtySerial::~PtySerial() {
  avr_irq_unregister_notify(out_, &PtySerial::on_output, this);
  avr_cycle_timer_cancel(mcu_.avr(), &PtySerial::type_next, this);
  if (inotify_fd_ >= 0) close(inotify_fd_);
  close(master_fd_);
}

void PtySerial::set_raw() {
  // On Linux the master's termios calls act on the slave side.
  termios t;
  if (tcgetattr(master_fd_, &t) != 0) return;
  cfmakeraw(&t);
  cfsetspeed(&t, B115200);
  tcsetattr(master_fd_, TCSANOW, &t);
}

void PtySerial::service() {
  const bool open_seen = saw_open();  // before poll(): an open after it is seen next time
  pollfd p{master_fd_, POLLIN, 0};
  if (poll(&p, 1, 0) < 0) return;
  const bool open_now = !(p.revents & POLLHUP);
  if (!host_open_ && (open_now || open_seen)) opened();  // the session may be over already
  if (p.revents & POLLIN) read_host();                     // also what was written just before a close
  if (host_open_ && !open_now) closed();
  if (host_open_) write_host();
}

bool PtySerial::saw_open() {
  if (inotify_fd_ < 0) return false;
  alignas(inotify_event) char buf[1024];
  bool seen = false;
  ssize_t n;
  while ((n = read(inotify_fd_, buf, sizeof buf)) > 0) {
    for (ssize_t at = 0; at < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buf + at);
      seen = seen || (e->mask & IN_OPEN);
      at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
    }
  }
  return seen;
}

void PtySerial::opened() {
  host_open_ = true;
  ++opens_;
  to_host_.clear();
  to_mcu_.clear();  // bytes from an earlier session were in flight to nobody
  mcu_.external_reset();
  if (on_open_change_) on_open_change_(true);
}

void PtySerial::closed() {
  host_open_ = false;
  to_host_.clear();
  set_raw();
  if (on_open_change_) on_open_change_(false);
}

void PtySerial::read_host() {
  uint8_t buf[4096];
  while (true) {
    const ssize_t n = read(master_fd_, buf, sizeof buf);
    if (n <= 0) break;  // EAGAIN: all read; EIO: closed and drained
    to_mcu_.insert(to_mcu_.end(), buf, buf + n);
  }
  if (!to_mcu_.empty() && !armed_) arm();
}

void PtySerial::write_host() {
  while (!to_host_.empty()) {
    const ssize_t n = write(master_fd_, to_host_.data(), to_host_.size());
    if (n <= 0) break;  // EAGAIN: the host is not reading; try again next time
    bytes_to_host_ += static_cast<uint64_t>(n);
    to_host_.erase(0, static_cast<size_t>(n));
  }
}

void PtySerial::arm() {
  armed_ = true;
  avr_cycle_timer_register_usec(mcu_.avr(), kByteUs, &PtySerial::type_next, this);
}

uint64_t PtySerial::type_next(avr_t* avr, uint64_t when, void* self) {
  auto* p = static_cast<PtySerial*>(self);
  if (!p->to_mcu_.empty()) {
    avr_raise_irq(p->in_, p->to_mcu_.front());
    p->to_mcu_.pop_front();
    ++p->bytes_to_mcu_;
  }
  if (p->to_mcu_.empty()) {
    p->armed_ = false;
    return 0;
  }
  return when + avr_usec_to_cycles(avr, kByteUs);
}

void PtySerial::on_output(avr_irq_t* /*irq*/, uint32_t value, void* self) {
  auto* p = static_cast<PtySerial*>(self);
  if (!p->host_open_ || p->to_host_.size() >= kMaxPendingOutput) {
    ++p->bytes_dropped_;
    return;
  }
  p->to_host_.push_back(static_cast<char>(value & 0xFF));
}

}  // namespace lmsim
