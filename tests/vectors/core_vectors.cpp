#include "core_vectors.h"

#include "core/calibration.h"
#include "core/config.h"
#include "core/fixed_point.h"
#include "core/line_estimator.h"
#include "core/median_filter.h"
#include "core/motor_command.h"
#include "core/obstacle_fsm.h"
#include "core/pid.h"
#include "core/pilot.h"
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
    h.add(out.left.threshold);
    h.add(out.right.white);
    h.add(c.white(0).sigma_x10());
    h.add(static_cast<int32_t>(c.black(1).variance_x100()));
  }
  sink("calibration", h.h);
}

void line(VectorSink sink, Rng& rng) {
  Hash h;
  Calibration cal;
  cal.left = {120, 830, 475};
  cal.right = {160, 790, 475};
  LineEstimator est;
  for (int mode = 0; mode < 2; ++mode) {
    est.configure(static_cast<LineMode>(mode), cal);
    est.reset();
    for (int i = 0; i < 300; ++i) {
      const LineReading r = est.update(static_cast<uint16_t>(rng.range(0, 1023)), static_cast<uint16_t>(rng.range(0, 1023)));
      h.add(r.error_permille);
      h.add(r.seen);
      h.add(r.left_permille);
    }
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
    d.add(r, static_cast<uint16_t>(rng.range(20, 4000)));
    h.add(v);
    h.add(static_cast<int32_t>(r.status));
    h.add(r.distance_mm);
    h.add(d.streak());
  }
  sink("ultrasonic", h.h);
}

void fsm(VectorSink sink, Rng& rng) {
  Hash h;
  for (int trial = 0; trial < 8; ++trial) {
    Config c = trial % 2 ? tuned_config() : paper_config();
    c.tick_ms = static_cast<uint16_t>(rng.range(10, 100));
    c.recover_start_radius_mm = static_cast<uint16_t>(rng.range(0, 2000));
    c.recover_radius_mm = static_cast<uint16_t>(rng.range(0, 2000));
    c.search_timeout_ms = static_cast<uint16_t>(rng.range(0, 3000));
    ObstacleFsm f;
    f.configure(c);
    f.start(static_cast<State>(rng.range(0, 4)));
    for (int k = 0; k < 300; ++k) {
      const FsmOutput o = f.step({rng.range(0, 3) != 0, static_cast<int16_t>(rng.range(-500, 500)),
                                  static_cast<uint8_t>(rng.range(0, 3) == 0 ? rng.range(0, 8) : 0)});
      h.add(static_cast<int32_t>(o.state));
      h.add(o.command.left_pwm);
      h.add(o.command.right_pwm);
      h.add(o.command.brake);
      h.add(o.gave_up);
    }
  }
  sink("obstacle_fsm", h.h);
}

void pilot(VectorSink sink, Rng& rng) {
  Hash h;
  Calibration cal = default_calibration();
  for (int trial = 0; trial < 4; ++trial) {
    Config c = trial % 2 ? tuned_config() : paper_config();
    if (trial >= 2) c.controller = ControllerKind::OnOff;
    Pilot p;
    p.configure(c, cal);
    p.start();
    for (int k = 0; k < 150; ++k) {
      uint16_t l[5], r[5];
      for (int i = 0; i < 5; ++i) {
        l[i] = static_cast<uint16_t>(rng.range(100, 900));
        r[i] = static_cast<uint16_t>(rng.range(100, 900));
      }
      EchoSample e[2] = {{EchoStatus::Ok, static_cast<uint16_t>(rng.range(500, 3000))}, {EchoStatus::NoEcho, 0}};
      const PilotOutputs o = p.tick({l, r, c.samples_per_tick, e, static_cast<uint8_t>(rng.range(0, 2))});
      h.add(o.left_filtered);
      h.add(o.line.error_permille);
      h.add(o.u_pwm);
      h.add(static_cast<int32_t>(o.state));
      h.add(o.command.left_pwm);
      h.add(o.command.right_pwm);
      h.add(o.range.distance_mm);
    }
  }
  sink("pilot", h.h);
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
  fsm(sink, rng);
  pilot(sink, rng);
}

}  // namespace lm
