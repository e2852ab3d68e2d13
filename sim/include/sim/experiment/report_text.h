// The experiments' tables on a terminal: each of the paper's rows beside what
// the twin measured for every configuration, with units in the headers.
//
//   lmsim::experiment::print_results(std::cout, results);   // results.json's object
#pragma once
#include <nlohmann/json.hpp>
#include <ostream>

namespace lmsim::experiment {

void print_results(std::ostream& out, const nlohmann::json& results);
void print_tune(std::ostream& out, const nlohmann::json& tune);

}  // namespace lmsim::experiment
