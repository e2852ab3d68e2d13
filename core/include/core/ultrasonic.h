// HC-SR04 echo to distance (paper, "Ultrasonic Sensor Configuration"):
//   v(T) = 331.3 sqrt(1 + T / 273.15) m/s,   d = v t / 2
// and the obstacle debounce: consecutive "near" samples.
//
// "No echo" is its own result, never distance 0: the module holds ECHO high
// for ~38 ms when nothing answers, and anything wider than kMaxEchoUs (the
// 400 cm round trip plus margin) is treated the same way.
//
//   uint16_t v = lm::speed_of_sound_cm_s(200);              // 34321 at 20.0 degC
//   lm::Range r = lm::echo_to_range({lm::EchoStatus::Ok, 1166}, v);   // 200 mm
//   debounce.add(r, 200);
//   if (debounce.streak() >= 3) ...
#pragma once
#include <stdint.h>

namespace lm {

// What the HAL measured for one ping.
enum class EchoStatus : uint8_t {
  Ok = 0,       // an echo pulse of width_us
  NoEcho,       // the pulse ran past the timeout: nothing in range
  NoResponse,   // ECHO never rose after TRIG: module missing or dead
  StuckHigh,    // ECHO high far longer than any pulse: a hung module
};

struct EchoSample {
  EchoStatus status;
  uint16_t width_us;
};

enum class RangeStatus : uint8_t {
  NoEcho = 0, // nothing answered (also: no ping yet)
  Ok,         // distance_mm valid, 20..4000 mm
  TooClose,   // echo shorter than the 2 cm minimum
  TooFar,     // echo beyond 400 cm but not a timeout
  Fault,      // no response / stuck high
};

struct Range {
  RangeStatus status;
  uint16_t distance_mm;  // 0 unless status == Ok
};

constexpr uint16_t kMinRangeMm = 20;
constexpr uint16_t kMaxRangeMm = 4000;
constexpr uint16_t kMaxEchoUs = 25000;  // ~430 cm at 20 degC; wider pulses are "no echo"

// Speed of sound in cm/s for a temperature in 0.1 degC (-400..1000 accepted,
// clamped outside). 20.0 degC -> 34321 (343.21 m/s).
uint16_t speed_of_sound_cm_s(int16_t temperature_dc);

// One echo to a distance, or to the reason there is none.
Range echo_to_range(const EchoSample& echo, uint16_t speed_cm_s);

// Counts the "near" pings (closer than a threshold) the state machine acts on,
// in one of two ways:
//   window 0 (the paper's): near pings in a row. A far ping breaks the run; so
//     does a ping with no distance (no echo, fault), unless `forgive` such gaps
//     in a row are tolerated (they then neither count nor break): a robot
//     swinging on the line can lose a narrow obstacle from the 15 degree cone.
//   window n (1..8): near pings among the last n, whatever the others were, so
//     a box at an angle that answers every other ping is still seen.
// last_clear(): the latest ping measured a distance that was not near.
class ObstacleDebounce {
 public:
  void add(const Range& r, uint16_t threshold_mm, uint8_t forgive = 0, uint8_t window = 0);
  uint8_t count() const { return count_; }
  bool last_clear() const { return last_clear_; }
  void reset() {
    count_ = 0;
    gaps_ = 0;
    history_ = 0;
    last_clear_ = false;
  }

 private:
  uint8_t count_ = 0;
  uint8_t gaps_ = 0;
  uint8_t history_ = 0;  // window mode: bit 0 the latest ping, 1 = near
  bool last_clear_ = false;
};

}  // namespace lm
