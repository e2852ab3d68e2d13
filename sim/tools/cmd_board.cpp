// lmsim board: a simulated Nano (ATmega328P + Optiboot) on a pty, for avrdude
// and serial monitors (docs/flashing.md), and a bench: the IR inputs, the
// sonar's distance and the button are set from stdin while it runs
// (BenchInput). Prints the port's path on stdout, events on stderr; runs until
// SIGINT/SIGTERM/SIGHUP or --exit-after-s.
#include <signal.h>
#include <sys/stat.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <vector>

#include "commands.h"
#include "sim/board_pty.h"
#include "sim/error.h"

namespace lmsim::cli {
namespace {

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
  std::string bootloader, link, dump_flash, flash_file;
  std::vector<double> ir_mv{700, 700};
  double distance_cm = -1;
  double exit_after_s = 0;
  bool free_run = false;
};

// The bench's inputs, one command per line on stdin while it runs:
//   ir LEFT_MV RIGHT_MV     both IR inputs (0..5000 mV)
//   distance CM | none      what the sonar sees (2..400 cm), or no echo
//   button down | up        the push-button on D8
// A bad line is reported on stderr with its number and changes nothing.
class BenchInput {
 public:
  explicit BenchInput(PtyBoard& nano) : nano_(nano) {}
  void poll() {
    while (open_) {
      pollfd p{STDIN_FILENO, POLLIN, 0};
      if (::poll(&p, 1, 0) <= 0) return;
      char buf[256];
      const ssize_t n = read(STDIN_FILENO, buf, sizeof buf);
      if (n <= 0) {
        open_ = false;  // end of input: the bench keeps its last values
        return;
      }
      for (ssize_t i = 0; i < n; ++i) {
        if (buf[i] != '\n') {
          if (line_.size() < 200) line_ += buf[i];
          continue;
        }
        ++number_;
        apply(line_);
        line_.clear();
      }
    }
  }

 private:
  void apply(const std::string& text) {
    std::istringstream in(text);
    std::string word, a, b, extra;
    in >> word >> a >> b >> extra;
    auto bad = [&](const std::string& why) {
      std::cerr << "lmsim board: stdin line " << number_ << " '" << text << "': " << why << "; unchanged\n";
    };
    auto number = [](const std::string& t, double lo, double hi, double* v) {
      char* end = nullptr;
      *v = std::strtod(t.c_str(), &end);
      return !t.empty() && end && *end == '\0' && *v >= lo && *v <= hi;
    };
    if (word.empty()) return;
    double l = 0, r = 0;
    if (word == "ir") {
      if (!extra.empty() || !number(a, 0, 5000, &l) || !number(b, 0, 5000, &r)) return bad("expected ir LEFT_MV RIGHT_MV, 0..5000");
      nano_.ir.set_mv(static_cast<uint16_t>(l), static_cast<uint16_t>(r));
    } else if (word == "distance") {
      if (!b.empty()) return bad("expected distance CM or distance none");
      if (a == "none") nano_.set_distance_cm(-1);
      else if (number(a, 2, 400, &l)) nano_.set_distance_cm(l);
      else return bad("expected a distance of 2..400 cm, or none");
    } else if (word == "button") {
      if (!b.empty() || (a != "down" && a != "up")) return bad("expected button down or button up");
      nano_.button.set_down(a == "down");
    } else {
      return bad("unknown command (ir, distance, button)");
    }
    std::cerr << "lmsim board: " << text << "\n";
  }

  PtyBoard& nano_;
  std::string line_;
  int number_ = 0;
  bool open_ = true;
};


int run(const BoardArgs& a) {
  struct stat st;
  if (stat(a.bootloader.c_str(), &st) != 0)
    throw SimError(a.bootloader + ": no bootloader hex (`make avr` builds it from Debian's arduino-core-avr; "
                   "or pass --bootloader)");
  PtyBoard nano(a.bootloader);
  if (!a.flash_file.empty() && stat(a.flash_file.c_str(), &st) == 0) {
    nano.mcu.load_hex(a.flash_file);  // the flash as the last run left it
    std::cerr << "lmsim board: flash from " << a.flash_file << "\n";
  }
  nano.ir.set_mv(static_cast<uint16_t>(a.ir_mv[0]), static_cast<uint16_t>(a.ir_mv[1]));
  nano.set_distance_cm(a.distance_cm);
  BenchInput input(nano);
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
  nano.run(
      [deadline, &input] {
        input.poll();
        return !stop_requested() && (deadline == 0 || wall_clock_us() < deadline);
      },
      opt);

  std::cerr << "lmsim board: stopped after " << std::fixed << std::setprecision(1) << nano.mcu.time_s()
            << " s simulated; port opened " << nano.serial.opens() << " times, " << nano.serial.bytes_to_mcu()
            << " bytes in, " << nano.serial.bytes_to_host() << " out\n";
  for (const std::string& path : {a.dump_flash, a.flash_file}) {
    if (path.empty()) continue;
    std::ofstream f(path);
    if (!f) throw SimError(path + ": cannot write");
    nano.write_flash_hex(f);
    if (!f) throw SimError(path + ": write failed");
    std::cerr << "lmsim board: flash written to " << path << "\n";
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
  sub->add_option("--flash-file", args->flash_file,
                  "keep the flash in FILE (Intel hex): loaded at start if it exists, written at exit")
      ->type_name("FILE");
  sub->add_option("--ir-mv", args->ir_mv, "both IR inputs at start, mV (default 700,700: white floor)")
      ->delimiter(',')
      ->expected(2)
      ->check(CLI::Range(0.0, 5000.0));
  sub->add_option("--distance-cm", args->distance_cm, "what the sonar sees at start, cm (default: no echo)")
      ->check(CLI::Range(2.0, 400.0));
  sub->add_flag("--free-run", args->free_run, "run the application as fast as the host allows (the bootloader "
                                              "is always paced to wall time)");
  return Command{sub, [args] { return run(*args); }};
}

}  // namespace lmsim::cli
