// lmsim faults: the failure-injection matrix on the twin (docs/faults.md).
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "commands.h"
#include "sim/error.h"
#include "sim/experiment/process_pool.h"
#include "sim/faults/report_md.h"

namespace lmsim::cli {
namespace {

struct FaultsArgs {
  faults::MatrixOptions o;
  std::string config, md;
  bool json = false, quiet = false;
  std::vector<std::string> argv, cells;
};

std::string command_line(const FaultsArgs& a) {
  std::string s = "lmsim faults";
  for (const std::string& w : a.argv) s += " " + w;
  return s;
}

int run(FaultsArgs& a) {
  if (!a.config.empty()) a.o.configs = {a.config};
  for (const std::string& c : a.cells) a.o.only.push_back(faults::parse_cell(c));
  if (!a.md.empty()) {
    std::ofstream probe(a.md, std::ios::app);
    if (!probe) throw SimError(a.md + ": cannot write the report there");
  }
  if (!a.quiet && !a.json) {
    const bool tty = isatty(STDERR_FILENO);
    a.o.on_done = [tty](size_t done, size_t total) {
      if (tty) std::fprintf(stderr, "\r  %zu/%zu cells", done, total);
      else if (done == total || done % 10 == 0) std::fprintf(stderr, "  %zu/%zu cells\n", done, total);
      if (tty && done == total) std::fprintf(stderr, "\n");
    };
  }
  const faults::MatrixResult m = faults::run_matrix(a.o);
  if (a.json) std::cout << faults::matrix_json(m).dump() << "\n";
  else faults::print_table(std::cout, m);
  if (!a.md.empty()) {
    std::ofstream f(a.md);
    faults::write_markdown(f, m, command_line(a));
    if (!f) throw SimError(a.md + ": could not write the report");
    if (!a.json) std::cout << "wrote " << a.md << "\n";
  }
  return 0;
}

}  // namespace

Command add_faults(CLI::App& app) {
  auto a = std::make_shared<FaultsArgs>();
  CLI::App* sub = app.add_subcommand(
      "faults", "failure-injection matrix: sensors, motors, battery, MCU and serial faults in FOLLOW and AVOID");
  sub->add_flag("--quick", a->o.quick, "a subset of the cells (sensor, battery, MCU and serial faults), for the test suite");
  sub->add_option("--cell", a->cells, "run only this cell, UNIT:MODE:DURING (motor_left:stalled:FOLLOW); repeatable");
  sub->add_option("--runs", a->o.runs_dir,
                  "write each cell's run (telemetry.log, path.csv, path.png) under DIR/<config>/<unit>-<mode>-<during>/");
  sub->add_option("--config", a->config, "run one configuration: tuned or paper (default: both)")
      ->check(CLI::IsMember({"tuned", "paper"}));
  a->o.jobs = experiment::default_jobs();
  sub->add_option("--jobs", a->o.jobs, "worker processes (default: all cores)")->check(CLI::Range(1, 256));
  sub->add_option("--seed", a->o.seed, "seed of the faults' random draws")->capture_default_str();
  sub->add_flag("--json", a->json, "print {\"tuned\": [cell, ...], \"paper\": [...]} instead of the table");
  sub->add_option("--out,--md", a->md, "write the Markdown report (docs/faults.md) here");
  sub->add_flag("--quiet", a->quiet, "no progress indication");
  add_elf_option(sub, &a->o.elf);
  sub->preparse_callback([a](size_t) { a->argv.clear(); });
  return Command{sub, [a, sub] {
                   // The command line as given, for the report's header (the ELF path left out: it is the build's).
                   for (const CLI::Option* o : sub->get_options()) {
                     if (o->count() == 0 || o->get_lnames().empty() || o->get_lnames()[0] == "elf" ||
                         o->get_lnames()[0] == "help")
                       continue;
                     std::string w = "--" + o->get_lnames()[0];
                     if (o->get_items_expected() != 0)
                       for (const std::string& r : o->results()) w += " " + r;
                     a->argv.push_back(w);
                   }
                   return run(*a);
                 }};
}

}  // namespace lmsim::cli
