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
  // --- AVOID manoeuvre, phases in this order (AvoidPhase); 0 skips a phase ------
  //     stop: brake (ms), then align: turn toward the line until it is between
  //     the sensors (at most avoid_align_deg); reverse (mm) at avoid_pwm; turn: spin left (deg) at
  //     avoid_turn_pwm; aside: forward (mm); return: spin right (deg); pass:
  //     forward alongside the box (mm). Distances and angles become ticks through
  //     the robot's own turn timing (RobotModel, measured by `cal auto`).
  uint16_t avoid_stop_ms;
  uint16_t avoid_reverse_mm;
  uint16_t avoid_turn_deg;
  uint16_t avoid_aside_mm;
  uint16_t avoid_return_deg;
  uint16_t avoid_pass_mm;
  // --- RECOVER: spiral whose radius grows linearly -----------------------------
  uint16_t recover_ms;        // give up after this and SEARCH (paper 5 s)
  uint16_t recover_start_radius_mm;
  uint16_t recover_radius_mm; // final radius (paper 30 cm)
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
  uint8_t onoff_pwm;          // on-off baseline (and the relay of `tune`): u = +-onoff_pwm
  uint8_t turn_slowdown_pct;  // base speed drops by this % of itself at |u| = 255 (0 = paper)
  uint8_t gain_ref_pwm;       // > 0: Kp and Ki scale with base_pwm / this (same path at any speed); 0 = paper
  // --- obstacle -----------------------------------------------------------------
  uint8_t detect_samples;     // near pings for FOLLOW -> DETECT (paper 3)
  uint8_t confirm_samples;    // further near pings for DETECT -> AVOID (paper 2)
  uint8_t echo_forgive;       // run mode: missing echoes in a row that do not break the run (paper 0)
  uint8_t near_window;        // 0: near pings must come in a row (paper); n: counted among the last n pings
  uint8_t avoid_tries;        // AVOID entries without the line in between before giving up (0: never)
  // --- AVOID, RECOVER, SEARCH -----------------------------------------------------
  uint8_t avoid_pwm;          // reverse/forward duty
  uint8_t avoid_turn_pwm;     // spin duty, both wheels opposite
  uint8_t recover_pwm;        // outer wheel duty
  TurnDir recover_turn;       // which way the spiral curls
  uint8_t search_pwm;         // SEARCH spin duty (paper 100)
  TurnDir search_turn;
  uint8_t watch;              // 1: stop on a sensor fault (SensorWatch); 0: the paper (no watch)
  uint8_t avoid_align_deg;    // AVOID's STOP ends turning toward the line, by at most this (0: not; the paper)
  uint8_t spare;              // keeps the size a multiple of 4 (no padding on the host); 0
};
static_assert(sizeof(Config) == 4 * 4 + 14 * 2 + 24, "Config has no padding (ordered by size)");

// What this robot is, as `cal auto` measures it and the user sets it (a
// ruler for the wheel track): kept apart from Config so that `defaults`
// changes the algorithm, never the robot. robot_model.h uses it.
struct Robot {
  uint16_t spin_slow_ms;      // one turn in place at cal_pwm
  uint16_t spin_fast_ms;      // one turn in place at cal_fast_pwm
  int16_t trim_permille;      // right minus left wheel speed needed to drive straight, of the speed
  uint16_t wheel_track_mm;    // wheel centre to centre: wheel speed from turn rate, the spiral's ratio
  uint8_t cal_pwm;            // spin duty of `cal auto`'s slow turn (and its timing)
  uint8_t cal_fast_pwm;       // spin duty of its fast turn
  uint8_t measured;           // 1: the turn timing and trim come from `cal auto` (0: nominal or set by hand)
  uint8_t spare;              // keeps Settings free of padding on the host; 0
};
static_assert(sizeof(Robot) == 12, "Robot has no padding");

// The presets are constexpr: the firmware keeps them as flash images and
// copies them in place instead of building a Config on the stack. They are
// written as C++11 constexpr functions (one return, every field in struct
// order, -Wmissing-field-initializers catches a missing one) because the
// Arduino IDE compiles the sketch with -std=gnu++11 (docs/arduino.md).
// On the AVR a Config made from one at run time (not LM_FLASH) is copied from
// a 68-byte .data image, i.e. SRAM (core_vectors.elf has three: 204 B).

// Set only for the test firmware linemaster_variant.elf (firmware/CMakeLists.txt),
// which checks that lmsim reports the defaults of the ELF it runs.
#ifndef LM_TUNED_OBSTACLE_MM
#define LM_TUNED_OBSTACLE_MM 250
#endif

