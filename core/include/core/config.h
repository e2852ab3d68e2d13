// Every tunable of the core in one place, with units in the names. Two presets:
//
//   paper_config(): the algorithm exactly as the paper prints it (binary sensors,
//                   e = (S_L - S_R)/2 with v_L = base + u, Kp 4.8 / Ki 22 / Kd 0.18,
//                   one ADC sample per 50 ms tick, "both white" counted as lost).
//   tuned_config(): what LineMaster ships; each difference from the paper is
//                   listed and justified in docs/configurations.md.
//
//   lm::Config cfg = lm::tuned_config();   // constexpr
//   cfg.base_pwm = 125;
//   pilot.configure(cfg, calibration);
#pragma once
#include <stdint.h>

namespace lm {

enum class LineMode : uint8_t {
  Binary = 0,    // paper: S = V > V_th per sensor, e = (S_L - S_R)/2
  Weighted = 1,  // calibrated 0..1000 per sensor, e = (c_L - c_R)/2, tracks the line between the sensors
};

enum class ControllerKind : uint8_t { Pid = 0, OnOff = 1 };

enum class TurnDir : uint8_t { Left = 0, Right = 1, LastSeen = 2 };

// Fields are ordered by size (32-, 16-, then 8-bit), so the struct has no
// padding on the AVR or the host and the EEPROM record is its image
// (firmware/record.h). The comments say which part of the algorithm each is.
struct Config {
  // --- controller (32-bit) ------------------------------------------------------
  int32_t kp_milli;           // PWM per unit error, x1000 (paper 4.8 -> 4800)
  int32_t ki_milli;           // PWM per unit error-second, x1000 (paper 22.0 -> 22000)
  int32_t kd_milli;           // PWM-second per unit error, x1000 (paper 0.18 -> 180)
  int32_t integral_limit_milli;  // |sum e*T_s| <= this, unit error-seconds x1000 (paper 50)

  // --- loop ---------------------------------------------------------------------
  uint16_t tick_ms;           // supervisory period T_s (paper 50 ms = 20 Hz)
  uint16_t ping_period_ms;    // ultrasonic ping period (paper: one per tick)
  // --- obstacle -----------------------------------------------------------------
  uint16_t obstacle_mm;       // an echo closer than this is "near" (paper 20 cm)
  int16_t temperature_dc;     // air temperature for v(T), 0.1 degC (default 20.0 degC)
  // --- AVOID manoeuvre: each phase's duration, in this order (AvoidPhase);
  //     a 0 ms phase is skipped ----------------------------------------------------
  //     stop: brake (paper 1 s); reverse at avoid_pwm (paper 0.5 s); turn: spin left
  //     at avoid_turn_pwm (paper 1 s, ~90 deg); forward at avoid_pwm (paper "10 cm":
  //     0.4 s at PWM 100); return: spin right back to the line's heading (paper:
  //     none); pass: forward alongside the obstacle (paper: none)
  uint16_t avoid_ms[6];
  // --- RECOVER: spiral whose radius grows linearly -----------------------------
  uint16_t recover_ms;        // give up after this and SEARCH (paper 5 s)
  uint16_t recover_start_radius_mm;
  uint16_t recover_radius_mm; // final radius (paper 30 cm)
  uint16_t wheel_track_mm;    // distance between the wheels, for the spiral's wheel ratio
  // --- SEARCH -------------------------------------------------------------------
  uint16_t search_timeout_ms; // 0 = spin forever (paper); else stop and report the line lost

  // --- loop and line estimation (8-bit) -------------------------------------------
  uint8_t samples_per_tick;   // ADC samples per channel per tick into the 5-median (1..5)
  LineMode line_mode;
  uint8_t steer_toward;       // 1: v_L = base - u (turns toward the line); 0: printed v_L = base + u
  uint8_t lost_samples;       // more than this many lost samples in a row -> SEARCH (paper 10)
  // --- controller ---------------------------------------------------------------
  ControllerKind controller;
  uint8_t conditional_integration;  // 1: the integrator may shrink but not grow while |u| is limited
  uint8_t base_pwm;           // v_base, 0..255 (paper 150)
  uint8_t onoff_pwm;          // on-off baseline: u = +-onoff_pwm when a sensor sees the line
  uint8_t turn_slowdown_pct;  // base speed drops by this % of itself at |u| = 255 (0 = paper)
  // --- obstacle -----------------------------------------------------------------
  uint8_t detect_samples;     // near samples in a row for FOLLOW -> DETECT (paper 3)
  uint8_t confirm_samples;    // further near samples for DETECT -> AVOID (paper 2)
  uint8_t echo_forgive;       // missing echoes in a row that do not break the run (paper 0)
  // --- AVOID, RECOVER, SEARCH -----------------------------------------------------
  uint8_t avoid_pwm;          // reverse/forward duty
  uint8_t avoid_turn_pwm;     // spin duty, both wheels opposite
  uint8_t recover_pwm;        // outer wheel duty
  TurnDir recover_turn;       // which way the spiral curls
  uint8_t search_pwm;         // SEARCH spin duty (paper 100)
  TurnDir search_turn;
};
static_assert(sizeof(Config) == 4 * 4 + 15 * 2 + 18, "Config has no padding (ordered by size)");

// The presets are constexpr: the firmware keeps them as flash images and
// copies them in place instead of building a Config on the stack.

// Set only for the test firmware linemaster_variant.elf (firmware/CMakeLists.txt),
// which checks that lmsim reports the defaults of the ELF it runs.
#ifndef LM_TUNED_OBSTACLE_MM
#define LM_TUNED_OBSTACLE_MM 250
#endif

constexpr Config paper_config() {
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
  c.avoid_ms[0] = 1000;  // stop
  c.avoid_ms[1] = 500;   // reverse
  c.avoid_ms[2] = 1000;  // turn
  c.avoid_ms[3] = 400;   // forward
  c.avoid_ms[4] = 0;     // return
  c.avoid_ms[5] = 0;     // pass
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
constexpr Config tuned_config() {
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
  c.avoid_ms[3] = 900;            // forward ~22 cm aside: clears a 10 cm box with a 15 cm chassis
  c.avoid_ms[4] = 1000;           // return: turn back parallel to the line...
  c.avoid_ms[5] = 1800;           // pass: ...and drive past the box before curling back
  c.recover_start_radius_mm = 700;  // a wide arc meets the line at ~45 degrees, not head-on
  c.recover_radius_mm = 1200;
  c.search_timeout_ms = 20000;    // give up and stop instead of spinning forever
  return c;
}

}  // namespace lm
