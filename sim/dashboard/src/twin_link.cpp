#include "dashboard/twin_link.h"

#include "sim/board.h"
#include "sim/world/track.h"

namespace lmsim::dashboard {
namespace {
constexpr double kStepMs = 5;  // simulated per run_ms: lines are collected this often
constexpr size_t kKeepLines = 2000;
}  // namespace

TwinLink::TwinLink(const twin::TwinOptions& opt, double speed)
    : twin_(opt), robot_name_(opt.robot.name), speed_(speed) {}

std::string TwinLink::describe() const {
  return "twin: track " + twin_.track().name() + ", robot " + robot_name_;
}

void TwinLink::take_lines(std::vector<LinkLine>* out) {
  const std::vector<SerialLine>& lines = twin_.board().uart.lines();
  const int64_t now = wall_ms_now();
  for (; next_line_ < lines.size(); ++next_line_) out->push_back(LinkLine{now, lines[next_line_].text});
  if (lines.size() > kKeepLines) {  // nothing else reads them: keep memory flat over hours
    twin_.board().uart.clear();
    next_line_ = 0;
  }
}

void TwinLink::pump(int64_t slice_us, std::vector<LinkLine>* out) {
  const uint64_t until = sim_us_ + static_cast<uint64_t>(static_cast<double>(slice_us) * speed_);
  while (sim_us_ < until) {
    twin_.run_ms(kStepMs);
    sim_us_ += static_cast<uint64_t>(kStepMs * 1000);
    take_lines(out);
    pacer_.pace(static_cast<uint64_t>(static_cast<double>(sim_us_) / speed_));
  }
}

void TwinLink::send(const std::string& line) { twin_.board().uart.send(line); }

}  // namespace lmsim::dashboard
