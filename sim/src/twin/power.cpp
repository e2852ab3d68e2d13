#include "sim/twin/power.h"

namespace lmsim::twin {

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::Straight: return "following (straight)";
    case Mode::Curve: return "following (curves)";
    case Mode::Avoid: return "obstacle avoidance";
    case Mode::Search: return "search/rotation";
    case Mode::Idle: return "idle";
  }
  return "?";
}

Mode mode_of(lm::RunState state, bool on_curve) {
  switch (state) {
    case lm::RunState::Follow:
    case lm::RunState::Detect: return on_curve ? Mode::Curve : Mode::Straight;
    case lm::RunState::Avoid: return Mode::Avoid;
    case lm::RunState::Recover:
    case lm::RunState::Search:
    case lm::RunState::Cal: return Mode::Search;  // `cal auto` spins most of its time
    case lm::RunState::Tune: return on_curve ? Mode::Curve : Mode::Straight;
    case lm::RunState::Idle: break;
  }
  return Mode::Idle;
}

double ModeTimes::total_s() const {
  double t = 0;
  for (double v : s) t += v;
  return t;
}

double ModeTimes::duty(Mode m) const {
  const double t = total_s();
  return t > 0 ? s[static_cast<int>(m)] / t : 0;
}

double ModeTimes::average_current_ma() const {
  const double t = total_s();
  if (t <= 0) return 0;
  double q = 0;
  for (int i = 0; i < kModes; ++i) q += s[i] * kModeCurrentMa[i];
  return q / t;
}

double runtime_h(double ma) { return ma > 0 ? kBatteryMah / ma : 0; }

}  // namespace lmsim::twin
