// What `lmsim experiment` and `lmsim tune` leave behind: the tables (or the
// JSON) on stdout, and with --out DIR: DIR/results.json, the figures drawn by
// sim/plot/plot_results.py into DIR, and the report DIR.md (report_md.h)
// whose pictures link to DIR/ relative to it. `lmsim experiment all --out
// docs/results` thus writes docs/results.md and docs/results/*.png.
//
//   return lmsim::experiment::finish_session(results, "docs/results", false);  // exit status
#pragma once
#include <string>

#include "sim/experiment/results.h"

namespace lmsim::experiment {

// Writes the files; returns the report's path. Throws SimError if DIR cannot be written.
std::string write_results(const std::string& dir, const ExperimentResults& results);

// Prints, writes, and returns the exit status: 0, or 1 if some trial could not run.
int finish_session(const ExperimentResults& results, const std::string& out_dir, bool json);

// This process's command line, as typed (from /proc/self/cmdline), for the report.
std::string own_command_line();

}  // namespace lmsim::experiment
