// The Nano's USB serial port as a pseudo-terminal on the host, wired to USART0:
// what the MCU sends appears on the pty, what a host program (avrdude, a
// serial monitor) writes is typed into the MCU one byte per kByteUs.
//
// DTR auto-reset: on the Nano, the first open of the port raises DTR and a
// 100 nF capacitor pulses RESET. A pty has no DTR (avrdude's TIOCMGET/TIOCMSET
// fail on it), so the part watches for the open itself: while no program
// holds the slave side, poll() reports POLLHUP on the master, and inotify
// reports every open of the slave, so an open and close both between two
// service() calls (a bare `stty -F`) still count, as they reset a real Nano.
// An open while the port is closed gives the MCU an external reset (MCUSR =
// EXTRF); further opens while it is open do not (DTR is already up).
//
// While the port is closed, the MCU's output is dropped (as the USB chip drops
// it); on every close the line is set back to raw mode (no echo, which would
// feed the MCU its own output), so each open starts from the same settings.
// The baud rate is ignored: a pty carries bytes, not bits.
//
//   lmsim::PtySerial port(mcu);
//   std::cout << port.path() << "\n";      // e.g. /dev/pts/7
//   while (running) { mcu.run_for_us(250); port.service(); }
#pragma once
#include <stdint.h>

#include <deque>
#include <functional>
#include <string>

struct avr_irq_t;
struct avr_t;

namespace lmsim {

class Mcu;

class PtySerial {
 public:
  // As UartLink: slower than simavr drains a byte at 115200 (93.5 us), so the
  // USART's input FIFO never overflows however much the host writes at once.
  static constexpr uint32_t kByteUs = 100;
  static constexpr size_t kMaxPendingOutput = 65536;  // host not reading: drop beyond this

  // Throws SimError when no pty can be made.
  explicit PtySerial(Mcu& mcu);
  ~PtySerial();
  PtySerial(const PtySerial&) = delete;
  PtySerial& operator=(const PtySerial&) = delete;

  const std::string& path() const { return path_; }
  // Notices open/close (resetting the MCU on open), reads what the host wrote,
  // writes what the MCU sent. Call it between short runs of the MCU.
  void service();
  bool host_open() const { return host_open_; }
  // Called after the reset an open causes (true) and on close (false).
  void on_open_change(std::function<void(bool open)> f) { on_open_change_ = std::move(f); }

  uint64_t opens() const { return opens_; }
  uint64_t bytes_to_mcu() const { return bytes_to_mcu_; }
  uint64_t bytes_to_host() const { return bytes_to_host_; }
  uint64_t bytes_dropped() const { return bytes_dropped_; }

 private:
  static void on_output(avr_irq_t* irq, uint32_t value, void* self);
  static uint64_t type_next(avr_t* avr, uint64_t when, void* self);
  void arm();
  void set_raw();
  void opened();
  void closed();
  void read_host();
  void write_host();
  bool saw_open();


  Mcu& mcu_;
  int master_fd_ = -1;
  int inotify_fd_ = -1;  // -1: no inotify, POLLHUP alone
  std::string path_;
  avr_irq_t* in_ = nullptr;
  avr_irq_t* out_ = nullptr;
  bool host_open_ = false;
  std::deque<uint8_t> to_mcu_;
  bool armed_ = false;
  std::string to_host_;
  std::function<void(bool)> on_open_change_;
  uint64_t opens_ = 0, bytes_to_mcu_ = 0, bytes_to_host_ = 0, bytes_dropped_ = 0;
};

}  // namespace lmsim
