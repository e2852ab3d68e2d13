#include "core/config.h"

// Only for the test firmware linemaster_variant.elf (firmware/CMakeLists.txt),
// which checks that lmsim reports the defaults of the ELF it runs.
#ifndef LM_TUNED_OBSTACLE_MM
#define LM_TUNED_OBSTACLE_MM 250
#endif

namespace lm {

Config paper_config() {
  Config c{};
  c.tick_ms = 50;
  c.ping_period_ms = 50;
  c.samples_per_tick = 1;
  c.line_mode = LineMode::Binary;
  c.steer_toward = 0;
  c.lost_samples = 10;
  c.controller = ControllerKind::Pid;
  c.kp_milli = 4800;
  c.ki_milli = 22000;
  c.kd_milli = 180;
  c.integral_limit_milli = 50000;
  c.conditional_integration = 0;
  c.base_pwm = 150;
  c.onoff_pwm = 60;
  c.turn_slowdown_pct = 0;
  c.obstacle_mm = 200;
  c.detect_samples = 3;
  c.confirm_samples = 2;
  c.echo_forgive = 0;
  c.temperature_dc = 200;
  c.avoid_stop_ms = 1000;
  c.avoid_reverse_ms = 500;
  c.avoid_turn_ms = 1000;
  c.avoid_forward_ms = 400;
  c.avoid_return_ms = 0;
  c.avoid_pass_ms = 0;
  c.avoid_pwm = 100;
  c.avoid_turn_pwm = 54;  // ~90 degrees in 1 s, spinning on the 14 cm wheel track (docs/twin.md)
  c.recover_ms = 5000;
  c.recover_start_radius_mm = 50;
  c.recover_radius_mm = 300;
  c.recover_pwm = 100;
  c.recover_turn = TurnDir::Right;
  c.wheel_track_mm = 140;
  c.search_pwm = 100;
  c.search_turn = TurnDir::LastSeen;
  c.search_timeout_ms = 0;
  return c;
}

// Every difference from paper_config() is listed, with the figure behind it,
// in docs/configurations.md.
Config tuned_config() {
  Config c = paper_config();
  c.samples_per_tick = 5;         // 5-sample median within the tick: no 100 ms filter lag
  c.line_mode = LineMode::Weighted;
  c.steer_toward = 1;             // the printed sign steers away from the line
  c.kp_milli = 100000;
  c.ki_milli = 10000;
  c.kd_milli = 10000;             // 0.55 vs 0.74 cm mean error at kd 5 (12 twin trials, PWM 150); 15 or 20 worse
  c.conditional_integration = 1;
  c.turn_slowdown_pct = 60;       // slow down in tight turns: 48/48 twin runs complete (sweep 40..100)
  c.obstacle_mm = LM_TUNED_OBSTACLE_MM;  // 250: stop margin: 5 samples at 0.4 m/s take 10 cm
  c.echo_forgive = 1;             // a swinging robot loses a 10 cm box from the cone for a ping
  c.avoid_forward_ms = 900;       // ~22 cm aside: clears a 10 cm box with a 15 cm chassis
  c.avoid_return_ms = 1000;       // turn back parallel to the line...
  c.avoid_pass_ms = 1800;         // ...and drive past the box before curling back
  c.recover_start_radius_mm = 700;  // a wide arc meets the line at ~45 degrees, not head-on
  c.recover_radius_mm = 1200;
  c.search_timeout_ms = 20000;    // give up and stop instead of spinning forever
  return c;
}

}  // namespace lm
