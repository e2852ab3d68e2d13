// Classic Ziegler-Nichols closed-loop ("Type 2") rule: from the ultimate gain
// K_u and the oscillation period T_u,
//   Kp = 0.6 K_u,  Ki = 1.2 K_u / T_u,  Kd = 0.075 K_u T_u
// (Ti = T_u / 2, Td = T_u / 8). The paper's K_u = 8.5, T_u = 0.4 s gives
// 5.1 / 25.5 / 0.255; it then fine-tuned to 4.8 / 22.0 / 0.18.
//
//   lm::PidGains g = lm::ziegler_nichols_classic(8500, 400);  // {5100, 25500, 255}
#pragma once
#include <stdint.h>

#include "core/pid.h"

namespace lm {

// ku_milli in 1..1'000'000 (K_u <= 1000), tu_ms in 1..10'000; outside these
// the result saturates. Integer, rounded to the nearest milli-unit.
PidGains ziegler_nichols_classic(int32_t ku_milli, int32_t tu_ms);

// The paper's published values.
constexpr PidGains kPaperZnGains{5100, 25500, 255};
constexpr PidGains kPaperFineTunedGains{4800, 22000, 180};
constexpr int32_t kPaperKuMilli = 8500;
constexpr int32_t kPaperTuMs = 400;

}  // namespace lm
