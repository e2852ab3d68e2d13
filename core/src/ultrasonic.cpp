#include "core/ultrasonic.h"

#include "core/fixed_point.h"

namespace lm {

uint16_t speed_of_sound_cm_s(int16_t temperature_dc) {
  // v^2 = 33130^2 (1 + T/273.15) (cm/s)^2 = 1097596900 + 401829.3 * T[0.1 degC]
  const int32_t t = clamp32(temperature_dc, -400, 1000);
  const uint32_t v2 = static_cast<uint32_t>(static_cast<int32_t>(1097596900L) + 401829L * t);
  // round to nearest: isqrt gives the floor; step up if the next root is closer
  uint32_t r = isqrt32(v2);
  if (v2 - r * r > r) ++r;
  return static_cast<uint16_t>(r);
}

Range echo_to_range(const EchoSample& echo, uint16_t speed_cm_s) {
  switch (echo.status) {
    case EchoStatus::NoEcho: return {RangeStatus::NoEcho, 0};
    case EchoStatus::NoResponse:
    case EchoStatus::StuckHigh: return {RangeStatus::Fault, 0};
    case EchoStatus::Ok: break;
  }
  if (echo.width_us > kMaxEchoUs) return {RangeStatus::NoEcho, 0};
  // d[mm] = v[cm/s] * t[us] / 200000 (half the round trip, cm -> mm); < 2^32.
  const uint32_t d = (static_cast<uint32_t>(speed_cm_s) * echo.width_us + 100000UL) / 200000UL;
  if (d < kMinRangeMm) return {RangeStatus::TooClose, 0};
  if (d > kMaxRangeMm) return {RangeStatus::TooFar, 0};
  return {RangeStatus::Ok, static_cast<uint16_t>(d)};
}

void ObstacleDebounce::add(const Range& r, uint16_t threshold_mm, uint8_t forgive, uint8_t window) {
  const bool measured = r.status == RangeStatus::Ok || r.status == RangeStatus::TooClose || r.status == RangeStatus::TooFar;
  const bool near = r.status == RangeStatus::TooClose || (r.status == RangeStatus::Ok && r.distance_mm < threshold_mm);
  last_clear_ = measured && !near;
  if (window > 0) {
    history_ = static_cast<uint8_t>((history_ << 1) | (near ? 1 : 0));
    uint8_t n = 0;
    for (uint8_t i = 0, h = history_; i < window && i < 8; ++i, h = static_cast<uint8_t>(h >> 1)) n = static_cast<uint8_t>(n + (h & 1));
    count_ = n;
    return;
  }
  if (!measured && ++gaps_ <= forgive) return;
  if (measured) gaps_ = 0;
  count_ = near ? (count_ < 255 ? static_cast<uint8_t>(count_ + 1) : count_) : 0;
}

}  // namespace lm
