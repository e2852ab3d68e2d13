#include "sim/experiment/output.h"

#include <sys/stat.h>

#include <cerrno>
#include <fstream>
#include <iostream>
#include <sstream>

#include "sim/error.h"
#include "sim/experiment/report_md.h"
#include "sim/experiment/report_text.h"
#include "sim/twin/report.h"

namespace lmsim::experiment {
namespace {

void make_dirs(const std::string& dir) {
  for (size_t i = 1; i <= dir.size(); ++i) {
    if (i < dir.size() && dir[i] != '/') continue;
    const std::string part = dir.substr(0, i);
    if (mkdir(part.c_str(), 0755) != 0 && errno != EEXIST) throw SimError(part + ": cannot create the directory");
  }
}

}  // namespace

std::string own_command_line() {
  std::ifstream f("/proc/self/cmdline", std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::string out;
  bool first = true;
  std::istringstream words(all);
  std::string w;
  while (std::getline(words, w, '\0')) {
    if (first) w = w.substr(w.find_last_of('/') + 1);  // the program's name, not its path
    out += (first ? "" : " ") + w;
    first = false;
  }
  return out;
}

std::string write_results(const std::string& dir_in, const ExperimentResults& results) {
  std::string dir = dir_in;
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  make_dirs(dir);
  {
    std::ofstream f(dir + "/results.json");
    if (!f) throw SimError(dir + "/results.json: cannot write");
    f << results_to_json(results).dump(1) << "\n";
  }
  const bool drawn = twin::run_plot_script("plot_results.py", "'" + dir + "'");
  const std::string md = dir + ".md";
  const std::string rel = dir.substr(dir.find_last_of('/') + 1);
  std::ofstream f(md);
  if (!f) throw SimError(md + ": cannot write");
  f << results_markdown(results, rel, drawn);
  return md;
}

int finish_session(const ExperimentResults& results, const std::string& out_dir, bool json) {
  if (json) std::cout << results_to_json(results).dump() << "\n";
  else print_results(std::cout, results);
  if (!out_dir.empty()) {
    const std::string md = write_results(out_dir, results);
    if (!json) std::cout << "\n  wrote " << out_dir << "/results.json, the figures in " << out_dir << "/, and " << md
                         << "\n";
  }
  const Meta& meta = results.meta;
  const size_t failed = meta.run.trials_failed + (meta.tune_run ? meta.tune_run->trials_failed : 0);
  if (!json)
    std::cout << "  " << meta.run.trials_run << " trials, " << static_cast<long>(meta.run.simulated_s)
              << " s simulated, wall time " << static_cast<long>(meta.wall_time_s + 0.5) << " s on " << meta.jobs
              << " processes\n";
  if (failed > 0) {
    std::cerr << "lmsim: " << failed << " trials could not run; the first reasons:\n";
    for (const std::string& f : meta.run.failures) std::cerr << "  " << f << "\n";
    if (meta.tune_run)
      for (const std::string& f : meta.tune_run->failures) std::cerr << "  " << f << "\n";
    return 1;
  }
  return 0;
}

}  // namespace lmsim::experiment
