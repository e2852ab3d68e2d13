#include "core/ultrasonic.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// v(T) = 331.3 sqrt(1 + T/273.15) m/s, table from the formula.
TEST(Ultrasonic, SpeedOfSoundTable) {
  struct Case { int16_t t_dc; double m_s; };
  const Case cases[] = {{-200, 318.9}, {0, 331.3}, {200, 343.2}, {250, 346.1}, {350, 351.9}};
  for (const auto& c : cases) {
    EXPECT_NEAR(lm::speed_of_sound_cm_s(c.t_dc) / 100.0, c.m_s, 0.06) << c.t_dc / 10.0 << " degC";
  }
  EXPECT_EQ(lm::speed_of_sound_cm_s(200), 34321);  // 343.21 m/s at 20 degC
}

TEST(Ultrasonic, SpeedMatchesFormulaEverywhere) {
  for (int t = -400; t <= 1000; t += 13) {
    const double v = 331.3 * std::sqrt(1.0 + t / 10.0 / 273.15);
    EXPECT_NEAR(lm::speed_of_sound_cm_s(static_cast<int16_t>(t)) / 100.0, v, 0.006) << t;
  }
  EXPECT_EQ(lm::speed_of_sound_cm_s(-30000), lm::speed_of_sound_cm_s(-400));  // clamped
}

TEST(Ultrasonic, EchoToDistanceTable) {
  const uint16_t v20 = lm::speed_of_sound_cm_s(200);
  struct Case { uint16_t us; lm::RangeStatus status; uint16_t mm; };
  const Case cases[] = {
      {1166, lm::RangeStatus::Ok, 200},    // 20 cm
      {583, lm::RangeStatus::Ok, 100},     // 10 cm
      {2331, lm::RangeStatus::Ok, 400},    // 40 cm
      {117, lm::RangeStatus::Ok, 20},      // 2 cm, the minimum
      {100, lm::RangeStatus::TooClose, 0},
      {23310, lm::RangeStatus::Ok, 4000},  // 400 cm, the maximum
      {23400, lm::RangeStatus::TooFar, 0},
      {38000, lm::RangeStatus::NoEcho, 0}, // the module's no-echo pulse
  };
  for (const auto& c : cases) {
    const lm::Range r = lm::echo_to_range({lm::EchoStatus::Ok, c.us}, v20);
    EXPECT_EQ(r.status, c.status) << c.us << " us";
    EXPECT_EQ(r.distance_mm, c.mm) << c.us << " us";
  }
}

TEST(Ultrasonic, NoEchoIsNeverDistanceZero) {
  const uint16_t v = lm::speed_of_sound_cm_s(200);
  EXPECT_EQ(lm::echo_to_range({lm::EchoStatus::NoEcho, 0}, v).status, lm::RangeStatus::NoEcho);
  EXPECT_EQ(lm::echo_to_range({lm::EchoStatus::NoResponse, 0}, v).status, lm::RangeStatus::Fault);
  EXPECT_EQ(lm::echo_to_range({lm::EchoStatus::StuckHigh, 0}, v).status, lm::RangeStatus::Fault);
}

TEST(Ultrasonic, TemperatureShiftsDistance) {
  // Same echo, warmer air: sound is faster, so the object is farther.
  const lm::Range cold = lm::echo_to_range({lm::EchoStatus::Ok, 2000}, lm::speed_of_sound_cm_s(0));
  const lm::Range warm = lm::echo_to_range({lm::EchoStatus::Ok, 2000}, lm::speed_of_sound_cm_s(350));
  EXPECT_EQ(cold.distance_mm, 331);
  EXPECT_EQ(warm.distance_mm, 352);
}

TEST(Ultrasonic, DebounceCountsConsecutiveNearSamples) {
  lm::ObstacleDebounce d;
  const lm::Range near{lm::RangeStatus::Ok, 150};
  const lm::Range far{lm::RangeStatus::Ok, 250};
  const lm::Range none{lm::RangeStatus::NoEcho, 0};
  d.add(near, 200);
  d.add(near, 200);
  EXPECT_EQ(d.count(), 2);
  d.add(far, 200);
  EXPECT_EQ(d.count(), 0);
  d.add(near, 200);
  d.add(none, 200);  // a dropout breaks the run
  EXPECT_EQ(d.count(), 0);
  d.add({lm::RangeStatus::TooClose, 0}, 200);  // closer than 2 cm is near
  EXPECT_EQ(d.count(), 1);
  d.add({lm::RangeStatus::Ok, 200}, 200);  // exactly at threshold is not near
  EXPECT_EQ(d.count(), 0);
  for (int i = 0; i < 300; ++i) d.add(near, 200);
  EXPECT_EQ(d.count(), 255);  // saturates
}

}  // namespace

