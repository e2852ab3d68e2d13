// Errors the simulator reports to its user: bad files, bad options, a firmware
// that is not an AVR ELF. The message names what and where; lmsim prints it
// and exits with status 2.
#pragma once
#include <stdexcept>
#include <string>

namespace lmsim {

class SimError : public std::runtime_error {
 public:
  explicit SimError(const std::string& what) : std::runtime_error(what) {}
};

// "file:line:column: message"
SimError file_error(const std::string& file, int line, int column, const std::string& message);

}  // namespace lmsim
