// The experiments' tables on a terminal: each of the paper's rows beside what
// the twin measured for every configuration, with units in the headers.
//
//   lmsim::experiment::print_results(std::cout, results);   // run_session()'s or load_results()'s
#pragma once
#include <ostream>

#include "sim/experiment/results.h"

namespace lmsim::experiment {

void print_results(std::ostream& out, const ExperimentResults& results);
void print_tune(std::ostream& out, const Tune& tune);

}  // namespace lmsim::experiment
