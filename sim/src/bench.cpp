#include "sim/bench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <nlohmann/json.hpp>

#include "sim/board.h"
#include "sim/elf_symbols.h"
#include "sim/error.h"

namespace lmsim {
namespace {

constexpr uint16_t kWhiteMv = 700;
constexpr uint16_t kEdgeMv = 1700;

double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// "stack=N" in the firmware's `status` reply: painted bytes it never touched.
std::optional<uint32_t> status_stack_unused(const std::string& status) {
  const size_t at = status.find(" stack=");
  if (at == std::string::npos) return std::nullopt;
  const char* digits = status.c_str() + at + 7;
  if (*digits < '0' || *digits > '9') return std::nullopt;
  return static_cast<uint32_t>(std::strtoul(digits, nullptr, 10));
}

}  // namespace

BenchReport run_bench(const BenchOptions& opt) {
  BenchReport r;
  Hcsr04::Response echo;
  echo.kind = Hcsr04::Response::Kind::Distance;
  echo.value = 150;
  Board b(opt.elf, [&echo] { return echo; });
  double brake_at = -1;
  b.bridge.on_change([&](uint64_t cycle, const WheelCommand& c) {
    if (brake_at < 0 && c.brake_left && c.brake_right) brake_at = static_cast<double>(cycle) / 16000.0;
  });
  b.boot();
  if (opt.ping_ms > 0) b.command("set ping_ms " + std::to_string(opt.ping_ms));
  r.ping_ms = b.get_int("ping_ms");
  r.tick_ms = b.get_int("tick_ms");
  r.samples_to_avoid = b.get_int("detect") + b.get_int("confirm");
  b.ir.set_mv(kEdgeMv, kWhiteMv);
  b.command("go");
  b.run_ms(500);

  // Work per tick and speed, telemetry off.
  b.busy.reset_stats();
  const uint64_t c0 = b.mcu.cycle(), s0 = b.mcu.sleep_cycles();
  const double w0 = wall_s();
  b.run_ms(opt.seconds * 1000);
  const double wall = wall_s() - w0;
  r.realtime_factor = wall > 0 ? opt.seconds / wall : 0;
  const WorkStats quiet = b.busy.stats();
  r.ticks = quiet.ticks;
  r.work_mean_cycles = quiet.mean_cycles();
  r.work_max_cycles = static_cast<double>(quiet.max_cycles);
  r.awake_pct = 100.0 * (1.0 - static_cast<double>(b.mcu.sleep_cycles() - s0) / (b.mcu.cycle() - c0));
  const double tick_cycles = r.tick_ms * 16000.0;
  r.load_mean_pct = 100.0 * r.work_mean_cycles / tick_cycles;
  r.load_max_pct = 100.0 * r.work_max_cycles / tick_cycles;

  // The same with telemetry streaming.
  b.start_streaming();
  b.run_ms(300);
  b.busy.reset_stats();
  const uint64_t c1 = b.mcu.cycle(), s1 = b.mcu.sleep_cycles();
  b.run_ms(std::max(2.0, opt.seconds / 2) * 1000);
  const WorkStats loud = b.busy.stats();
  r.stream_mean_cycles = loud.mean_cycles();
  r.stream_max_cycles = static_cast<double>(loud.max_cycles);
  r.stream_load_max_pct = 100.0 * r.stream_max_cycles / tick_cycles;
  r.stream_awake_pct = 100.0 * (1.0 - static_cast<double>(b.mcu.sleep_cycles() - s1) / (b.mcu.cycle() - c1));
  b.uart.send("stream off");
  b.run_ms(200);

  // Obstacle latency at phases spread over one ping period.
  std::vector<double> lat;
  for (int i = 0; i < opt.latency_trials; ++i) {
    echo.value = 150;
    b.command("stop");
    b.command("go");
    b.run_ms(400 + static_cast<double>(r.ping_ms) * i / opt.latency_trials);
    brake_at = -1;
    const double t_appear = b.mcu.time_s() * 1000;
    echo.value = 15;
    for (int k = 0; k < 2000 && brake_at < 0; ++k) b.run_ms(1);
    if (brake_at < 0) throw SimError("bench: the firmware never braked for an obstacle at 15 cm");
    lat.push_back(brake_at - t_appear);
  }
  echo.value = 150;
  b.command("stop");
  r.latency_trials = opt.latency_trials;
  double sum = 0;
  for (double v : lat) sum += v;
  r.latency_mean_ms = sum / lat.size();
  r.latency_min_ms = *std::min_element(lat.begin(), lat.end());
  r.latency_max_ms = *std::max_element(lat.begin(), lat.end());
  // Floor, at the best phase: the last near sample's ping starts
  // samples_to_avoid - 1 ping periods after the first, its echo takes the
  // module's delay plus the round trip, the next tick consumes it, and the ADC
  // burst (~1 ms) precedes the motor write. With equal periods pings start on
  // the tick itself, so each sample waits for the following tick.
  const double echo_ms = (Hcsr04::kEchoDelayUs + 2 * 0.15 / Hcsr04::speed_of_sound_m_s(20) * 1e6) / 1000.0;
  r.latency_floor_ms = opt.ping_ms == r.tick_ms ? r.samples_to_avoid * r.tick_ms + 1.1
                                                : (r.samples_to_avoid - 1) * r.ping_ms + echo_ms + 1.1;

  // Memory: the firmware counts the painted SRAM between the end of .bss and
  // the deepest stack use itself (`status` stack=N); the ELF's __heap_start says
  // where .bss ends. Taking the count from the firmware, not from the SRAM with
  // a copy of its paint byte, keeps the bench right if the paint ever changes.
  r.firmware_status = b.command("status");
  const std::optional<uint32_t> heap = elf_symbol(opt.elf, "__heap_start");
  const std::optional<uint32_t> unused = status_stack_unused(r.firmware_status);
  if (heap && unused) {
    const uint32_t start = *heap & 0xFFFF;  // data-space address (the ELF adds 0x800000)
    r.static_ram_bytes = start - 0x100;
    r.stack_used_bytes = (b.mcu.ram_end() + 1 - start) - *unused;
    r.free_ram_bytes = *unused;
  }
  return r;
}

void print_bench_table(std::ostream& out, const BenchReport& r) {
  char buf[256];
  auto row = [&](const char* name, const std::string& value) {
    std::snprintf(buf, sizeof buf, "  %-44s %s\n", name, value.c_str());
    out << buf;
  };
  auto fmt = [&](const char* f, double a, double b = 0, double c = 0) {
    std::snprintf(buf, sizeof buf, f, a, b, c);
    return std::string(buf);
  };
  out << "LineMaster firmware bench (tick " << r.tick_ms << " ms, ping " << r.ping_ms << " ms)\n";
  // The time the busy LED (D13) is high: the CPU's work in a tick, without the
  // ~1 ms the ADC burst sleeps. `status`'s work=last/worst us spans the whole
  // tick with hal::micros(), the burst included: about this + 1040 us.
  row("work per tick, mean / worst [cycles]", fmt("%.0f / %.0f", r.work_mean_cycles, r.work_max_cycles) +
                                                   fmt(" = %.0f / %.0f us", r.work_mean_cycles / 16, r.work_max_cycles / 16) +
                                                   fmt("  (%.2f %% / %.2f %% of the tick)", r.load_mean_pct, r.load_max_pct));
  row("  basis", "D13 high: CPU work, not the ADC burst's ~1040 us of sleep that status's work= includes");
  row("  with telemetry streaming [cycles]", fmt("%.0f / %.0f", r.stream_mean_cycles, r.stream_max_cycles) +
                                                 fmt("  (worst %.2f %% of the tick)", r.stream_load_max_pct));
  row("CPU awake, ISRs included [%]", fmt("%.2f (streaming %.2f)", r.awake_pct, r.stream_awake_pct));
  row("obstacle at 15 cm -> brake, mean [ms]", fmt("%.1f  (min %.1f, max %.1f", r.latency_mean_ms, r.latency_min_ms,
                                                  r.latency_max_ms) + fmt(", %.0f trials)", r.latency_trials));
  const std::string n = std::to_string(r.samples_to_avoid);
  row(r.ping_ms == r.tick_ms ? ("  floor: " + n + " ticks + ADC burst [ms]").c_str()
                             : ("  floor: " + std::to_string(r.samples_to_avoid - 1) + (r.samples_to_avoid == 2 ? " ping" : " pings") +
                                " + echo + ADC burst [ms]").c_str(),
      fmt("%.1f", r.latency_floor_ms));
  row("simulation speed [x real time]", fmt("%.1f", r.realtime_factor));
  row("static RAM (.data + .bss) [bytes]", std::to_string(r.static_ram_bytes));
  row("stack high-water mark [bytes]", std::to_string(r.stack_used_bytes));
  row("free RAM never touched [bytes]", std::to_string(r.free_ram_bytes));
  row("firmware's status", r.firmware_status);
}

std::string bench_json(const BenchReport& r) {
  nlohmann::json j = {
      {"tick_ms", r.tick_ms},
      {"ping_ms", r.ping_ms},
      {"ticks", r.ticks},
      {"work_cycles", {{"mean", r.work_mean_cycles}, {"max", r.work_max_cycles}}},
      {"work_cycles_streaming", {{"mean", r.stream_mean_cycles}, {"max", r.stream_max_cycles}}},
      {"load_pct", {{"mean", r.load_mean_pct}, {"max", r.load_max_pct}, {"max_streaming", r.stream_load_max_pct}}},
      {"awake_pct", {{"quiet", r.awake_pct}, {"streaming", r.stream_awake_pct}}},
      {"obstacle_latency_ms",
       {{"mean", r.latency_mean_ms}, {"min", r.latency_min_ms}, {"max", r.latency_max_ms}, {"floor", r.latency_floor_ms},
        {"trials", r.latency_trials}}},
      {"realtime_factor", r.realtime_factor},
      {"ram_bytes", {{"static", r.static_ram_bytes}, {"stack_used", r.stack_used_bytes}, {"free", r.free_ram_bytes}}},
      {"firmware_status", r.firmware_status},
  };
  return j.dump();
}

}  // namespace lmsim
