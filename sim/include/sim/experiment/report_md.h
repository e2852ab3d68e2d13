// docs/results.md from the results object: every row of the paper's Tables
// IV-VIII beside the twin's value for each configuration, the figures, how
// each number was measured, the seeds and the command, and a discussion of
// every difference (with the measured figures inserted, so the text cannot
// drift from the numbers).
//
//   std::string md = lmsim::experiment::results_markdown(results, "results", true);
#pragma once
#include <string>

#include "sim/experiment/results.h"

namespace lmsim::experiment {

// figure_dir: the figures' directory relative to the report; with_figures
// false (matplotlib missing) leaves the picture links out.
std::string results_markdown(const ExperimentResults& results, const std::string& figure_dir, bool with_figures);

}  // namespace lmsim::experiment
