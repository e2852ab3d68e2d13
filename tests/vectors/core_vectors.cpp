#include "core_vectors.h"

#include "core/auto_cal.h"
#include "core/calibration.h"
#include "core/config.h"
#include "core/fixed_point.h"
#include "core/line_estimator.h"
#include "core/median_filter.h"
#include "core/motor_command.h"
#include "core/obstacle_fsm.h"
#include "core/pid.h"
#include "core/pilot.h"
#include "core/relay_tune.h"
#include "core/robot_model.h"
#include "core/sensor_watch.h"
#include "core/ultrasonic.h"
#include "core/ziegler_nichols.h"

namespace lm {
namespace {

// xorshift32: the same sequence on both targets (explicit 32-bit types).
struct Rng {
  uint32_t s = 2463534242UL;
  uint32_t next() {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    return s;
  }
  int32_t range(int32_t lo, int32_t hi) {  // inclusive
    return lo + static_cast<int32_t>(next() % static_cast<uint32_t>(hi - lo + 1));
  }
};

// FNV-1a over 32-bit values.
struct Hash {
  uint32_t h = 2166136261UL;
  void add(int32_t v) {
    const uint32_t u = static_cast<uint32_t>(v);
    for (uint8_t i = 0; i < 4; ++i) {
      h ^= (u >> (8 * i)) & 0xFF;
      h *= 16777619UL;
    }
  }
};

void fixed_point(VectorSink sink, Rng& rng) {
  Hash h;
  for (int i = 0; i < 400; ++i) {
    h.add(div_round(static_cast<int32_t>(rng.next()), rng.range(1, 100000)));
    h.add(isqrt32(rng.next()));
  }
  sink("fixed_point", h.h);
}

void median(VectorSink sink, Rng& rng) {
  Hash h;
  MedianFilter<5> f;
  for (int i = 0; i < 400; ++i) {
    if (rng.range(0, 50) == 0) f.reset();
    f.push(static_cast<uint16_t>(rng.range(0, 1023)));
    h.add(f.value());
  }
  sink("median_filter", h.h);
}

void calibration(VectorSink sink, Rng& rng) {
  Hash h;
  for (int trial = 0; trial < 30; ++trial) {
    Calibrator c;
    const int32_t w = rng.range(0, 600), b = rng.range(0, 1023), spread = rng.range(0, 20);
    for (int i = 0; i < 50; ++i) {
      c.add_white(static_cast<uint16_t>(clamp32(w + rng.range(-spread, spread), 0, 1023)),
                  static_cast<uint16_t>(clamp32(w + rng.range(-spread, spread), 0, 1023)));
      c.add_black(static_cast<uint16_t>(clamp32(b + rng.range(-spread, spread), 0, 1023)),
                  static_cast<uint16_t>(clamp32(b + rng.range(-spread, spread), 0, 1023)));
    }
    Calibration out = default_calibration();
    const CalCheck check = c.verify(CalLimits{}, &out);
    h.add(static_cast<int32_t>(check.status));
    h.add(check.sensor);
    h.add(threshold(out.left));
    h.add(out.right.white);
    h.add(c.white(0).sigma_x10());
    h.add(static_cast<int32_t>(c.black(1).variance_x100()));
  }
  sink("calibration", h.h);
}

void line(VectorSink sink, Rng& rng) {
  Hash h;
  Calibration cal;
  cal.left = {120, 830};
  cal.right = {160, 790};
  LineEstimator est;
  for (int mode = 0; mode < 2; ++mode) {
    est.configure(static_cast<LineMode>(mode), cal, static_cast<uint16_t>(rng.range(10, 100)));
    est.reset();
    for (int i = 0; i < 300; ++i) {
      if (rng.range(0, 60) == 0) est.forget();
      // Mostly white, now and then a sensor over the line: the between and lost rules run.
      const uint16_t l = static_cast<uint16_t>(rng.range(0, 3) == 0 ? rng.range(0, 1023) : rng.range(100, 200));
      const uint16_t r = static_cast<uint16_t>(rng.range(0, 3) == 0 ? rng.range(0, 1023) : rng.range(140, 240));
      const LineReading reading = est.update(l, r);
      h.add(reading.error_permille);
      h.add(reading.seen);
      h.add(blackness_permille(l, cal.left));
    }
  }
  for (int i = 0; i < 100; ++i) {
    const SensorCal c{static_cast<uint16_t>(rng.range(0, 1023)), static_cast<uint16_t>(rng.range(0, 1023))};
    h.add(blackness_scale(c));
    h.add(blackness_permille(static_cast<uint16_t>(rng.range(0, 1023)), c));
  }
  sink("line_estimator", h.h);
}

void pid(VectorSink sink, Rng& rng) {
  Hash h;
  for (int trial = 0; trial < 20; ++trial) {
    Pid p;
    const PidGains g{rng.range(0, 1000000), rng.range(0, 1000000), rng.range(0, 100000)};
    const uint16_t dt = static_cast<uint16_t>(rng.range(1, 1000));
    const int32_t limit = rng.range(0, 1000000);
    const int16_t out = static_cast<int16_t>(rng.range(0, 255));
    const bool cond = rng.range(0, 1) != 0;
    p.configure(g, dt, limit, out, cond);
    p.reset(static_cast<int16_t>(rng.range(-500, 500)));
    for (int k = 0; k < 40; ++k) {
      if (k == 20) p.configure({rng.range(0, 1000000), rng.range(0, 1000000), rng.range(0, 100000)}, dt, limit, out, cond);
      h.add(p.step(static_cast<int16_t>(rng.range(-1000, 1000))));
      h.add(p.i_term_q8());  // the integral, exactly
    }
  }
  sink("pid", h.h);
}

void mixing(VectorSink sink, Rng& rng) {
  Hash h;
  for (int i = 0; i < 300; ++i) {
    const MotorCommand c = mix(static_cast<uint8_t>(rng.range(0, 255)), static_cast<int16_t>(rng.range(-255, 255)),
                               rng.range(0, 1) != 0);
    h.add(c.left_pwm);
    h.add(c.right_pwm);
  }
  sink("motor_command", h.h);
}

void zn(VectorSink sink, Rng& rng) {
  Hash h;
  for (int i = 0; i < 200; ++i) {
    const PidGains g = ziegler_nichols_classic(rng.range(-10, 1000000), rng.range(-10, 10000));
    h.add(g.kp_milli);
    h.add(g.ki_milli);
    h.add(g.kd_milli);
  }
  sink("ziegler_nichols", h.h);
}

void ultrasonic(VectorSink sink, Rng& rng) {
  Hash h;
  ObstacleDebounce d;
  for (int i = 0; i < 300; ++i) {
    const uint16_t v = speed_of_sound_cm_s(static_cast<int16_t>(rng.range(-500, 1100)));
    const EchoSample e{static_cast<EchoStatus>(rng.range(0, 3)), static_cast<uint16_t>(rng.range(0, 65535))};
    const Range r = echo_to_range(e, v);
    if (i % 100 == 0) d.reset();
    const uint8_t window = static_cast<uint8_t>(i < 150 ? 0 : rng.range(1, 8));
    d.add(r, static_cast<uint16_t>(rng.range(20, 4000)), static_cast<uint8_t>(rng.range(0, 2)), window);
    h.add(v);
    h.add(static_cast<int32_t>(r.status));
    h.add(r.distance_mm);
    h.add(d.count());
    h.add(d.last_clear());
  }
  sink("ultrasonic", h.h);
}

// A robot within the firmware's ranges (params.cpp), its two spin duties at
// least 30 apart (robot_model_test.cpp: closer ones can overflow move_ticks).
Robot random_robot(Rng& rng) {
  Robot r = nominal_robot();
  r.spin_slow_ms = static_cast<uint16_t>(rng.range(500, 10000));
  r.spin_fast_ms = static_cast<uint16_t>(rng.range(500, 10000));
  r.trim_permille = static_cast<int16_t>(rng.range(-500, 500));
  r.wheel_track_mm = static_cast<uint16_t>(rng.range(50, 500));
  r.cal_pwm = static_cast<uint8_t>(rng.range(20, 120));
  r.cal_fast_pwm = static_cast<uint8_t>(r.cal_pwm + rng.range(30, 135));
  return r;
}

void robot_model(VectorSink sink, Rng& rng) {
  Hash h;
  for (int trial = 0; trial < 40; ++trial) {
    const Robot r = trial == 0 ? nominal_robot() : random_robot(rng);
    for (int i = 0; i < 10; ++i) {
      const uint8_t pwm = static_cast<uint8_t>(rng.range(0, 255));
      const uint16_t tick = static_cast<uint16_t>(rng.range(0, 1000));
      h.add(spin_rate_deg_s(r, pwm));
      h.add(turn_ticks(r, static_cast<uint16_t>(rng.range(0, 720)), pwm, tick));
      h.add(move_ticks(r, static_cast<uint16_t>(rng.range(0, 2000)), pwm, tick));
      const MotorCommand c = trimmed(r, MotorCommand{static_cast<int16_t>(rng.range(-255, 255)),
                                                     static_cast<int16_t>(rng.range(-255, 255)), rng.range(0, 1) != 0});
      h.add(c.left_pwm);
      h.add(c.right_pwm);
      h.add(c.brake);
      h.add(straight(r, static_cast<int16_t>(rng.range(-255, 255))).right_pwm);
      // Sums of a few ticks up to the longest straight (the scaling past 2^20, totals below 2^24).
      const int32_t scale = i % 3 == 0 ? 1 : (i % 3 == 1 ? 200 : 30000);
      h.add(trim_from_wheels(static_cast<uint32_t>(rng.range(0, 255)) * static_cast<uint32_t>(scale),
                             static_cast<uint32_t>(rng.range(0, 255)) * static_cast<uint32_t>(scale)));
    }
  }
  sink("robot_model", h.h);
}

void fsm(VectorSink sink, Rng& rng) {
  Hash h;
  for (int trial = 0; trial < 8; ++trial) {
    Config c = trial % 2 ? tuned_config() : paper_config();
    c.tick_ms = static_cast<uint16_t>(rng.range(10, 100));
    c.recover_start_radius_mm = static_cast<uint16_t>(rng.range(0, 2000));
    c.recover_radius_mm = static_cast<uint16_t>(rng.range(0, 2000));
    c.search_timeout_ms = static_cast<uint16_t>(rng.range(0, 3000));
    c.avoid_tries = static_cast<uint8_t>(rng.range(0, 3));
    c.avoid_return_deg = static_cast<uint16_t>(rng.range(0, 180));
    c.avoid_pass_mm = static_cast<uint16_t>(rng.range(0, 500));
    const Robot robot = random_robot(rng);
    ObstacleFsm f;
    f.configure(c, robot);
    f.start(static_cast<State>(rng.range(0, 4)));
    for (int k = 0; k < 300; ++k) {
      const FsmOutput o = f.step({rng.range(0, 3) != 0, static_cast<int16_t>(rng.range(-500, 500)),
                                  static_cast<uint8_t>(rng.range(0, 3) == 0 ? rng.range(0, 8) : 0),
                                  rng.range(0, 7) == 0});
      h.add(static_cast<int32_t>(o.state));
      h.add(o.entered);
      h.add(o.command.left_pwm);
      h.add(o.command.right_pwm);
      h.add(o.command.brake);
      h.add(static_cast<int32_t>(o.gave_up));
      h.add(static_cast<int32_t>(f.avoid_phase()));
      h.add(f.avoid_tries());
    }
  }
  sink("obstacle_fsm", h.h);
}

void pilot(VectorSink sink, Rng& rng) {
  Hash h;
  Calibration cal = default_calibration();
  for (int trial = 0; trial < 6; ++trial) {
    Config c = trial % 2 ? tuned_config() : paper_config();
    if (trial == 2 || trial == 3) c.controller = ControllerKind::OnOff;
    c.base_pwm = static_cast<uint8_t>(rng.range(60, 255));  // gain_ref_pwm scales the tuned gains
    const Robot robot = random_robot(rng);
    const Pilot::Mode mode = trial >= 4 ? Pilot::Mode::Tune : Pilot::Mode::Follow;
    Pilot p;
    p.configure(c, cal, robot);
    p.start(mode);
    for (int k = 0; k < 150; ++k) {
      if (!p.running()) p.start(mode);  // stopped by itself (a fault, a give-up): go again
      uint16_t l[5], r[5];
      const int32_t lm = rng.range(100, 900), rm = rng.range(100, 900);
      for (int i = 0; i < 5; ++i) {
        l[i] = static_cast<uint16_t>(rng.range(0, 15) == 0 ? rng.range(0, 1023) : lm + rng.range(-3, 3));
        r[i] = static_cast<uint16_t>(rng.range(0, 15) == 0 ? rng.range(0, 1023) : rm + rng.range(-3, 3));
      }
      EchoSample e[2] = {{EchoStatus::Ok, static_cast<uint16_t>(rng.range(500, 3000))},
                         {static_cast<EchoStatus>(rng.range(1, 3)), 0}};
      PilotOutputs o;
      p.tick({l, r, c.samples_per_tick, e, static_cast<uint8_t>(rng.range(0, 2))}, o);
      h.add(o.left_filtered);
      h.add(o.line.error_permille);
      h.add(o.u_pwm);
      h.add(static_cast<int32_t>(o.state));
      h.add(static_cast<int32_t>(o.shown));
      h.add(static_cast<int32_t>(o.stopped));
      h.add(static_cast<int32_t>(o.fault));
      h.add(o.command.left_pwm);
      h.add(o.command.right_pwm);
      h.add(o.command.brake);
      h.add(o.range.distance_mm);
    }
  }
  sink("pilot", h.h);
}

void sensor_watch(VectorSink sink, Rng& rng) {
  Hash h;
  SensorWatch w;
  for (int trial = 0; trial < 6; ++trial) {
    w.configure(static_cast<uint16_t>(rng.range(0, 300)));
    w.reset();
    const int32_t fault_odds = rng.range(2, 40);  // how often a tick is broken in some way
    for (int k = 0; k < 150; ++k) {
      uint16_t l[5], r[5];
      const int32_t base_l = rng.range(0, 20) == 0 ? rng.range(0, 1) * 1023 : rng.range(100, 900);
      const int32_t base_r = rng.range(0, 20) == 0 ? rng.range(0, 1) * 1023 : rng.range(100, 900);
      const bool broken = rng.range(0, fault_odds) == 0;
      for (int i = 0; i < 5; ++i) {
        l[i] = static_cast<uint16_t>(clamp32(base_l + (broken ? rng.range(-400, 400) : rng.range(-1, 1)), 0, 1023));
        r[i] = static_cast<uint16_t>(clamp32(base_r + rng.range(-1, 1), 0, 1023));
      }
      const uint8_t pings = static_cast<uint8_t>(rng.range(0, 2));
      const uint8_t faulted = static_cast<uint8_t>(rng.range(0, 3) == 0 ? 0 : pings);
      const uint16_t white = static_cast<uint16_t>(rng.range(50, 400));
      const Calibration cal{SensorCal{white, static_cast<uint16_t>(white + rng.range(100, 600))},
                            SensorCal{white, static_cast<uint16_t>(white + 300)}};
      const Fault f = w.tick(l, r, static_cast<uint8_t>(rng.range(0, 5)), cal, static_cast<int16_t>(rng.range(-300, 300)),
                             static_cast<uint8_t>((rng.range(0, 3) != 0 ? SensorWatch::kFollowing : 0) |
                                                  (rng.range(0, 1) != 0 ? SensorWatch::kTurning : 0) |
                                                  (rng.range(0, 60) == 0 ? SensorWatch::kLost : 0)),
                             pings, faulted);
      h.add(static_cast<int32_t>(f));
      if (f != Fault::None) w.reset();
    }
  }
  sink("sensor_watch", h.h);
}

// `cal auto` on a robot spinning over a straight line, in integers: the heading
// in 0.1 degree, advancing (pwm - 17) * 2 / 3 per tick; a sensor reads black
// within 9.3 degrees of where it crosses the line (the right one at 14 and 194
// degrees, the left at 166 and 346), white elsewhere, with a few LSB of noise.
void auto_cal(VectorSink sink, Rng& rng) {
  Hash h;
  for (int trial = 0; trial < 4; ++trial) {
    Config c = tuned_config();
    c.tick_ms = static_cast<uint16_t>(rng.range(15, 30));
    Robot robot = nominal_robot();
    Calibrator samples;
    Calibration levels = default_calibration();
    const int32_t white = rng.range(100, 300), black = rng.range(600, 900);
    const bool line = trial != 3;  // the last has no line: NoLine
    const int32_t bias = rng.range(-20, 20);
    const int32_t lose_at = trial == 2 ? rng.range(5, 60) : 10000;  // the third loses the line on the straight
    AutoCal a;
    a.start(c, &robot, &samples, &levels);
    int32_t heading = 0;  // 0.1 degree, counter-clockwise
    for (int k = 0; k < 1500 && a.running(); ++k) {
      uint16_t l[5], r[5];
      const bool straight = a.step() == AutoCal::Step::Straight;
      const int32_t half = ((heading % 1800) + 1800) % 1800;  // heading modulo 180 degrees
      const bool over_r = line && !straight && half >= 140 - 93 && half <= 140 + 93;
      const bool over_l = line && !straight && half >= 1660 - 93 && half <= 1660 + 93;
      for (int i = 0; i < 5; ++i) {
        l[i] = static_cast<uint16_t>((over_l ? black : (straight ? (3 * black + 5 * white) / 8 : white)) + rng.range(-2, 2));
        r[i] = static_cast<uint16_t>((over_r ? black : white) + rng.range(-2, 2));
      }
      const AutoCal::Drive d = a.tick(l[2], r[2], l, r, 5, k < lose_at);
      if (d.follow) {  // weaving: the steering switches side every few ticks
        const int16_t u = static_cast<int16_t>(bias + ((k / 7) % 2 ? 40 : -40) + rng.range(-3, 3));
        a.steered(MotorCommand{static_cast<int16_t>(100 + u), static_cast<int16_t>(100 - u), false},
                  static_cast<int16_t>(-u * 10));  // steering right: the line is on the right
      }
      h.add(d.follow);
      h.add(d.pwm);
      h.add(d.command.left_pwm);
      h.add(d.command.right_pwm);
      const int16_t p = d.command.right_pwm;
      if (!d.follow && p == -d.command.left_pwm) heading += (p > 0 ? 1 : -1) * ((p > 0 ? p : -p) - 17) * 2 / 3;
    }
    h.add(static_cast<int32_t>(a.step()));
    h.add(static_cast<int32_t>(a.check().status));
    h.add(robot.spin_slow_ms);
    h.add(robot.spin_fast_ms);
    h.add(robot.trim_permille);
    h.add(robot.measured);
    h.add(levels.left.white);
    h.add(levels.left.black);
    h.add(levels.right.white);
    h.add(levels.right.black);
    h.add(samples.black(1).sigma_x10());
  }
  sink("auto_cal", h.h);
}

// `tune` on a triangle-wave error of random amplitude and period, with noise.
void relay_tune(VectorSink sink, Rng& rng) {
  Hash h;
  for (int trial = 0; trial < 8; ++trial) {
    Config c = tuned_config();
    c.tick_ms = static_cast<uint16_t>(rng.range(20, 50));
    c.onoff_pwm = static_cast<uint8_t>(rng.range(20, 120));
    const int32_t amplitude = rng.range(trial == 0 ? 10 : 100, 600), period = rng.range(6, 60);
    const int32_t lose_at = trial == 1 ? rng.range(10, 200) : 100000;
    RelayTune t;
    t.start(c);
    for (int32_t k = 0; k < 2000 && t.running(); ++k) {
      const int32_t phase = k % period;  // up for the first half, down for the second
      const int32_t tri = phase < period / 2 ? -amplitude + 4 * amplitude * phase / period
                                             : 3 * amplitude - 4 * amplitude * phase / period;
      h.add(t.step(static_cast<int16_t>(tri + rng.range(-20, 20)), k < lose_at));
    }
    h.add(t.done());
    h.add(t.lost_line());
    h.add(t.failed());
    h.add(t.ku_milli());
    h.add(t.tu_ms());
    h.add(t.amplitude_permille());
    const PidGains g = t.gains();
    h.add(g.kp_milli);
    h.add(g.ki_milli);
    h.add(g.kd_milli);
  }
  sink("relay_tune", h.h);
}

}  // namespace

void run_core_vectors(VectorSink sink) {
  Rng rng;
  fixed_point(sink, rng);
  median(sink, rng);
  calibration(sink, rng);
  line(sink, rng);
  pid(sink, rng);
  mixing(sink, rng);
  zn(sink, rng);
  ultrasonic(sink, rng);
  robot_model(sink, rng);
  fsm(sink, rng);
  pilot(sink, rng);
  sensor_watch(sink, rng);
  auto_cal(sink, rng);
  relay_tune(sink, rng);
}

}  // namespace lm
