#include "commands.h"

#include <unistd.h>

#include <signal.h>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "sim/error.h"

namespace lmsim::cli {

std::string default_elf() {
  if (const char* env = std::getenv("LMSIM_ELF")) return env;
  // build/host/bin/lmsim -> build/avr/bin/linemaster.elf, wherever the tree is
  char self[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    self[n] = '\0';
    std::string p(self);
    const size_t cut = p.rfind("/host/bin/");
    if (cut != std::string::npos) return p.substr(0, cut) + "/avr/bin/linemaster.elf";
  }
  return "build/avr/bin/linemaster.elf";
}

void add_elf_option(CLI::App* sub, std::string* elf) {
  *elf = default_elf();
  sub->add_option("--elf", *elf, "firmware ELF to run (default: the AVR build's, or $LMSIM_ELF)");
}

std::string default_bootloader() {
  const std::string elf = default_elf();
  const size_t slash = elf.rfind('/');
  return (slash == std::string::npos ? std::string() : elf.substr(0, slash + 1)) + "optiboot_atmega328.hex";
}

void prepare_out_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw SimError(dir + ": cannot create the output folder (" + ec.message() + ")");
  if (!std::filesystem::is_directory(dir)) throw SimError(dir + ": not a folder; --out needs one");
  const std::string probe = dir + "/.lmsim-write-test";
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) throw SimError(dir + ": cannot write in the output folder (" + std::strerror(errno) + ")");
  std::fclose(f);
  std::remove(probe.c_str());
}

std::vector<Command> all_commands(CLI::App& app) {
  std::vector<Command> c;
  c.push_back(add_replay(app));
  c.push_back(add_bench(app));
  c.push_back(add_board(app));
  c.push_back(add_run(app));
  c.push_back(add_experiment(app));
  c.push_back(add_tune(app));
  c.push_back(add_dashboard(app));
  c.push_back(add_faults(app));
  c.push_back(add_soak(app));
  return c;
}

namespace {
volatile sig_atomic_t g_stop = 0;
void request_stop(int /*signal*/) { g_stop = 1; }
}  // namespace

void catch_stop_signals() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = request_stop;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);
}

bool stop_requested() { return g_stop != 0; }

}  // namespace lmsim::cli
