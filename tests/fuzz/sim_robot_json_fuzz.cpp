// libFuzzer: the robot JSON reader (sim/world/robot_spec.h). Built only once
// that header exists (tests/fuzz/CMakeLists.txt).
//
// Checked: every refusal is a SimError naming the source; nothing else
// escapes, and nothing crashes, leaks or hangs on any input.
#include <stddef.h>
#include <stdint.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim/error.h"
#include "sim/world/robot_spec.h"

namespace lmsim::world {}
using namespace lmsim;
using namespace lmsim::world;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto robot = parse_robot_json(text, "fuzz");
    (void)robot;
  } catch (const SimError& e) {
    if (std::string(e.what()).rfind("fuzz", 0) != 0) {
      std::fprintf(stderr, "sim_robot_json_fuzz: message does not name the file: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
