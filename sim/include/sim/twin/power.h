// Battery estimate from the time spent in each operating mode, with the
// paper's measured currents (Table VIII): following a straight 380 mA, a
// curve 450 mA, obstacle avoidance 520 mA, search/rotation 480 mA, idle 85 mA;
// 2200 mAh pack.
//
//   lmsim::twin::ModeTimes t;
//   t.add(lmsim::twin::Mode::Straight, 0.05);
//   double ma = t.average_current_ma();        // weighted by time
//   double h = lmsim::twin::runtime_h(ma);     // 2200 mAh / ma
#pragma once
#include <array>

#include "contract/states.h"

namespace lmsim::twin {

enum class Mode { Straight = 0, Curve, Avoid, Search, Idle };
constexpr int kModes = 5;
constexpr std::array<double, kModes> kModeCurrentMa = {380, 450, 520, 480, 85};
constexpr double kBatteryMah = 2200;

const char* mode_name(Mode m);

// The paper's modes for a firmware state on a stretch of track.
Mode mode_of(lm::RunState state, bool on_curve);

struct ModeTimes {
  std::array<double, kModes> s{};
  void add(Mode m, double seconds) { s[static_cast<int>(m)] += seconds; }
  double total_s() const;
  double duty(Mode m) const;  // fraction of the total
  double average_current_ma() const;
};

double runtime_h(double average_current_ma);

}  // namespace lmsim::twin
