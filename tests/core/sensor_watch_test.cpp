#include "core/sensor_watch.h"

#include <gtest/gtest.h>

namespace {

using lm::Fault;

// One tick's inputs to the watch: five raw samples per sensor and the rest.
struct Tick {
  uint16_t left[5];
  uint16_t right[5];
  int16_t u_pwm = 0;
  bool following = true;
  bool turning = false;
  uint8_t pings = 0;
  uint8_t faulted = 0;
  bool lost = false;  // SEARCH entered this tick
};

// Five samples around v: a live sensor's few LSB of noise.
Tick live(uint16_t left = 300, uint16_t right = 300) {
  Tick t;
  const int noise[5] = {0, 2, -2, 1, -1};
  for (int i = 0; i < 5; ++i) {
    t.left[i] = static_cast<uint16_t>(left + noise[i]);
    t.right[i] = static_cast<uint16_t>(right + noise[(i + 1) % 5]);
  }
  return t;
}

void fill(uint16_t* v, uint16_t value) {
  for (int i = 0; i < 5; ++i) v[i] = value;
}

struct Watch {
  lm::SensorWatch w;
  explicit Watch(uint16_t tick_ms = 20) {
    w.configure(tick_ms);
    w.reset();
  }
  lm::Calibration cal = lm::default_calibration();  // thresholds 475
  Fault tick(const Tick& t) { return w.tick(t.left, t.right, 5, cal, t.u_pwm, flags(t), t.pings, t.faulted); }
  static uint8_t flags(const Tick& t) {
    return static_cast<uint8_t>((t.following ? lm::SensorWatch::kFollowing : 0) | (t.turning ? lm::SensorWatch::kTurning : 0) |
                                (t.lost ? lm::SensorWatch::kLost : 0));
  }
  // Ticks until a fault (or max); -1 if none. *f receives it.
  int ticks_until_fault(const Tick& t, Fault* f, int max = 2000) {
    for (int k = 1; k <= max; ++k)
      if ((*f = tick(t)) != Fault::None) return k;
    return -1;
  }
};

TEST(SensorWatch, LiveSensorsRaiseNothing) {
  Watch w;
  Fault f = Fault::None;
  Tick t = live(150, 300);  // both white: a quiet floor under a turning robot is no fault
  t.turning = true;
  t.u_pwm = 254;
  t.pings = 1;
  EXPECT_EQ(w.ticks_until_fault(t, &f), -1);
}

// A tick's readings all at a rail (>= 1018 or <= 5) for 250 ms: the ticks are
// 250 ms / tick_ms, rounded down (at least 1).
TEST(SensorWatch, RailAfterAQuarterSecond) {
  struct Case { uint16_t tick_ms; bool left; uint16_t value; int ticks; Fault fault; };
  const Case cases[] = {
      {20, true, 1023, 12, Fault::LeftRail},  {20, false, 1023, 12, Fault::RightRail},
      {20, true, 0, 12, Fault::LeftRail},     {20, false, 5, 12, Fault::RightRail},
      {20, true, 1018, 12, Fault::LeftRail},  {50, true, 1023, 5, Fault::LeftRail},
      {10, false, 0, 25, Fault::RightRail},   {250, true, 1023, 1, Fault::LeftRail},
      {1000, true, 1023, 1, Fault::LeftRail},
  };
  for (const auto& c : cases) {
    Watch w(c.tick_ms);
    Tick t = live();
    fill(c.left ? t.left : t.right, c.value);
    Fault f = Fault::None;
    EXPECT_EQ(w.ticks_until_fault(t, &f), c.ticks) << c.tick_ms << " ms, " << c.value;
    EXPECT_EQ(f, c.fault);
  }
}

TEST(SensorWatch, RailNeedsEverySampleAndEveryTick) {
  Watch w;
  Fault f = Fault::None;
  Tick t = live();
  fill(t.left, 1023);
  t.left[3] = 1017;  // one sample off the rail: a working sensor
  EXPECT_EQ(w.ticks_until_fault(t, &f, 200), -1);
  Tick rail = live();
  fill(rail.left, 1023);
  for (int k = 0; k < 11; ++k) ASSERT_EQ(w.tick(rail), Fault::None);
  EXPECT_EQ(w.tick(live()), Fault::None);  // one tick off the rail starts the count again
  EXPECT_EQ(w.ticks_until_fault(rail, &f), 12);
  Tick six = live(8);  // 6..10
  EXPECT_EQ(Watch().ticks_until_fault(six, &f, 200), -1);  // 6 is not the rail
}

// Tick k of a turn: the partner of a stuck sensor sweeps floor (150) and line
// (800), five ticks each.
void sweep(uint16_t* v, int k) { fill(v, (k / 5) % 2 ? 800 : 150); }

// A second of turning (4 x 250 ms of turning ticks) with readings within 1 LSB
// while the partner swung by 200 or more: stuck.
TEST(SensorWatch, StillWhileThePartnerSwingsIsStuck) {
  struct Case { uint16_t tick_ms; bool left; int ticks; Fault fault; };
  const Case cases[] = {{20, true, 48, Fault::LeftStuck},
                        {20, false, 48, Fault::RightStuck},
                        {50, true, 20, Fault::LeftStuck},
                        {10, false, 100, Fault::RightStuck}};
  for (const auto& c : cases) {
    Watch w(c.tick_ms);
    Tick t = live();
    t.turning = true;
    uint16_t* v = c.left ? t.left : t.right;
    for (int i = 0; i < 5; ++i) v[i] = static_cast<uint16_t>(400 + i % 2);  // 400, 401: within 1 LSB
    Fault f = Fault::None;
    int k = 0;
    for (; k < 2000 && f == Fault::None; ++k) {
      sweep(c.left ? t.right : t.left, k);
      f = w.tick(t);
    }
    EXPECT_EQ(k, c.ticks) << c.tick_ms;
    EXPECT_EQ(f, c.fault);
  }
}

// A sensor that reads black (at or above its threshold) through a second of
// turning while its partner swept floor and line is stuck, whatever its
// noise: the turn swept it over the floor too.
TEST(SensorWatch, BlackAllAlongATurnIsStuck) {
  auto ticks = [](Watch& w, Tick t, bool left, Fault* f) {
    t.turning = true;
    for (int k = 0; k < 1000; ++k) {
      Tick s = t;
      for (int i = 0; i < 5; ++i) (left ? s.right : s.left)[i] = static_cast<uint16_t>(((k / 5) % 2 ? 800 : 150) + i % 3);
      if ((*f = w.tick(s)) != Fault::None) return k + 1;
    }
    return -1;
  };
  for (const bool left : {true, false}) {
    Watch w;
    Fault f = Fault::None;
    EXPECT_EQ(ticks(w, live(900, 900), left, &f), 48);
    EXPECT_EQ(f, left ? Fault::LeftStuck : Fault::RightStuck);
  }
  // Its threshold, from the calibration: 475 is black at the default levels...
  Watch at;
  Fault f = Fault::None;
  EXPECT_EQ(ticks(at, live(477, 150), true, &f), 48);  // 475..479: a live sensor (not flat)
  // ...and white when the calibration puts the threshold above it.
  Watch higher;
  higher.cal.left = lm::SensorCal{300, 700};
  EXPECT_EQ(ticks(higher, live(477, 150), true, &f), -1);
}

// Black all along a turn with a quiet partner: the robot holds the line under
// one sensor through a curve its turn matches (the twin's nominal robot at
// PWM 150 on the paper track, before this rule: `# fault: right IR stuck` on 2
// of 40 robots). No fault, however long.
TEST(SensorWatch, BlackThroughACurveWithAQuietPartnerIsNoFault) {
  for (const bool left : {true, false}) {
    Watch w;
    Tick t = live(left ? 810 : 137, left ? 137 : 810);
    t.turning = true;
    Fault f = Fault::None;
    EXPECT_EQ(w.ticks_until_fault(t, &f, 1000), -1) << left;
  }
}

TEST(SensorWatch, NotStuckWhenNotTurningOrWhenMoving) {
  Fault f = Fault::None;
  Tick still = live();
  for (int i = 0; i < 5; ++i) still.left[i] = static_cast<uint16_t>(400 + (i % 2));  // 1 LSB: quiet, not flat
  still.turning = false;  // a robot driving straight over uniform floor
  Watch straight;
  for (int k = 0; k < 1000; ++k) {
    sweep(still.right, k);
    ASSERT_EQ(straight.tick(still), Fault::None) << k;
  }
  // Both quiet while turning: a plain floor, no fault.
  Tick quiet = still;
  fill(quiet.right, 300);
  quiet.right[2] = 301;
  quiet.turning = true;
  EXPECT_EQ(Watch().ticks_until_fault(quiet, &f, 1000), -1);
  // 2 LSB apart while the partner swings: not stuck.
  Tick two = quiet;
  for (int i = 0; i < 5; ++i) two.left[i] = static_cast<uint16_t>(400 + (i % 3));
  Watch w2;
  for (int k = 0; k < 1000; ++k) {
    sweep(two.right, k);
    ASSERT_EQ(w2.tick(two), Fault::None) << k;
  }
  // Turning ticks count toward the second even with straight ticks between.
  Watch w;
  Tick turning = still;
  turning.turning = true;
  int k = 0;
  for (f = Fault::None; k < 1000 && f == Fault::None; ++k) {
    Tick t = k % 2 ? turning : still;
    sweep(t.right, k);
    f = w.tick(t);
  }
  EXPECT_EQ(f, Fault::LeftStuck);
  EXPECT_EQ(k, 96);  // the 48th turning tick
}

// The 5 samples of one tick 300 LSB or more apart, in 3 of the last 5 ticks.
TEST(SensorWatch, NoisyThreeTicksInFive) {
  Tick noisy = live();
  noisy.left[1] = static_cast<uint16_t>(noisy.left[0] + 300);
  Tick noisy_r = live();
  noisy_r.right[2] = static_cast<uint16_t>(noisy_r.right[0] + 305);
  Tick almost = live();
  almost.left[1] = static_cast<uint16_t>(almost.left[2] + 299);  // 299 apart: a line edge, not noise
  const Tick ok = live();
  struct Case { const char* pattern; Fault fault; int at; };
  // n: noisy tick, r: noisy right, a: 299 apart, .: quiet
  const Case cases[] = {
      {"nnn", Fault::LeftNoisy, 3},     {"n.n.n", Fault::LeftNoisy, 5}, {"nn..n", Fault::LeftNoisy, 5},
      {"n...nn", Fault::None, 0},       {"n..n..n..n", Fault::None, 0}, {"aaaaaaa", Fault::None, 0},
      {"rrr", Fault::RightNoisy, 3},
  };
  for (const auto& c : cases) {
    Watch w;
    Fault f = Fault::None;
    int at = 0;
    for (int k = 0; c.pattern[k] && f == Fault::None; ++k) {
      const char p = c.pattern[k];
      f = w.tick(p == 'n' ? noisy : p == 'r' ? noisy_r : p == 'a' ? almost : ok);
      at = k + 1;
    }
    EXPECT_EQ(f, c.fault) << c.pattern;
    if (c.fault != Fault::None) {
      EXPECT_EQ(at, c.at) << c.pattern;
    }
  }
}

// |u| at the 255 limit for 2 s while following (8 x 250 ms).
TEST(SensorWatch, SteeringSaturatedForTwoSeconds) {
  struct Case { uint16_t tick_ms; int16_t u; bool following; int ticks; };
  const Case cases[] = {{20, 255, true, 96},  {20, -255, true, 96}, {50, 255, true, 40},
                        {20, 254, true, -1},  {20, 255, false, -1}, {20, 300, true, 96}};
  for (const auto& c : cases) {
    Watch w(c.tick_ms);
    Tick t = live();
    t.u_pwm = c.u;
    t.following = c.following;
    Fault f = Fault::None;
    EXPECT_EQ(w.ticks_until_fault(t, &f, 500), c.ticks) << c.tick_ms << " " << c.u << " " << c.following;
    if (c.ticks > 0) {
      EXPECT_EQ(f, Fault::Steering);
    }
  }
  // A tick off the limit starts it again.
  Watch w;
  Tick sat = live();
  sat.u_pwm = 255;
  for (int k = 0; k < 95; ++k) ASSERT_EQ(w.tick(sat), Fault::None);
  Tick off = sat;
  off.u_pwm = 200;
  EXPECT_EQ(w.tick(off), Fault::None);
  Fault f = Fault::None;
  EXPECT_EQ(w.ticks_until_fault(sat, &f), 96);
}

// kSilentPings faulted pings in a row (no response, ECHO stuck high): Sonar.
TEST(SensorWatch, SonarAfterTenFaultedPings) {
  struct Case { uint8_t pings, faulted; int ticks; };
  const Case cases[] = {{1, 1, 10}, {2, 2, 5}, {3, 3, 4}, {1, 0, -1}, {2, 1, -1}, {0, 0, -1}};
  for (const auto& c : cases) {
    Watch w;
    Tick t = live();
    t.pings = c.pings;
    t.faulted = c.faulted;
    Fault f = Fault::None;
    EXPECT_EQ(w.ticks_until_fault(t, &f, 300), c.ticks) << int(c.pings) << "/" << int(c.faulted);
    if (c.ticks > 0) {
      EXPECT_EQ(f, Fault::Sonar);
    }
  }
}

// An answered ping ends the run of faulted ones; ticks without a ping keep it.
TEST(SensorWatch, AnAnsweredPingResetsTheSonarCount) {
  Watch w;
  Tick faulted = live();
  faulted.pings = 1;
  faulted.faulted = 1;
  Tick answered = live();
  answered.pings = 1;
  Tick quiet = live();
  for (int k = 0; k < 9; ++k) ASSERT_EQ(w.tick(faulted), Fault::None);
  ASSERT_EQ(w.tick(quiet), Fault::None);  // no ping this tick: the run goes on
  EXPECT_EQ(w.tick(faulted), Fault::Sonar);
  w.w.reset();
  for (int k = 0; k < 9; ++k) ASSERT_EQ(w.tick(faulted), Fault::None);
  ASSERT_EQ(w.tick(answered), Fault::None);
  Fault f = Fault::None;
  EXPECT_EQ(w.ticks_until_fault(faulted, &f), 10);
}

// SEARCH entered 5 times within 5 s (20 quarter seconds of whole ticks: 240
// ticks of 20 ms, 500 of 10 ms), counted leakily: each entry adds a window,
// each tick takes one away, over 4 windows is a fault. A stalled wheel pivots
// the robot off the line each time SEARCH finds it (every 0.8 s on the twin);
// the tuned robot at PWM 255 on curves15 loses it 3 times in 3 s at most.
TEST(SensorWatch, LineLostFiveTimesWithinFiveSeconds) {
  struct Case { uint16_t tick_ms; int first, every; int ticks; };  // SEARCH entries at first + k * every
  const Case cases[] = {
      {20, 1, 1, 5},      // five at once: 5 x 240 - 4 > 960
      {20, 1, 48, 193},   // every 0.96 s: 240 + 4 x 192 = 1008, at the fifth
      {20, 1, 60, 301},   // every 1.2 s: 240 + 4 x 180 = 960 is not over: the sixth
      {20, 1, 40, 161},   // the stalled wheel's 0.8 s
      {20, 1, 240, -1},   // one per window for ever: never
      {20, 1, 200, 3801}, // every 4 s: +40 a loss, over 960 at the 20th
      {10, 1, 100, 401},  // 500 + 4 x 400 = 2100 > 2000
  };
  for (const auto& c : cases) {
    Watch w(c.tick_ms);
    Tick t = live();
    int at = -1;
    for (int k = 1; k <= 6000 && at < 0; ++k) {
      t.lost = k >= c.first && (k - c.first) % c.every == 0;
      if (w.tick(t) != Fault::None) at = k;
    }
    EXPECT_EQ(at, c.ticks) << c.tick_ms << " ms, every " << c.every;
  }
  // The tuned robot on curves15 at PWM 255, seed 7 (lmsim run): SEARCH at 14.67, 16.95, 17.61 and 21.51 s.
  Watch w;
  Tick t = live();
  for (int k = 0; k <= 1000; ++k) {
    t.lost = k == 0 || k == 114 || k == 147 || k == 342;
    ASSERT_EQ(w.tick(t), Fault::None) << k;
  }
  Tick lost = live();
  lost.lost = true;
  for (int k = 0; k < 4; ++k) ASSERT_EQ(w.tick(lost), Fault::None) << k;
  EXPECT_EQ(w.tick(lost), Fault::Losses);
  w.w.reset();
  for (int k = 0; k < 4; ++k) EXPECT_EQ(w.tick(lost), Fault::None) << k;
}

// Order when several are wrong at once: the left sensor, the right, steering, sonar.
TEST(SensorWatch, FaultPriority) {
  Tick t = live();
  fill(t.left, 1023);
  fill(t.right, 0);
  t.u_pwm = 255;
  t.pings = 1;
  t.faulted = 1;
  Watch w(250);  // everything within one tick... except what counts pings and seconds
  EXPECT_EQ(w.tick(t), Fault::LeftRail);
  Tick r = t;
  r.left[0] = 400;
  EXPECT_EQ(w.tick(r), Fault::RightRail);
  Watch s(250);
  Tick steer = live();
  steer.u_pwm = 255;
  steer.pings = 1;
  steer.faulted = 1;
  Fault f = Fault::None;
  EXPECT_EQ(s.ticks_until_fault(steer, &f), 8);  // 8 quarters: 8 ticks of 250 ms, before 10 pings
  EXPECT_EQ(f, Fault::Steering);
}

// reset() (at `go`) forgets every count.
TEST(SensorWatch, ResetForgetsEverything) {
  Watch w;
  Tick bad = live();
  fill(bad.left, 1023);
  bad.u_pwm = 255;
  bad.pings = 1;
  bad.faulted = 1;
  for (int k = 0; k < 9; ++k) ASSERT_EQ(w.tick(bad), Fault::None);
  w.w.reset();
  Fault f = Fault::None;
  EXPECT_EQ(w.ticks_until_fault(bad, &f), 10);  // sonar: 10 again (the rail's 12 after it)
  EXPECT_EQ(f, Fault::Sonar);
}

// No samples this tick (n = 0): no rail, no noise.
TEST(SensorWatch, NoSamplesNoSensorFault) {
  lm::SensorWatch w;
  w.configure(20);
  w.reset();
  for (int k = 0; k < 100; ++k) ASSERT_EQ(w.tick(nullptr, nullptr, 0, lm::default_calibration(), 0, lm::SensorWatch::kFollowing, 0, 0), Fault::None) << k;
}

}  // namespace

// IR flat: a sensor whose every sample holds one value for 500 ms (24 ticks
// of 20 ms after the first) is stuck, turning or not; a real one is never
// noise-free. One LSB of change between ticks is a live sensor.
TEST(SensorWatch, FlatSensorIsStuck) {
  Watch w;
  Fault f = Fault::None;
  Tick t = live(300, 300);
  fill(t.left, 700);  // held, away from both rails
  EXPECT_EQ(w.ticks_until_fault(t, &f), 25);
  EXPECT_EQ(f, Fault::LeftStuck);
  Watch r;
  Tick u = live(300, 300);
  fill(u.right, 40);
  EXPECT_EQ(r.ticks_until_fault(u, &f), 25);
  EXPECT_EQ(f, Fault::RightStuck);
}

TEST(SensorWatch, SensorChangingByOneLsbIsNotFlat) {
  Watch w;
  Tick a = live(300, 300), b = live(300, 300);
  fill(a.left, 700);
  fill(b.left, 701);
  for (int k = 0; k < 500; ++k) ASSERT_EQ(w.tick(k % 2 ? a : b), Fault::None) << k;
}
