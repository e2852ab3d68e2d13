// `lmsim bench`: what the firmware costs and how fast it reacts, measured on
// the real ELF in simulation.
//  - work per control tick: cycles between the busy LED's edges (D13), mean
//    and worst, as % of the tick; and the whole CPU's awake share (ISRs too);
//  - obstacle latency: an obstacle appears at 15 cm at spread phases; time to
//    the first brake command, against the floor set by the ping period and the
//    debounce: (N - 1) * ping + echo + ADC burst;
//  - simulation speed: simulated seconds per wall second while following a line;
//  - stack high-water mark and free RAM: the firmware's own count of painted
//    bytes never touched (`status` stack=N) against the end of .bss (__heap_start).
#pragma once
#include <stdint.h>

#include <ostream>
#include <string>

namespace lmsim {

struct BenchOptions {
  std::string elf;
  double seconds = 20;
  int latency_trials = 20;
  int ping_ms = 0;  // 0: the firmware's own (tuned 30 ms)
};

struct BenchReport {
  int tick_ms = 0;  // the firmware's, read with `get`
  int ping_ms = 0;
  // work per tick while following, telemetry off / on
  uint64_t ticks = 0;
  double work_mean_cycles = 0, work_max_cycles = 0;
  double stream_mean_cycles = 0, stream_max_cycles = 0;
  double load_mean_pct = 0, load_max_pct = 0, stream_load_max_pct = 0;
  double awake_pct = 0, stream_awake_pct = 0;
  // obstacle latency
  int latency_trials = 0;
  int samples_to_avoid = 0;  // near pings from the first to AVOID: detect + confirm
  double latency_mean_ms = 0, latency_min_ms = 0, latency_max_ms = 0;
  double latency_floor_ms = 0;
  // speed
  double realtime_factor = 0;
  // memory
  uint32_t static_ram_bytes = 0, stack_used_bytes = 0, free_ram_bytes = 0;
  std::string firmware_status;  // the firmware's own `status` line
};

BenchReport run_bench(const BenchOptions& opt);
void print_bench_table(std::ostream& out, const BenchReport& r);
std::string bench_json(const BenchReport& r);

}  // namespace lmsim
