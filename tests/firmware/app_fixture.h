// What the firmware tests share: an App on the fake board, fed bytes, ticks
// and the button the way main.cpp feeds them, and a turntable that turns the
// App's own motor commands into sensor readings for `cal auto`.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "app.h"
#include "board.h"
#include "fake_board.h"

namespace lm_test {

class AppFixture : public ::testing::Test {
 protected:
  void SetUp() override { fake.reset(); }

  void boot(uint8_t flags = lm::kResetPowerOn) {
    app.boot(flags);
    fake.tx.clear();
  }

  void send(const std::string& line) {
    for (char c : line) app.on_byte(static_cast<uint8_t>(c));
    app.on_byte('\n');
  }

  // Sends a line and returns what the firmware wrote in answer (polls included).
  std::string cmd(const std::string& line) {
    fake.tx.clear();
    send(line);
    for (int i = 0; i < 200; ++i) app.poll();
    return fake.tx;
  }

  // n ticks on the surface (l, r), the button as given after each, polls after
  // each; returns what the firmware wrote meanwhile.
  std::string ticks(int n, uint16_t l = 150, uint16_t r = 150, bool button = false) {
    fake.tx.clear();
    for (int i = 0; i < n; ++i) {
      last_ = tick_once(l, r);
      app.button(button);
      for (int k = 0; k < 5; ++k) app.poll();
    }
    return fake.tx;
  }

  static uint16_t up(uint16_t v) { return v < 1023 ? static_cast<uint16_t>(v + 1) : v; }
  static uint16_t down(uint16_t v) { return v > 0 ? static_cast<uint16_t>(v - 1) : v; }

  lm::MotorCommand tick_once(uint16_t l, uint16_t r, const std::vector<lm::EchoSample>& echoes = {}) {
    // +-1 LSB around the level, as a real ADC reads a steady input (the sensor
    // watch takes a perfectly flat sensor for a stuck one); the median is the level.
    const uint16_t ls[5] = {l, up(l), l, down(l), l};
    const uint16_t rs[5] = {r, up(r), r, down(r), r};
    fake.adc[0] = l;
    fake.adc[1] = r;
    now_ += app.tick_ms();
    return app.tick(now_, ls, rs, app.samples_per_tick(), echoes.data(), static_cast<uint8_t>(echoes.size()));
  }

  // Down for `held` ticks, then released; returns what that wrote.
  std::string press(int held, uint16_t l = 150, uint16_t r = 150) {
    std::string out = ticks(held, l, r, true);
    return out + ticks(1, l, r, false);
  }

  // The tuned Kp as the firmware prints it, e.g. "100.000".
  static std::string kp_text() {
    const int32_t kp = lm::tuned_config().kp_milli;
    return std::to_string(kp / 1000) + "." + std::string(3 - std::to_string(kp % 1000).size(), '0') +
           std::to_string(kp % 1000);
  }

  lm::App app;
  uint32_t now_ = 0;
  lm::MotorCommand last_{};
};

// A robot spinning in place over a straight line (along its start heading,
// under the axle), as the App drives it: the spin rate follows the duty (deg/s
// per PWM above a dead band), the sensors are spacing_cm apart, ahead_cm ahead
// of the axle, over a 2 cm line with a soft 0.5 cm edge. While the App
// follows (both wheels forward) the heading holds and the line stays between
// the sensors.
struct Turntable {
  double heading_deg = 0;
  double deg_s_per_pwm = 1.9, dead_pwm = 17;
  double ahead_cm = 8, spacing_cm = 3;
  uint16_t white = 150, black = 800;

  uint32_t noise = 12345;  // a real sensor is never quiet: +-1 LSB, deterministic
  uint16_t level(double offset_cm) {
    const double d = std::fabs(offset_cm);
    const double f = d <= 0.75 ? 1.0 : (d >= 1.25 ? 0.0 : (1.25 - d) / 0.5);
    noise = noise * 1103515245u + 12345u;
    return static_cast<uint16_t>(std::lround(white + (black - white) * f) + static_cast<int>((noise >> 16) % 3) - 1);
  }
  // Readings for this heading: sensor offsets from the line.
  void read(uint16_t* l, uint16_t* r) {
    const double a = heading_deg * M_PI / 180;
    *l = level(ahead_cm * std::sin(a) + spacing_cm / 2 * std::cos(a));
    *r = level(ahead_cm * std::sin(a) - spacing_cm / 2 * std::cos(a));
  }
  void move(const lm::MotorCommand& c, uint16_t tick_ms) {
    const int diff = c.right_pwm - c.left_pwm;  // + turns left (counter-clockwise)
    if (c.left_pwm * c.right_pwm >= 0) return;  // not a spin: the heading holds
    const double pwm = std::abs(diff) / 2.0;
    const double rate = pwm > dead_pwm ? (pwm - dead_pwm) * deg_s_per_pwm : 0;
    heading_deg += (diff > 0 ? rate : -rate) * tick_ms / 1000.0;
  }
  // One turn in place at this duty, ms.
  double turn_ms(double pwm) const { return 360.0 / ((pwm - dead_pwm) * deg_s_per_pwm) * 1000; }
};

}  // namespace lm_test
