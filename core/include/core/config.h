// Every tunable of the core in one place, with units in the names. Two presets:
//
//   paper_config(): the algorithm exactly as the paper prints it (binary sensors,
//                   e = (S_L - S_R)/2 with v_L = base + u, Kp 4.8 / Ki 22 / Kd 0.18,
//                   one ADC sample per 50 ms tick, "both white" counted as lost).
//   tuned_config(): what LineMaster ships; each difference from the paper is
//                   listed and justified in docs/configurations.md.
//
//   lm::Config cfg = lm::tuned_config();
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

struct Config {
  // --- loop -----------------------------------------------------------------
  uint16_t tick_ms;           // supervisory period T_s (paper 50 ms = 20 Hz)
  uint16_t ping_period_ms;    // ultrasonic ping period (paper: one per tick)
  uint8_t samples_per_tick;   // ADC samples per channel per tick into the 5-median (1..5)

  // --- line estimation --------------------------------------------------------
  LineMode line_mode;
  uint8_t steer_toward;       // 1: v_L = base - u (turns toward the line); 0: printed v_L = base + u
  uint8_t lost_samples;       // more than this many lost samples in a row -> SEARCH (paper 10)

  // --- controller -------------------------------------------------------------
  ControllerKind controller;
  int32_t kp_milli;           // PWM per unit error, x1000 (paper 4.8 -> 4800)
  int32_t ki_milli;           // PWM per unit error-second, x1000 (paper 22.0 -> 22000)
  int32_t kd_milli;           // PWM-second per unit error, x1000 (paper 0.18 -> 180)
  int32_t integral_limit_milli;  // |sum e*T_s| <= this, unit error-seconds x1000 (paper 50)
  uint8_t conditional_integration;  // 1: the integrator may shrink but not grow while |u| is limited
  uint8_t base_pwm;           // v_base, 0..255 (paper 150)
  uint8_t onoff_pwm;          // on-off baseline: u = +-onoff_pwm when a sensor sees the line
  uint8_t turn_slowdown_pct;  // base speed drops by this % of itself at |u| = 255 (0 = paper)

  // --- obstacle -----------------------------------------------------------------
  uint16_t obstacle_mm;       // an echo closer than this is "near" (paper 20 cm)
  uint8_t detect_samples;     // near samples in a row for FOLLOW -> DETECT (paper 3)
  uint8_t confirm_samples;    // further near samples for DETECT -> AVOID (paper 2)
  uint8_t echo_forgive;       // missing echoes in a row that do not break the run (paper 0)
  int16_t temperature_dc;     // air temperature for v(T), 0.1 degC (default 20.0 degC)

  // --- AVOID manoeuvre (phases in this order; a 0 ms phase is skipped) ---------
  uint16_t avoid_stop_ms;     // brake (paper 1 s)
  uint16_t avoid_reverse_ms;  // reverse at avoid_pwm (paper 0.5 s)
  uint16_t avoid_turn_ms;     // spin left at avoid_turn_pwm (paper 1 s, ~90 deg)
  uint16_t avoid_forward_ms;  // forward at avoid_pwm (paper "10 cm": 0.4 s at PWM 100)
  uint16_t avoid_return_ms;   // spin right back to the line's heading (paper: none)
  uint16_t avoid_pass_ms;     // forward alongside the obstacle (paper: none)
  uint8_t avoid_pwm;          // reverse/forward duty
  uint8_t avoid_turn_pwm;     // spin duty, both wheels opposite

  // --- RECOVER: spiral whose radius grows linearly -----------------------------
  uint16_t recover_ms;        // give up after this and SEARCH (paper 5 s)
  uint16_t recover_start_radius_mm;
  uint16_t recover_radius_mm; // final radius (paper 30 cm)
  uint8_t recover_pwm;        // outer wheel duty
  TurnDir recover_turn;       // which way the spiral curls
  uint16_t wheel_track_mm;    // distance between the wheels, for the spiral's wheel ratio

  // --- SEARCH: spin in place ---------------------------------------------------
  uint8_t search_pwm;         // paper 100
  TurnDir search_turn;
  uint16_t search_timeout_ms; // 0 = spin forever (paper); else stop and report the line lost
};

Config paper_config();
Config tuned_config();

}  // namespace lm
