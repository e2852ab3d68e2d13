// Sliding-window median of the last N ADC samples (the paper's 5-sample median).
//
// Before the window is full the median is taken over the samples seen so far;
// for an even count it is the lower of the two middle values; with no sample at
// all value() is 0.
//
//   lm::MedianFilter<5> f;
//   for (uint8_t i = 0; i < 5; ++i) f.push(adc_read());
//   uint16_t left = f.value();
#pragma once
#include <stdint.h>

namespace lm {

template <uint8_t N>
class MedianFilter {
  static_assert(N >= 1 && N <= 15, "window of 1..15 samples");

 public:
  void push(uint16_t sample) {
    window_[next_] = sample;
    if (++next_ == N) next_ = 0;  // not %: the AVR would call a 16-bit division
    if (count_ < N) ++count_;
  }

  uint16_t value() const {
    if (count_ == 0) return 0;
    uint16_t sorted[N];
    for (uint8_t i = 0; i < count_; ++i) {  // insertion sort: N is tiny
      uint16_t v = window_[i];
      uint8_t j = i;
      while (j > 0 && sorted[j - 1] > v) {
        sorted[j] = sorted[j - 1];
        --j;
      }
      sorted[j] = v;
    }
    return sorted[static_cast<uint8_t>(count_ - 1) >> 1];
  }

  uint8_t count() const { return count_; }
  void reset() { count_ = 0; next_ = 0; }

 private:
  uint16_t window_[N] = {};
  uint8_t count_ = 0;
  uint8_t next_ = 0;
};

}  // namespace lm
