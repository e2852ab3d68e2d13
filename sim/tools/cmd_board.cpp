// lmsim board: a simulated Nano (ATmega328P + Optiboot) on a pty, for avrdude
// and serial monitors (docs/flashing.md). Prints the port's path on stdout,
// events on stderr; runs until SIGINT/SIGTERM/SIGHUP or --exit-after-s.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "commands.h"
#include "sim/board_pty.h"
#include "sim/error.h"

namespace lmsim::cli {
namespace {

volatile sig_atomic_t g_stop = 0;

void request_stop(int /*signal*/) { g_stop = 1; }

void catch_stop_signals() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = request_stop;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);
}

// A symlink to the pty for the life of the board. It never replaces an
// existing file: two boards given the same --link would otherwise steal each
// other's port, so each instance needs its own path.
class PortLink {
 public:
  PortLink(const std::string& link, const std::string& target) : link_(link), target_(target) {
    if (link_.empty()) return;
    struct stat st;
    if (lstat(link_.c_str(), &st) == 0)
      throw SimError(link_ + ": already exists (another lmsim board?); give each board its own --link, "
                     "or remove a stale one");
    if (symlink(target_.c_str(), link_.c_str()) != 0)
      throw SimError(link_ + ": cannot create the link: " + std::strerror(errno));
  }
  ~PortLink() {
    if (link_.empty()) return;
    char buf[PATH_MAX];
    const ssize_t n = readlink(link_.c_str(), buf, sizeof buf - 1);
    if (n > 0 && std::string(buf, static_cast<size_t>(n)) == target_) unlink(link_.c_str());  // still ours
  }
  PortLink(const PortLink&) = delete;
  PortLink& operator=(const PortLink&) = delete;

 private:
  std::string link_, target_;
};

struct BoardArgs {
  std::string bootloader, link, dump_flash;
  double exit_after_s = 0;
  bool free_run = false;
};

std::string default_bootloader() {
  const std::string elf = default_elf();
  const size_t slash = elf.rfind('/');
  return (slash == std::string::npos ? std::string() : elf.substr(0, slash + 1)) + "optiboot_atmega328.hex";
}

int run(const BoardArgs& a) {
  struct stat st;
  if (stat(a.bootloader.c_str(), &st) != 0)
    throw SimError(a.bootloader + ": no bootloader hex (`make avr` builds it from Debian's arduino-core-avr; "
                   "or pass --bootloader)");
  PtyBoard nano(a.bootloader);
  const PortLink link(a.link, nano.port());
  catch_stop_signals();
  const int64_t t0 = wall_clock_us();
  nano.on_event([t0](const std::string& what) {
    std::cerr << "lmsim board: [" << std::fixed << std::setprecision(3) << (wall_clock_us() - t0) / 1e6 << " s] "
              << what << "\n";
  });
  std::cout << nano.port() << std::endl;
  std::cerr << "lmsim board: ATmega328P, Optiboot from " << a.bootloader << " at 0x7E00, port " << nano.port();
  if (!a.link.empty()) std::cerr << " (link " << a.link << ")";
  std::cerr << "\n";

  const int64_t deadline = a.exit_after_s > 0 ? t0 + static_cast<int64_t>(a.exit_after_s * 1e6) : 0;
  PtyBoardOptions opt;
  opt.free_run = a.free_run;
  nano.run([deadline] { return !g_stop && (deadline == 0 || wall_clock_us() < deadline); }, opt);

  std::cerr << "lmsim board: stopped after " << std::fixed << std::setprecision(1) << nano.mcu.time_s()
            << " s simulated; port opened " << nano.serial.opens() << " times, " << nano.serial.bytes_to_mcu()
            << " bytes in, " << nano.serial.bytes_to_host() << " out\n";
  if (!a.dump_flash.empty()) {
    std::ofstream f(a.dump_flash);
    if (!f) throw SimError(a.dump_flash + ": cannot write");
    nano.write_flash_hex(f);
    if (!f) throw SimError(a.dump_flash + ": write failed");
    std::cerr << "lmsim board: flash written to " << a.dump_flash << "\n";
  }
  return 0;
}

}  // namespace

Command add_board(CLI::App& app) {
  auto args = std::make_shared<BoardArgs>();
  args->bootloader = default_bootloader();
  CLI::App* sub = app.add_subcommand("board", "a simulated Nano (Optiboot) on a pty: flash it with avrdude");
  sub->add_option("--bootloader", args->bootloader,
                  "Optiboot hex for the boot section (default: optiboot_atmega328.hex next to the firmware ELF)")
      ->type_name("HEX");
  sub->add_option("--link", args->link, "also make a symlink to the pty here (must not exist yet)")->type_name("PATH");
  sub->add_option("--dump-flash", args->dump_flash, "at exit, write the whole flash as Intel hex to FILE")
      ->type_name("FILE");
  sub->add_option("--exit-after-s", args->exit_after_s, "stop after this many wall-clock seconds (0: at SIGINT/SIGTERM)")
      ->type_name("S")
      ->check(CLI::Range(0.0, 1e7));
  sub->add_flag("--free-run", args->free_run, "run the application as fast as the host allows (the bootloader "
                                              "is always paced to wall time)");
  return Command{sub, [args] { return run(*args); }};
}

}  // namespace lmsim::cli
