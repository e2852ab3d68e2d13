#include "core/config.h"

#include <gtest/gtest.h>

namespace {

// The presets are constexpr (the firmware keeps them as flash images).
constexpr lm::Config kPaper = lm::paper_config();
constexpr lm::Config kTuned = lm::tuned_config();
constexpr lm::Robot kNominal = lm::nominal_robot();
static_assert(kPaper.tick_ms == 50, "paper_config() is usable at compile time");
static_assert(kTuned.tick_ms == 20, "tuned_config() is usable at compile time");
static_assert(kNominal.wheel_track_mm == 140, "nominal_robot() is usable at compile time");

// The paper's printed parameters, one row each.
TEST(Config, PaperPresetIsWhatThePaperPrints) {
  const lm::Config c = lm::paper_config();
  EXPECT_EQ(c.tick_ms, 50);
  EXPECT_EQ(c.ping_period_ms, 50);  // one ping per tick
  EXPECT_EQ(c.kp_milli, 4800);
  EXPECT_EQ(c.ki_milli, 22000);
  EXPECT_EQ(c.kd_milli, 180);
  EXPECT_EQ(c.integral_limit_milli, 50000);
  EXPECT_EQ(c.base_pwm, 150);
  EXPECT_EQ(c.line_mode, lm::LineMode::Binary);
  EXPECT_EQ(c.steer_toward, 0);
  EXPECT_EQ(c.lost_samples, 10);
  EXPECT_EQ(c.samples_per_tick, 1);
  EXPECT_EQ(c.obstacle_mm, 200);
  EXPECT_EQ(c.detect_samples, 3);
  EXPECT_EQ(c.confirm_samples, 2);
  EXPECT_EQ(c.near_window, 0);     // near pings in a row
  EXPECT_EQ(c.echo_forgive, 0);
  EXPECT_EQ(c.avoid_tries, 0);     // never gives up on an obstacle
  EXPECT_EQ(c.gain_ref_pwm, 0);    // gains as printed at any speed
  EXPECT_EQ(c.turn_slowdown_pct, 0);
  // The printed manoeuvre: brake 1 s, reverse 0.5 s at PWM 100 (124 mm), turn ~90 deg, forward 10 cm.
  EXPECT_EQ(c.avoid_stop_ms, 1000);
  EXPECT_EQ(c.avoid_reverse_mm, 124);
  EXPECT_EQ(c.avoid_turn_deg, 90);
  EXPECT_EQ(c.avoid_aside_mm, 100);
  EXPECT_EQ(c.avoid_return_deg, 0);
  EXPECT_EQ(c.avoid_pass_mm, 0);
  EXPECT_EQ(c.avoid_pwm, 100);
  EXPECT_EQ(c.recover_ms, 5000);
  EXPECT_EQ(c.recover_start_radius_mm, 50);
  EXPECT_EQ(c.recover_radius_mm, 300);
  EXPECT_EQ(c.search_pwm, 100);
  EXPECT_EQ(c.search_turn, lm::TurnDir::LastSeen);
  EXPECT_EQ(c.search_timeout_ms, 0);
  EXPECT_EQ(c.conditional_integration, 0);
  EXPECT_EQ(c.watch, 0);           // the paper has no sensor watch
  EXPECT_EQ(c.avoid_align_deg, 0);   // the paper brakes and reverses, no ALIGN
  EXPECT_EQ(c.temperature_dc, 200);
}

// Each difference of tuned_config() from the paper, as documented in config.h.
TEST(Config, TunedDiffersFromThePaperAsDocumented) {
  const lm::Config c = lm::tuned_config();
  EXPECT_EQ(c.tick_ms, 20);          // 50 Hz
  EXPECT_EQ(c.ping_period_ms, 30);
  EXPECT_EQ(c.samples_per_tick, 5);
  EXPECT_EQ(c.line_mode, lm::LineMode::Weighted);
  EXPECT_EQ(c.steer_toward, 1);
  EXPECT_EQ(c.lost_samples, 25);     // 0.5 s at 20 ms, as the paper's 10 x 50 ms
  EXPECT_EQ(c.lost_samples * c.tick_ms, 10 * 50);
  EXPECT_EQ(c.kp_milli, 100000);
  EXPECT_EQ(c.ki_milli, 10000);
  EXPECT_EQ(c.kd_milli, 10000);
  EXPECT_EQ(c.conditional_integration, 1);
  EXPECT_EQ(c.turn_slowdown_pct, 60);
  EXPECT_EQ(c.gain_ref_pwm, 150);
  EXPECT_EQ(c.base_pwm, 150);        // the gains were tuned at this speed
  EXPECT_EQ(c.obstacle_mm, 250);
  EXPECT_EQ(c.detect_samples, 1);    // one near ping: DETECT
  EXPECT_EQ(c.confirm_samples, 1);   // two of the last three: AVOID
  EXPECT_EQ(c.near_window, 3);
  EXPECT_EQ(c.avoid_tries, 2);
  EXPECT_EQ(c.avoid_stop_ms, 300);
  EXPECT_EQ(c.avoid_reverse_mm, 80);
  EXPECT_EQ(c.avoid_turn_deg, 90);
  EXPECT_EQ(c.avoid_aside_mm, 280);
  EXPECT_EQ(c.avoid_return_deg, 90);
  EXPECT_EQ(c.avoid_pass_mm, 550);
  EXPECT_EQ(c.recover_start_radius_mm, 300);
  EXPECT_EQ(c.recover_radius_mm, 1200);
  EXPECT_EQ(c.search_timeout_ms, 20000);
  EXPECT_EQ(c.watch, 1);
  EXPECT_EQ(c.avoid_align_deg, 0);   // as the paper: ALIGN is for PWM 255 (docs/configurations.md)
}

// The EEPROM record is the struct's image: no padding bytes, spare zeroed.
TEST(Config, PresetsLeaveTheSpareBytesZero) {
  for (const lm::Config& c : {lm::paper_config(), lm::tuned_config()}) {
    EXPECT_EQ(c.spare, 0);
  }
  EXPECT_EQ(lm::nominal_robot().spare, 0);
}

// The nominal robot: docs/twin.md's motor (0.003 m/s per PWM above a ~17 PWM
// dead band) on a 14 cm wheel track, spinning at PWM 70 and 140.
TEST(Config, NominalRobotIsTheTwinsMotor) {
  const lm::Robot r = lm::nominal_robot();
  EXPECT_EQ(r.cal_pwm, 70);
  EXPECT_EQ(r.cal_fast_pwm, 140);
  EXPECT_EQ(r.wheel_track_mm, 140);
  EXPECT_EQ(r.trim_permille, 0);
  EXPECT_EQ(r.measured, 0);  // not measured by `cal auto`
  struct Case { uint16_t spin_ms; uint8_t pwm; };
  const Case cases[] = {{r.spin_slow_ms, r.cal_pwm}, {r.spin_fast_ms, r.cal_fast_pwm}};
  for (const auto& c : cases) {
    // One turn in place: each wheel travels pi * track at 0.003 m/s per PWM above 17.3.
    const double wheel_m_s = 0.003 * (c.pwm - 17.3);
    const double turn_ms = 3.14159265 * 0.140 / wheel_m_s * 1000;
    EXPECT_NEAR(c.spin_ms, turn_ms, 5) << int(c.pwm);
  }
  EXPECT_GT(r.spin_slow_ms, r.spin_fast_ms);
}

}  // namespace