namespace {

TEST(Ultrasonic, DebounceForgivesShortGapsWhenAsked) {
  const lm::Range near{lm::RangeStatus::Ok, 150};
  const lm::Range none{lm::RangeStatus::NoEcho, 0};
  const lm::Range fault{lm::RangeStatus::Fault, 0};
  lm::ObstacleDebounce d;
  d.add(near, 200, 1);
  d.add(near, 200, 1);
  d.add(none, 200, 1);  // one gap: forgiven, not counted
  EXPECT_EQ(d.count(), 2);
  d.add(near, 200, 1);
  EXPECT_EQ(d.count(), 3);
  d.add(none, 200, 1);
  d.add(fault, 200, 1);  // two in a row: the run is broken
  EXPECT_EQ(d.count(), 0);
  d.add(near, 200, 1);
  d.add({lm::RangeStatus::Ok, 900}, 200, 1);  // a far sample always breaks it
  EXPECT_EQ(d.count(), 0);
}

}  // namespace

namespace {

// Window mode: near pings among the last n, whatever the others were.
TEST(Ultrasonic, DebounceWindowCountsNearAmongTheLastN) {
  const lm::Range near{lm::RangeStatus::Ok, 150};
  const lm::Range far{lm::RangeStatus::Ok, 900};
  const lm::Range none{lm::RangeStatus::NoEcho, 0};
  struct Step { lm::Range r; uint8_t count; };
  // window 3 (tuned): a box answering every other ping is still counted.
  const Step steps[] = {
      {near, 1}, {far, 1}, {near, 2}, {none, 1}, {near, 2}, {near, 2}, {near, 3}, {near, 3},
      {far, 2},  {far, 1}, {far, 0},  {{lm::RangeStatus::TooClose, 0}, 1}, {{lm::RangeStatus::Fault, 0}, 1},
  };
  lm::ObstacleDebounce d;
  int i = 0;
  for (const auto& st : steps) {
    d.add(st.r, 200, 0, 3);
    EXPECT_EQ(d.count(), st.count) << "ping " << i++;
  }
}

// The window length, from 1 to 8 (and larger taken as 8), after an alternating run.
TEST(Ultrasonic, DebounceWindowLengthTable) {
  const lm::Range near{lm::RangeStatus::Ok, 150};
  const lm::Range far{lm::RangeStatus::Ok, 900};
  struct Case { uint8_t window, count; };
  const Case cases[] = {{1, 1}, {2, 1}, {3, 2}, {4, 2}, {5, 3}, {7, 4}, {8, 4}, {9, 4}, {255, 4}};
  for (const auto& c : cases) {
    lm::ObstacleDebounce d;
    for (int i = 0; i < 20; ++i) d.add(i % 2 ? near : far, 200, 0, c.window);  // the last one near
    EXPECT_EQ(d.count(), c.count) << int(c.window);
  }
}

// In window mode `forgive` plays no part: gaps are simply not near.
TEST(Ultrasonic, DebounceWindowIgnoresForgive) {
  const lm::Range near{lm::RangeStatus::Ok, 150};
  const lm::Range none{lm::RangeStatus::NoEcho, 0};
  lm::ObstacleDebounce d;
  d.add(near, 200, 5, 3);
  d.add(none, 200, 5, 3);
  d.add(none, 200, 5, 3);
  EXPECT_EQ(d.count(), 1);
  d.add(none, 200, 5, 3);
  EXPECT_EQ(d.count(), 0);
}

// last_clear(): the latest ping measured a distance that was not near.
TEST(Ultrasonic, LastClearTable) {
  struct Case { lm::Range r; bool clear; };
  const Case cases[] = {
      {{lm::RangeStatus::Ok, 900}, true},    {{lm::RangeStatus::Ok, 200}, true},  // at threshold: not near
      {{lm::RangeStatus::Ok, 199}, false},   {{lm::RangeStatus::TooClose, 0}, false},
      {{lm::RangeStatus::TooFar, 0}, true},  {{lm::RangeStatus::NoEcho, 0}, false},
      {{lm::RangeStatus::Fault, 0}, false},
  };
  for (const uint8_t window : {0, 3}) {
    for (const auto& c : cases) {
      lm::ObstacleDebounce d;
      d.add({lm::RangeStatus::Ok, 900}, 200, 0, window);  // clear before
      d.add(c.r, 200, 0, window);
      EXPECT_EQ(d.last_clear(), c.clear) << int(c.r.status) << " " << c.r.distance_mm << " window " << int(window);
    }
  }
  lm::ObstacleDebounce d;
  EXPECT_FALSE(d.last_clear());  // nothing measured yet
  d.add({lm::RangeStatus::Ok, 900}, 200);
  d.reset();
  EXPECT_FALSE(d.last_clear());
  EXPECT_EQ(d.count(), 0);
}

// reset() empties the window too.
TEST(Ultrasonic, DebounceResetClearsTheWindow) {
  lm::ObstacleDebounce d;
  for (int i = 0; i < 3; ++i) d.add({lm::RangeStatus::Ok, 150}, 200, 0, 3);
  ASSERT_EQ(d.count(), 3);
  d.reset();
  d.add({lm::RangeStatus::Ok, 900}, 200, 0, 3);
  EXPECT_EQ(d.count(), 0);
}

}  // namespace
