#include "sim/faults/observer.h"

#include <cmath>
#include <regex>

#include "sim/board.h"
#include "sim/error.h"
#include "sim/world/geometry.h"

namespace lmsim::faults {
namespace {

double wrapped(double a) { return std::remainder(a, 2 * world::kPi); }

}  // namespace

std::map<std::string, std::string> param_lines(const std::vector<SerialLine>& lines, size_t from, size_t to) {
  static const std::regex kParam(R"(^# ([a-z_0-9]+)=(\S+)( \[[^\]]*\])?\r?$)");
  std::map<std::string, std::string> out;
  std::smatch m;
  for (size_t i = from; i < to && i < lines.size(); ++i)
    if (std::regex_match(lines[i].text, m, kParam)) out[m[1]] = m[2];
  return out;
}

void Observer::step(Board& b, twin::WorldStep& s, std::optional<double> injected) {
  const bool moving = b.bridge.duty_left() > 0 || b.bridge.duty_right() > 0;
  if (b.mcu.resets() != resets_) {
    resets_ = b.mcu.resets();
    if (injected) {
      ++seen_.resets;
      seen_.last_reset_t_s = s.t_s;
    }
  }
  if (!injected) {
    seen_.collisions_before = s.collisions;
    return;
  }
  const double t = s.t_s, t_in = t - *injected;
  const bool detour = s.state == lm::RunState::Avoid || s.state == lm::RunState::Recover;
  if (moving) {
    seen_.last_moving_t_s = t;
    seen_.stopped_in_detour = detour;
  }
  seen_.moving_at_end = moving;
  seen_.collisions_after = s.collisions;
  seen_.end_line_cm = s.line_distance_cm;
  if (detour && s.line_distance_cm > seen_.max_detour_cm) seen_.max_detour_cm = s.line_distance_cm;
  if (!detour && s.line_distance_cm > seen_.max_line_cm) {
    seen_.max_line_cm = s.line_distance_cm;
    seen_.max_line_state = s.state;
  }
  // After a reset the firmware must wait for `go`: its boot takes < 50 ms.
  if (seen_.last_reset_t_s >= 0 && moving && t > seen_.last_reset_t_s + 0.05 && !seen_.drove_after_reset_t_s)
    seen_.drove_after_reset_t_s = t;
  // Circling: the heading against the line's turns by a full turn within the
  // window (SEARCH's spin in place does not count).
  if (t >= next_turn_t_s_) {
    next_turn_t_s_ = t + 0.01;
    const double rel = wrapped(s.heading_rad - s.line_heading_rad);
    if (have_rel_ && s.state != lm::RunState::Search) turn_rad_ += wrapped(rel - last_rel_);
    last_rel_ = rel;
    have_rel_ = true;
    turns_.emplace_back(t, turn_rad_);
    size_t i = 0;
    while (i < turns_.size() && turns_[i].first < t - kCircleWindowS) ++i;
    turns_.erase(turns_.begin(), turns_.begin() + static_cast<long>(i));
    if (!seen_.circled_t_s && std::fabs(turn_rad_ - turns_.front().second) > 2 * world::kPi) seen_.circled_t_s = t;
  }
  const double quiet_since = std::max(seen_.last_moving_t_s, std::max(*injected, seen_.last_reset_t_s));
  if (!moving && t - quiet_since > kQuietS) s.end = true;
  if (t_in > kMaxWatchS) s.end = true;
}

void Observer::end(Board& b) {
  try {
    b.uart.send("");  // ends a line a flood left half-typed
    b.run_ms(50);
    seen_.status = b.command("status");
    static const std::regex kMiss(R"( miss=(\d+))");
    std::smatch m;
    if (std::regex_search(seen_.status, m, kMiss)) seen_.ticks_missed = std::stol(m[1]);
    const size_t from = b.uart.lines().size();
    b.command("params");
    b.run_ms(400);
    seen_.params_after = param_lines(b.uart.lines(), from, b.uart.lines().size());
    seen_.answered = !seen_.params_after.empty();
  } catch (const SimError&) {
    seen_.answered = false;
  }
  seen_.eeprom_after = b.mcu.eeprom();
}

}  // namespace lmsim::faults
