// lmsim replay FILE: a scripted waveform or a recorded telemetry trace.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "sim/error.h"
#include "sim/replay.h"

namespace lmsim::cli {
namespace {

struct ReplayArgs {
  std::string file, out, vcd, serial_log, elf;
  bool no_go = false, expect_match = false;
  double tail_ms = 200;
  int show = 20;
};

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw SimError(path + ": cannot open");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void write_outputs(const ReplayArgs& a, const ReplayResult& r, bool csv_to_stdout) {
  if (!a.out.empty()) {
    std::ofstream f(a.out);
    if (!f) throw SimError(a.out + ": cannot write");
    write_replay_csv(f, r.ticks);
  } else if (csv_to_stdout) {
    write_replay_csv(std::cout, r.ticks);
  }
  if (!a.serial_log.empty()) {
    std::ofstream f(a.serial_log);
    if (!f) throw SimError(a.serial_log + ": cannot write");
    write_serial_log(f, r.serial);
  }
}

int run(const ReplayArgs& a) {
  ReplayOptions opt;
  opt.elf = a.elf;
  opt.go = !a.no_go;
  opt.tail_ms = a.tail_ms;
  opt.vcd_path = a.vcd;
  const std::string text = slurp(a.file);
  if (!looks_like_telemetry_log(text)) {
    const Waveform w = parse_waveform(text, a.file);
    const ReplayResult r = replay_waveform(w, opt);
    write_outputs(a, r, true);
    std::cerr << "lmsim replay: " << w.rows.size() << " waveform rows, " << r.ticks.size() << " firmware ticks\n";
    if (a.expect_match) std::cerr << "lmsim replay: --expect-match applies to recorded traces only; ignored\n";
    return 0;
  }
  const TelemetryLog log = parse_telemetry_log(text, a.file);
  const TraceReplay tr = replay_trace(log, a.file, opt);
  write_outputs(a, tr.result, false);
  for (const auto& w : tr.warnings) std::cerr << "lmsim replay: warning: " << w << "\n";
  const size_t shown_gaps = 10;
  for (size_t i = 0; i < tr.gaps.size() && i < shown_gaps; ++i)
    std::cerr << "lmsim replay: line " << tr.gaps[i].line << ": " << tr.gaps[i].ticks
              << (tr.gaps[i].ticks == 1 ? " row" : " rows")
              << " missing before it (dropped by the firmware, see `drops` in `status`); not compared\n";
  if (tr.gaps.size() > shown_gaps) std::cerr << "lmsim replay: ... " << tr.gaps.size() - shown_gaps << " more gaps\n";
  const size_t differ = tr.compared - tr.matching;
  std::cout << "replay " << a.file << ": " << tr.compared << " ticks compared, " << tr.matching << " match, " << differ
            << " differ";
  if (tr.dropped > 0) std::cout << "; " << tr.dropped << (tr.dropped == 1 ? " row" : " rows") << " missing from the recording";
  std::cout << "\n";
  if (!tr.divergences.empty()) {
    std::cout << std::left << std::setw(7) << "line" << std::setw(10) << "t_ms" << std::setw(9) << "field"
              << std::setw(12) << "recorded" << "simulated\n";
    for (size_t i = 0; i < tr.divergences.size() && static_cast<int>(i) < a.show; ++i) {
      const Divergence& d = tr.divergences[i];
      std::cout << std::left << std::setw(7) << d.line << std::setw(10) << d.t_ms << std::setw(9) << d.field
                << std::setw(12) << d.recorded << d.simulated << "\n";
    }
    if (static_cast<int>(tr.divergences.size()) > a.show)
      std::cout << "... " << tr.divergences.size() - a.show << " more differences\n";
    const Divergence& first = tr.divergences.front();
    std::cout << "first divergence at t=" << first.t_ms << " ms (line " << first.line << ")\n";
  }
  return a.expect_match && differ > 0 ? 1 : 0;
}

}  // namespace

Command add_replay(CLI::App& app) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* sub = app.add_subcommand(
      "replay",
      "run the firmware against a scripted waveform or a recorded trace (no --robot: the file gives the sensors' "
      "readings and no robot is driven)");
  sub->add_option("file", args->file, "waveform CSV (t_ms,ir_left_mv,ir_right_mv,distance_cm[,serial]) "
                                      "or a telemetry log saved from the serial port")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", args->out, "write the per-tick CSV here instead of stdout");
  sub->add_option("--vcd", args->vcd, "write a GTKWave trace of the pins");
  sub->add_option("--serial-log", args->serial_log, "write everything the firmware printed (a replayable trace)");
  sub->add_flag("--no-go", args->no_go, "waveforms: do not send 'go' at t = 0");
  sub->add_option("--tail-ms", args->tail_ms, "waveforms: run this long after the last row")
      ->check(CLI::Range(0.0, 3600000.0));
  sub->add_flag("--expect-match", args->expect_match, "traces: exit 1 if any decision differs");
  sub->add_option("--show", args->show, "traces: list at most this many differences")->check(CLI::Range(0, 100000));
  add_elf_option(sub, &args->elf);
  return Command{sub, [args] { return run(*args); }};
}

}  // namespace lmsim::cli
