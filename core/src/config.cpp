#include "core/config.h"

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
  c.obstacle_mm = 200;
  c.detect_samples = 3;
  c.confirm_samples = 2;
  c.temperature_dc = 200;
  c.avoid_stop_ms = 1000;
  c.avoid_reverse_ms = 500;
  c.avoid_turn_ms = 1000;
  c.avoid_forward_ms = 400;
  c.avoid_return_ms = 0;
  c.avoid_pass_ms = 0;
  c.avoid_pwm = 100;
  c.avoid_turn_pwm = 60;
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

Config tuned_config() {
  Config c = paper_config();
  c.samples_per_tick = 5;
  c.line_mode = LineMode::Weighted;
  c.steer_toward = 1;
  c.kp_milli = 200000;
  c.ki_milli = 20000;
  c.kd_milli = 8000;
  c.conditional_integration = 1;
  c.avoid_return_ms = 1000;
  c.avoid_pass_ms = 800;
  c.search_timeout_ms = 20000;
  return c;
}

}  // namespace lm
