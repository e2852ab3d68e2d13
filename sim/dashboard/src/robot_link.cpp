#include "dashboard/robot_link.h"

#include <chrono>

namespace lmsim::dashboard {

int64_t wall_ms_now() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace lmsim::dashboard
