#include "core/ziegler_nichols.h"

#include "core/fixed_point.h"

namespace lm {

PidGains ziegler_nichols_classic(int32_t ku_milli, int32_t tu_ms) {
  const int32_t ku = clamp32(ku_milli, 1, 1000000);
  const int32_t tu = clamp32(tu_ms, 1, 10000);
  PidGains g;
  g.kp_milli = div_round(ku * 6, 10);
  // Ki = 1.2 Ku / Tu: milli = 1200 * ku_milli / tu_ms; split to stay in int32.
  g.ki_milli = (ku / tu) * 1200 + div_round((ku % tu) * 1200, tu);
  // Kd = 0.075 Ku Tu: milli = 75 * ku_milli * tu_ms / 1e6 = (ku * tu / 1000) * 75 / 1000.
  const int32_t ku_tu = (ku / 1000) * tu + div_round((ku % 1000) * tu, 1000);  // Ku*Tu in milli-s
  g.kd_milli = div_round(ku_tu * 75, 1000);
  return g;
}

}  // namespace lm
