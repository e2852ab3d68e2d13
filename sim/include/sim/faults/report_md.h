// docs/faults.md: the matrix as Markdown tables, one per configuration, with a
// header that says how it was made and what the outcomes mean; and the same
// as a plain-text table for the terminal.
//
//   lmsim::faults::write_markdown(out, matrix, "lmsim faults --out docs/faults.md");
//   lmsim::faults::print_table(std::cout, matrix);
#pragma once
#include <ostream>
#include <string>

#include "sim/faults/matrix.h"

namespace lmsim::faults {

struct Counts {
  int completed = 0, stopped = 0, unsafe = 0;
};
Counts count(const std::vector<CellResult>& cells);

void write_markdown(std::ostream& out, const MatrixResult& m, const std::string& command_line);
void print_table(std::ostream& out, const MatrixResult& m);

}  // namespace lmsim::faults
