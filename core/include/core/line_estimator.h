// Line position from the two TCRT5000 readings.
//
// Sign convention (both modes): error e > 0 means the line is LEFT of the
// robot's centre, e < 0 right of it, carried as permille: |e| <= 500 while a
// sensor sees the line (the paper's e in -0.5..0.5); the weighted mode reports
// +-1000 when the line is lost outside a sensor, one sensor spacing further. This is the paper's e = (S_L - S_R) / 2. To turn toward the line
// the mixer must then slow the LEFT wheel for e > 0 (v_L = base - u); the paper
// prints v_L = base + u, which turns away (Config::steer_toward = 0).
//
// Binary (paper): S = 1 when V > V_th; e = (S_L - S_R)/2 x 1000; the line is
//   "seen" when either sensor reads black.
// Weighted (tuned): each sensor is mapped to 0..1000 between its white and
//   black means, e = (c_L - c_R)/2. With 3 cm spacing and a 2 cm line both
//   sensors read white when centred, so a both-white reading is classified
//   by where the line came from. A sensor cannot tell the line's near edge
//   from its far edge, but the order of events can: a line that entered a
//   sensor from the gap and crossed its middle (c >= 750) is sliding outward:
//   e holds full scale toward it, and both-white next means lost (still
//   holding). A line that came back from outside (after a loss) holds full
//   scale until it has crossed the sensor's middle, then reads as its inner
//   edge, and both-white next means it is between the sensors again. This
//   keeps the robot turning toward a line it lost without swinging past it
//   each time it comes back.
//   At start (reset) the robot is assumed placed on the line (between); a line
//   not touched by either sensor, nor grey at the edge of one (kNearPermille),
//   for kBetweenMs (at PWM 255; longer when slower) counts as lost, one that
//   came back from outside and went inward for kBackMs (it may have gone back
//   out: a hairpin), and one that no sensor has touched since the start for
//   kStartMs (a robot put down away from the line does not drive on blind).
//
//   lm::LineEstimator est;
//   est.configure(lm::LineMode::Weighted, calibration, 20);   // tick_ms
//   lm::LineReading r = est.update(left_adc, right_adc);
//   if (!r.seen) ++lost;
#pragma once
#include <stdint.h>

#include "core/calibration.h"
#include "core/config.h"

namespace lm {

struct LineReading {
  int16_t error_permille;   // > 0 = line to the left; -500..500, +-1000 when lost (weighted)
  bool seen;                // line under a sensor, or tracked between them
};

class LineEstimator {
 public:
  static constexpr uint16_t kSeenPermille = 250;  // a sensor this black sees the line
  static constexpr uint16_t kOverPermille = 750;  // a sensor this black was over the line
  static constexpr uint16_t kNearPermille = 100;  // a sensor this grey has the line's edge near it
  static constexpr int16_t kBackPermille = 150;   // between after a line came back from outside: e toward it
  // (joint robots, PWM 150, 100 trials: 0 -> 73, 150 -> 72, 250 -> 84, 300 -> 86, 400 -> 83, 500 -> 85
  // completed; but above 150 the PID tracks worse than on-off in Table IV: 0.47 vs 0.53 cm at 150,
  // 0.67 vs 0.53 at 300; docs/configurations.md)
  // The line unseen between the sensors (both white, neither grey) this long
  // at base PWM kBetweenPwm, longer by (kBetweenPwm / base)^2 at a lower one,
  // at most kBetweenMaxMs: lost. Twin runs of the tuned robot: a straight
  // between two touches lasts up to 0.66 s at PWM 255; at PWM 100-150 one
  // with a good trim lasts 1.5 s and more. 1.73 s at 150, 0.98 s at 200.
  static constexpr uint16_t kBetweenMs = 600;
  static constexpr uint16_t kBetweenMaxMs = 2000;
  static constexpr uint8_t kBetweenPwm = 255;
  static constexpr uint16_t kStartMs = 300;     // ...or this long after the start before any sensor saw it
  // ...or this long after a line that came back from outside went inward: a
  // line leaving a hairpin outward, which the robot turns too slowly for,
  // looks the same to the sensor (joint robots, PWM 150, n = 200: 26 lost in
  // the paper track's hairpins with the kBetweenMs limit, 4 with this).
  static constexpr uint16_t kBackMs = 300;
  static_assert(kBackMs == kStartMs, "one tick count (start_limit_) serves both: no RAM to spare");
  static constexpr uint16_t kFallPermille = 100;     // a drop this big from the peak: past the middle
  static constexpr int16_t kLostPermille = 1000;     // error when the line is lost outside a sensor

  // Keeps a reference to cal, which must outlive the estimator.
  void configure(LineMode mode, const Calibration& cal, uint16_t tick_ms, uint8_t base_pwm = kBetweenPwm);
  void reset();   // at start: the robot was placed on the line (between the sensors)
  void forget();  // the line is lost: nothing is assumed until a sensor sees it
  LineReading update(uint16_t left_adc, uint16_t right_adc);
  const Calibration& calibration() const { return *cal_; }

 private:
  LineReading update_binary(uint16_t left_adc, uint16_t right_adc) const;
  LineReading update_weighted(uint16_t left_adc, uint16_t right_adc);

  LineMode mode_ = LineMode::Binary;
  const Calibration* cal_ = nullptr;
  uint16_t scale_l_ = 0;    // blackness_scale of each sensor
  uint16_t scale_r_ = 0;
  bool tracked_ = false;       // the line is under or between the sensors
  bool in_contact_ = false;    // a sensor sees it now
  bool from_outside_ = false;  // this contact began with the line beyond the sensor (after a loss)
  bool falling_ = false;       // the reading has dropped from its peak in this contact
  int8_t last_side_ = 0;       // +1 left, -1 right, 0 centre
  uint16_t peak_ = 0;          // highest blackness in this contact
  uint8_t between_ = 0;        // both-white samples in a row while tracked
  uint8_t between_limit_ = 0;  // kBetweenMs at base_pwm, in ticks
  uint8_t start_limit_ = 0;    // kStartMs (= kBackMs) in ticks
  bool confirmed_ = false;     // a sensor has seen the line since the start
};

// Calibrated blackness of one reading: 0 at the white mean, 1000 at the black
// mean. `scale` = blackness_scale(cal) = 1000 * 256 / (black - white), computed
// once per calibration so the tick needs a multiply, not a 32-bit division
// (~600 cycles on the AVR); 0 (unusable levels: binary fallback) below a
// 4-count span.
uint16_t blackness_scale(const SensorCal& cal);
uint16_t blackness_permille(uint16_t adc, const SensorCal& cal, uint16_t scale);
inline uint16_t blackness_permille(uint16_t adc, const SensorCal& cal) {
  return blackness_permille(adc, cal, blackness_scale(cal));
}

}  // namespace lm
