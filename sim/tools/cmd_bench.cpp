// lmsim bench: firmware timing, obstacle latency, simulation speed, stack.
#include <iostream>

#include "commands.h"
#include "sim/bench.h"

namespace lmsim::cli {

Command add_bench(CLI::App& app) {
  auto opt = std::make_shared<BenchOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand("bench", "measure the firmware: cycles per tick, detection latency, speed, stack");
  sub->add_flag("--json", *json, "print one JSON object instead of the table");
  sub->add_option("--seconds", opt->seconds, "simulated seconds of line following to measure")
      ->check(CLI::Range(1.0, 600.0));
  sub->add_option("--latency-trials", opt->latency_trials, "obstacle appearances for the latency figure")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--ping-ms", opt->ping_ms, "ping period to configure (default: the firmware's own)")->check(CLI::Range(20, 1000));
  add_elf_option(sub, &opt->elf);
  return Command{sub, [opt, json] {
                   const BenchReport r = run_bench(*opt);
                   if (*json) std::cout << bench_json(r) << "\n";
                   else print_bench_table(std::cout, r);
                   return 0;
                 }};
}

}  // namespace lmsim::cli
