// Watches a twin run after a fault went in (injector.h): what the robot did
// and whether the firmware kept its settings and its ticks. It also ends the
// run once the motors have been off for kQuietS (after the last reset too),
// and at the end asks the firmware for `status` (miss=) and `params`.
//
//   lmsim::faults::Observer obs;
//   opt.hooks.step = [&](lmsim::Board& b, lmsim::twin::WorldStep& s) { inj.step(b, s); obs.step(b, s, inj.injected_t_s()); };
//   opt.hooks.end = [&](lmsim::Board& b) { obs.end(b); };
//   obs.seen().max_line_cm ...
#pragma once
#include <stdint.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/twin/twin.h"

namespace lmsim::faults {

constexpr double kQuietS = 3;        // motors off this long: the run ends
constexpr double kMaxWatchS = 120;   // after injection, at most
constexpr double kCircleWindowS = 3; // a full turn against the line within this: circling

struct Seen {
  double max_line_cm = 0;              // chassis centre to the line, after injection, while it should be
                                       // at the line (not in AVOID or RECOVER, which leave it on purpose)
  lm::RunState max_line_state{};       // the state then
  double end_line_cm = 0;              // at the end
  double max_detour_cm = 0;            // the farthest in AVOID or RECOVER
  bool stopped_in_detour = false;      // the motors last ran in AVOID or RECOVER
  int collisions_before = 0, collisions_after = 0;
  std::optional<double> circled_t_s;   // first full turn within kCircleWindowS (not in SEARCH)
  double last_moving_t_s = -1;         // a PWM above 0 (the firmware's output)
  bool moving_at_end = false;
  int resets = 0;                      // all resets, after injection
  double last_reset_t_s = -1;
  std::optional<double> drove_after_reset_t_s;  // a PWM above 0 after a reset (without `go`)
  bool answered = false;               // status and params answered at the end
  std::string status;                  // the `status` reply
  long ticks_missed = -1;              // its miss=
  std::map<std::string, std::string> params_after;
  std::vector<uint8_t> eeprom_after;
};

class Observer {
 public:
  void step(Board& b, twin::WorldStep& s, std::optional<double> injected_t_s);
  void end(Board& b);
  const Seen& seen() const { return seen_; }

 private:
  Seen seen_;
  int resets_ = 0;
  double turn_rad_ = 0, last_rel_ = 0;         // heading against the line, unwrapped
  bool have_rel_ = false;
  std::vector<std::pair<double, double>> turns_;  // (t_s, turn_rad_) every 10 ms
  double next_turn_t_s_ = 0;
};

// "# kp=120" lines (also "# kp=120 [0..5000]" from `params`): name -> value.
std::map<std::string, std::string> param_lines(const std::vector<SerialLine>& lines, size_t from, size_t to);

}  // namespace lmsim::faults
