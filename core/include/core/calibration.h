// Threshold calibration (paper, "Threshold Calibration" and "Consistency
// Verification"): average 50 samples per sensor on white and on black,
// V_th = (mean_white + mean_black) / 2, and accept the result only when both
// surfaces were quiet (sigma < 8 LSB) and clearly apart, black reading higher.
//
//   lm::Calibrator cal;
//   while (cal.white_count() < 50) cal.add_white(adc_l(), adc_r());   // robot on white
//   while (cal.black_count() < 50) cal.add_black(adc_l(), adc_r());   // robot on black
//   lm::Calibration result;
//   lm::CalCheck check = cal.verify(lm::CalLimits{}, &result);
//   if (check.status == lm::CalStatus::Ok) use(result);
#pragma once
#include <stdint.h>

namespace lm {

// One sensor's calibrated levels in ADC counts (0..1023).
struct SensorCal {
  uint16_t white;      // mean on the white surface
  uint16_t black;      // mean on the black line
};

// The paper's V_th = (white + black) / 2; S = 1 when V > threshold.
constexpr uint16_t threshold(const SensorCal& c) { return static_cast<uint16_t>((c.white + c.black) / 2); }

struct Calibration {
  SensorCal left;
  SensorCal right;
};

// Uncalibrated defaults: typical TCRT5000 module levels on matte white paper and
// black electrical tape at 2.5 mm (about 0.7 V and 3.9 V at 5 V AVcc).
constexpr Calibration default_calibration() { return Calibration{SensorCal{150, 800}, SensorCal{150, 800}}; }

struct CalLimits {
  uint8_t samples = 50;             // samples per sensor and surface (paper: 50)
  uint8_t max_sigma_lsb = 8;        // sigma must be below this (paper: < 8 LSB)
  uint16_t min_contrast_lsb = 100;  // black mean - white mean must reach this
};

enum class CalStatus : uint8_t {
  Ok = 0,
  TooFewSamples,  // fewer than CalLimits::samples on a surface
  Noisy,          // sigma >= max_sigma_lsb on a surface
  LowContrast,    // |black - white| < min_contrast_lsb: the surfaces cannot be told apart
  Inverted,       // black reads clearly lower than white: wrong polarity or surfaces swapped
  NoSignal,       // a surface's mean at a rail (<= 5 or >= 1018 LSB): unplugged, dead LED, no pull-up
};

// A mean no working TCRT5000 module gives on either surface.
constexpr bool at_rail(uint16_t mean) { return mean <= 5 || mean >= 1018; }

const char* cal_status_name(CalStatus s);

enum class Surface : uint8_t { White = 0, Black = 1 };

struct CalCheck {
  CalStatus status;
  uint8_t sensor;   // 0 = left, 1 = right (the first sensor that failed)
  Surface surface;  // for TooFewSamples and Noisy
};

// Mean and spread of up to kMaxSamples ADC samples, without storing them:
// the plain sum fits 16 bits (64 x 1023), the squares are taken relative to
// the first sample so 32-bit arithmetic cannot overflow on either target.
class SurfaceAccumulator {
 public:
  static constexpr uint8_t kMaxSamples = 64;  // keeps n * sum(d^2) < 2^32

  void reset() { n_ = 0; first_ = 0; sum_ = 0; sum_d2_ = 0; }
  bool add(uint16_t sample);  // false (ignored) once kMaxSamples are in
  uint8_t count() const { return n_; }
  uint16_t mean() const;      // rounded (halves up), 0 with no sample
  uint32_t variance_x100() const;  // population variance in LSB^2, times 100
  uint16_t sigma_x10() const;      // population standard deviation in 0.1 LSB

 private:
  uint8_t n_ = 0;
  uint16_t first_ = 0;
  uint16_t sum_ = 0;
  uint32_t sum_d2_ = 0;
};

class Calibrator {
 public:
  void reset();
  void reset_black();  // a fresh black measurement after a failed one
  void add_white(uint16_t left, uint16_t right);
  void add_black(uint16_t left, uint16_t right);
  void add(uint8_t sensor, Surface surface, uint16_t sample);  // one sensor (auto_cal.h)
  uint8_t white_count() const { return white_[0].count(); }
  uint8_t black_count() const { return black_[0].count(); }
  const SurfaceAccumulator& white(uint8_t sensor) const { return white_[sensor]; }
  const SurfaceAccumulator& black(uint8_t sensor) const { return black_[sensor]; }

  // Checks in order: sample count, a mean at a rail, noise, contrast,
  // polarity; the first failure wins. On Ok, *out receives the means.
  CalCheck verify(const CalLimits& limits, Calibration* out) const;

 private:
  SurfaceAccumulator white_[2];
  SurfaceAccumulator black_[2];
};

}  // namespace lm
