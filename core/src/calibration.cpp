#include "core/calibration.h"

#include "core/compiler.h"
#include "core/fixed_point.h"

namespace lm {

const char* cal_status_name(CalStatus s) {
  switch (s) {
    case CalStatus::Ok: return "ok";
    case CalStatus::TooFewSamples: return "too-few-samples";
    case CalStatus::Noisy: return "noisy";
    case CalStatus::LowContrast: return "low-contrast";
    case CalStatus::Inverted: return "inverted";
    case CalStatus::NoSignal: return "no-signal";
  }
  return "?";
}

bool SurfaceAccumulator::add(uint16_t sample) {
  if (n_ >= kMaxSamples) return false;
  if (n_ == 0) first_ = sample;
  const int16_t d = static_cast<int16_t>(sample - first_);  // |d| <= 1023
  sum_ = static_cast<uint16_t>(sum_ + sample);
  sum_d2_ += static_cast<uint32_t>(static_cast<int32_t>(d) * d);
  ++n_;
  return true;
}

uint16_t SurfaceAccumulator::mean() const {
  if (n_ == 0) return 0;
  return static_cast<uint16_t>(static_cast<uint16_t>(sum_ + n_ / 2) / n_);  // < 65536: 16-bit
}

// n^2 * variance = n * sum(d^2) - sum(d)^2, exact in 32 bits for n <= 64.
static uint32_t n2_variance(uint8_t n, int32_t sum_d, uint32_t sum_d2) {
  const uint32_t abs_sum = static_cast<uint32_t>(sum_d < 0 ? -sum_d : sum_d);
  return n * sum_d2 - abs_sum * abs_sum;
}

uint32_t SurfaceAccumulator::variance_x100() const {
  if (n_ == 0) return 0;
  const uint32_t n2 = static_cast<uint32_t>(n_) * n_;
  const int32_t sum_d = static_cast<int32_t>(sum_) - static_cast<int32_t>(n_) * first_;
  const uint32_t n2v = n2_variance(n_, sum_d, sum_d2_);
  // variance <= 1023^2 / 4, so split the scaling to stay within 32 bits.
  return (n2v / n2) * 100 + (n2v % n2) * 100 / n2;
}

uint16_t SurfaceAccumulator::sigma_x10() const { return isqrt32(variance_x100()); }

// Clears n accumulators in a row (all-zero is the empty state).
LM_NOINLINE static void clear(SurfaceAccumulator* a, uint8_t n) {
  for (uint8_t i = 0; i < n; ++i) a[i].reset();
}

void Calibrator::reset() {
  clear(white_, 2);
  clear(black_, 2);
}

void Calibrator::reset_black() { clear(black_, 2); }

void Calibrator::add(uint8_t sensor, Surface surface, uint16_t sample) {
  (surface == Surface::White ? white_ : black_)[sensor & 1].add(sample);
}

void Calibrator::add_white(uint16_t left, uint16_t right) {
  white_[0].add(left);
  white_[1].add(right);
}

void Calibrator::add_black(uint16_t left, uint16_t right) {
  black_[0].add(left);
  black_[1].add(right);
}

CalCheck Calibrator::verify(const CalLimits& limits, Calibration* out) const {
  for (uint8_t s = 0; s < 2; ++s) {
    if (white_[s].count() < limits.samples) return {CalStatus::TooFewSamples, s, Surface::White};
    if (black_[s].count() < limits.samples) return {CalStatus::TooFewSamples, s, Surface::Black};
  }
  for (uint8_t s = 0; s < 2; ++s) {
    if (at_rail(white_[s].mean())) return {CalStatus::NoSignal, s, Surface::White};
    if (at_rail(black_[s].mean())) return {CalStatus::NoSignal, s, Surface::Black};
  }
  for (uint8_t s = 0; s < 2; ++s) {
    // sigma_x10 >= 10 * lsb exactly when sigma >= lsb: both floors are of
    // the same exact quantity, 100 n^2 variance against (10 lsb n)^2.
    const uint16_t noisy_x10 = static_cast<uint16_t>(limits.max_sigma_lsb * 10u);
    if (white_[s].sigma_x10() >= noisy_x10) return {CalStatus::Noisy, s, Surface::White};
    if (black_[s].sigma_x10() >= noisy_x10) return {CalStatus::Noisy, s, Surface::Black};
  }
  for (uint8_t s = 0; s < 2; ++s) {
    const int32_t contrast = static_cast<int32_t>(black_[s].mean()) - white_[s].mean();
    const int32_t magnitude = contrast < 0 ? -contrast : contrast;
    if (magnitude < limits.min_contrast_lsb) return {CalStatus::LowContrast, s, Surface::Black};
    if (contrast < 0) return {CalStatus::Inverted, s, Surface::Black};
  }
  SensorCal* cals[2] = {&out->left, &out->right};
  for (uint8_t s = 0; s < 2; ++s) {
    cals[s]->white = white_[s].mean();
    cals[s]->black = black_[s].mean();
  }
  return {CalStatus::Ok, 0, Surface::White};
}

}  // namespace lm