constexpr Config paper_config() {
  return Config{
      4800,                  // kp_milli
      22000,                 // ki_milli
      180,                   // kd_milli
      50000,                 // integral_limit_milli
      50,                    // tick_ms
      50,                    // ping_period_ms
      200,                   // obstacle_mm
      200,                   // temperature_dc
      // The printed manoeuvre (brake 1 s, reverse 0.5 s, turn ~90 deg in 1 s,
      // forward 10 cm) in what it achieves on the paper's robot: 0.5 s at PWM 100
      // is 124 mm (docs/configurations.md).
      1000,                  // avoid_stop_ms
      124,                   // avoid_reverse_mm
      90,                    // avoid_turn_deg
      100,                   // avoid_aside_mm
      0,                     // avoid_return_deg
      0,                     // avoid_pass_mm
      5000,                  // recover_ms
      50,                    // recover_start_radius_mm
      300,                   // recover_radius_mm
      0,                     // search_timeout_ms
      1,                     // samples_per_tick
      LineMode::Binary,      // line_mode
      0,                     // steer_toward
      10,                    // lost_samples
      ControllerKind::Pid,   // controller
      0,                     // conditional_integration
      150,                   // base_pwm
      60,                    // onoff_pwm
      0,                     // turn_slowdown_pct
      0,                     // gain_ref_pwm
      3,                     // detect_samples
      2,                     // confirm_samples
      0,                     // echo_forgive
      0,                     // near_window
      0,                     // avoid_tries
      100,                   // avoid_pwm
      54,                    // avoid_turn_pwm: ~90 deg in 1 s on the 14 cm wheel track (docs/twin.md)
      100,                   // recover_pwm
      TurnDir::Right,        // recover_turn
      100,                   // search_pwm
      TurnDir::LastSeen,     // search_turn
      0,                     // watch
      0,                     // avoid_align_deg
      0,                     // spare
  };
}

// The nominal robot until `cal auto` measures this one (docs/twin.md: 0.003
// m/s per PWM above 17 on a 14 cm wheel track, so one turn in place at PWM
// 70 takes 2.78 s, at 140 1.20 s).
constexpr Robot nominal_robot() { return Robot{2781, 1195, 0, 140, 70, 140, 0, 0}; }

// Every difference from paper_config() is marked "paper:" and listed, with
// the figure behind it, in docs/configurations.md.
constexpr Config tuned_config() {
  return Config{
      100000,                // kp_milli                  paper: 4800
      10000,                 // ki_milli                  paper: 22000
      10000,                 // kd_milli                  paper: 180
      50000,                 // integral_limit_milli
      20,                    // tick_ms                   paper: 50; 50 Hz, 1.4 cm per tick at PWM 255
      30,                    // ping_period_ms            paper: 50; the brake within ~60 ms
      LM_TUNED_OBSTACLE_MM,  // obstacle_mm               paper: 200; 250, the stop margin
      200,                   // temperature_dc
      300,                   // avoid_stop_ms             paper: 1000
      80,                    // avoid_reverse_mm          paper: 124
      90,                    // avoid_turn_deg
      280,                   // avoid_aside_mm            paper: 100; clears a 10 cm box with a 15 cm chassis and a turn ~20 degrees short
      90,                    // avoid_return_deg          paper: 0; turn back parallel to the line...
      550,                   // avoid_pass_mm             paper: 0; ...and drive past the box, then curl back
      5000,                  // recover_ms
      300,                   // recover_start_radius_mm   paper: 50; comes back from a leg that drifted away
      1200,                  // recover_radius_mm         paper: 300
      20000,                 // search_timeout_ms         paper: 0; stop instead of spinning forever
      5,                     // samples_per_tick          paper: 1; 5-sample median in the tick, no filter lag
      LineMode::Weighted,    // line_mode                 paper: Binary
      1,                     // steer_toward              paper: 0; the printed sign steers away from the line
      25,                    // lost_samples              paper: 10; 0.5 s, as the paper's 10 ticks of 50 ms
      ControllerKind::Pid,   // controller
      1,                     // conditional_integration   paper: 0
      150,                   // base_pwm
      60,                    // onoff_pwm
      60,                    // turn_slowdown_pct         paper: 0; slow down in tight turns
      150,                   // gain_ref_pwm              paper: 0; the gains were tuned at PWM 150
      1,                     // detect_samples            paper: 3; one near ping: DETECT (keeps following)
      1,                     // confirm_samples           paper: 2; two near pings of the last three: AVOID
      0,                     // echo_forgive
      3,                     // near_window               paper: 0
      2,                     // avoid_tries               paper: 0; an obstacle that stays: stop after two
      100,                   // avoid_pwm
      70,                    // avoid_turn_pwm            paper: 54; cal_pwm, the duty `cal auto` times (not extrapolated)
      100,                   // recover_pwm
      TurnDir::Right,        // recover_turn
      100,                   // search_pwm
      TurnDir::LastSeen,     // search_turn
      1,                     // watch                     paper: 0; stop on a broken sensor (docs/faults.md)
      0,                     // avoid_align_deg           45 helps at PWM 255 only (docs/configurations.md)
      0,                     // spare
  };
}

}  // namespace lm
