// lmsim dashboard: a page in the browser for tuning a robot, real or
// simulated (sim/dashboard/: the session, the links, the server, the page).
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <iostream>
#include <thread>

#include "commands.h"
#include "dashboard/board_link.h"
#include "dashboard/hub.h"
#include "dashboard/serial_link.h"
#include "dashboard/server.h"
#include "dashboard/session.h"
#include "dashboard/twin_link.h"
#include "sim/error.h"
#include "sim/world/robot_spec.h"
#include "sim/world/track.h"

namespace lmsim::cli {
namespace {

struct DashboardArgs {
  std::string listen = "127.0.0.1:8080";
  std::string port;  // --port DEVICE
  bool twin = false, board = false;
  twin::TwinOptions twin_opt;
  std::string robot;
  double speed = 1;
  std::string bootloader, flash_file;
  std::string record, record_dir = ".";
  double exit_after_s = 0;
};

// "HOST:PORT" -> host, port; throws SimError naming what is wrong.
std::pair<std::string, int> parse_listen(const std::string& s) {
  const size_t colon = s.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == s.size())
    throw SimError("--listen " + s + ": expected HOST:PORT, e.g. 127.0.0.1:8080");
  const std::string host = s.substr(0, colon), port = s.substr(colon + 1);
  char* end = nullptr;
  const long p = std::strtol(port.c_str(), &end, 10);
  if (*end != '\0' || p < 0 || p > 65535) throw SimError("--listen " + s + ": port '" + port + "' is not 0..65535");
  return {host, static_cast<int>(p)};
}

std::string hex_beside(const std::string& elf) {
  const size_t dot = elf.rfind(".elf");
  return dot == std::string::npos ? elf + ".hex" : elf.substr(0, dot) + ".hex";
}

std::unique_ptr<dashboard::RobotLink> make_link(DashboardArgs& a) {
  if (a.twin) {
    if (!a.robot.empty()) a.twin_opt.robot = world::load_robot_file(a.robot);
    std::cerr << "lmsim dashboard: preparing the twin (boot, calibration) ...\n";
    return std::make_unique<dashboard::TwinLink>(a.twin_opt, a.speed);
  }
  if (a.board) {
    dashboard::BoardLinkOptions o;
    o.bootloader_hex = a.bootloader.empty() ? default_bootloader() : a.bootloader;
    o.program_hex = hex_beside(a.twin_opt.elf);
    o.flash_file = a.flash_file;
    return std::make_unique<dashboard::BoardLink>(o);
  }
  return std::make_unique<dashboard::SerialLink>(a.port);
}

int run(DashboardArgs& a) {
  if (static_cast<int>(a.twin) + static_cast<int>(a.board) + static_cast<int>(!a.port.empty()) != 1)
    throw SimError("lmsim dashboard: say which robot: --port DEVICE (a real one), --twin or --board");
  const auto [host, port] = parse_listen(a.listen);
  dashboard::Hub hub;
  dashboard::SessionOptions so;
  so.record_dir = a.record_dir;
  so.record_file = a.record;
  dashboard::Session session(make_link(a), hub, so);
  dashboard::Server server(session, hub);
  const int bound = server.bind(host, port);
  catch_stop_signals();
  std::atomic<bool> stop{false};
  std::thread pump([&] {
    try {
      session.run(stop);
    } catch (const std::exception& e) {
      std::cerr << "lmsim dashboard: the robot's link stopped: " << e.what() << "\n";
      hub.publish(nlohmann::json{{"k", "line"}, {"t", dashboard::wall_ms_now()},
                                 {"text", std::string("# dashboard: the link stopped: ") + e.what()}}
                      .dump());
    }
  });
  std::thread http([&] { server.listen(); });
  std::cout << "http://" << host << ":" << bound << "/" << std::endl;
  std::cerr << "lmsim dashboard: " << session.kind() << ", open http://" << host << ":" << bound
            << "/ in a browser (Ctrl-C to stop)\n";
  const auto t0 = std::chrono::steady_clock::now();
  while (!stop_requested() &&
         (a.exit_after_s <= 0 || std::chrono::steady_clock::now() - t0 < std::chrono::duration<double>(a.exit_after_s)))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  stop = true;
  pump.join();
  const nlohmann::json rec = session.record(false);
  if (rec["ok"].get<bool>())
    std::cerr << "lmsim dashboard: recorded " << rec["rows"] << " rows to " << rec["path"].get<std::string>() << "\n";
  hub.close();
  server.stop();
  http.join();
  return 0;
}

}  // namespace

Command add_dashboard(CLI::App& app) {
  auto a = std::make_shared<DashboardArgs>();
  CLI::App* sub = app.add_subcommand("dashboard", "a live page in the browser for tuning a robot, real or simulated");
  sub->add_option("--listen", a->listen, "HOST:PORT to serve the page on (loopback only by default; port 0: any free)")
      ->capture_default_str();
  CLI::Option* port =
      sub->add_option("--port", a->port, "the real robot's serial port (/dev/ttyUSB0, /dev/ttyACM0, lmsim board's pty)")
          ->type_name("DEVICE");
  CLI::Option* twin = sub->add_flag("--twin", a->twin, "the simulated robot (the digital twin), driving at wall-clock pace");
  CLI::Option* board =
      sub->add_flag("--board", a->board, "a bench board (lmsim board) in this process, its inputs set from the page");
  twin->excludes(port)->excludes(board);
  board->excludes(port);
  sub->add_option("--track", a->twin_opt.track, "--twin: built-in track or a JSON file")->capture_default_str();
  sub->add_option("--robot", a->robot, "--twin: robot file (keys in docs/twin.md)");
  sub->add_option("--config", a->twin_opt.config, "--twin: tuned, paper or a JSON file")->capture_default_str();
  sub->add_option("--seed", a->twin_opt.seed, "--twin: noise seed")->capture_default_str();
  sub->add_option("--speed", a->speed, "--twin: this many times faster than wall-clock time")
      ->check(CLI::Range(0.1, 20.0))
      ->capture_default_str();
  sub->add_option("--bootloader", a->bootloader, "--board: Optiboot hex (default: beside the firmware ELF)")
      ->type_name("HEX");
  sub->add_option("--flash-file", a->flash_file,
                  "--board: the flash in FILE (Intel hex, as lmsim board --flash-file and make flash left it); "
                  "without it, the firmware's own hex")
      ->type_name("FILE");
  sub->add_option("--record", a->record, "record from the start to FILE (lmsim replay reads it)")->type_name("FILE");
  sub->add_option("--record-dir", a->record_dir, "where the page's Record button writes")->capture_default_str();
  sub->add_option("--exit-after-s", a->exit_after_s, "stop after this many wall-clock seconds (0: at Ctrl-C)")
      ->check(CLI::Range(0.0, 1e7));
  add_elf_option(sub, &a->twin_opt.elf);
  return Command{sub, [a] { return run(*a); }};
}

}  // namespace lmsim::cli
