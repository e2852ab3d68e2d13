// The firmware's parameter names (`get`, `set`, `params`, the `# name=value`
// dump), defined once: the configuration (core/config.h Config), then the
// robot (Robot), then the calibration. The firmware's table
// (firmware/params.cpp) gives each its field, type and range in this order;
// host tools read values and ranges from what the firmware prints.
//
//   lm::Param p = lm::Param::ObstacleMm;
//   const char* n = lm::param_text(p);   // "obstacle_mm" (host tools)
#pragma once
#include <stdint.h>

#define LM_PARAM_LIST(X)         \
  X(TickMs, "tick_ms")           \
  X(PingMs, "ping_ms")           \
  X(Samples, "samples")          \
  X(LineMode, "line_mode")       \
  X(Steer, "steer")              \
  X(Lost, "lost")                \
  X(Controller, "controller")    \
  X(Kp, "kp")                    \
  X(Ki, "ki")                    \
  X(Kd, "kd")                    \
  X(ILimit, "i_limit")           \
  X(CondInt, "cond_int")         \
  X(BasePwm, "base_pwm")         \
  X(OnoffPwm, "onoff_pwm")       \
  X(TurnSlow, "turn_slow")       \
  X(GainRef, "gain_ref")         \
  X(ObstacleMm, "obstacle_mm")   \
  X(Detect, "detect")            \
  X(Confirm, "confirm")          \
  X(Forgive, "forgive")          \
  X(Window, "window")            \
  X(Tries, "tries")              \
  X(TempC, "temp_c")             \
  X(StopMs, "stop_ms")           \
  X(ReverseMm, "reverse_mm")     \
  X(TurnDeg, "turn_deg")         \
  X(AsideMm, "aside_mm")         \
  X(ReturnDeg, "return_deg")     \
  X(PassMm, "pass_mm")           \
  X(AvoidPwm, "avoid_pwm")       \
  X(TurnPwm, "turn_pwm")         \
  X(RecoverMs, "recover_ms")     \
  X(Spiral0Mm, "spiral0_mm")     \
  X(SpiralMm, "spiral_mm")       \
  X(RecoverPwm, "recover_pwm")   \
  X(RecoverDir, "recover_dir")   \
  X(SearchPwm, "search_pwm")     \
  X(SearchDir, "search_dir")     \
  X(SearchMs, "search_ms")       \
  X(Watch, "watch")              \
  X(AlignDeg, "align_deg")       \
  X(SpinMs, "spin_ms")           \
  X(SpinFastMs, "spin_fast_ms")  \
  X(Trim, "trim")                \
  X(TrackMm, "track_mm")         \
  X(CalPwm, "cal_pwm")           \
  X(CalFastPwm, "cal_fast_pwm")   \
  X(Measured, "robot_measured")   \
  X(WhiteL, "white_l")           \
  X(BlackL, "black_l")           \
  X(WhiteR, "white_r")           \
  X(BlackR, "black_r")

namespace lm {

#define LM_PARAM_ENUM_(id, name) id,
enum class Param : uint8_t { LM_PARAM_LIST(LM_PARAM_ENUM_) };
#undef LM_PARAM_ENUM_

#define LM_PARAM_COUNT_(id, name) +1
constexpr uint8_t kParamCount = 0 LM_PARAM_LIST(LM_PARAM_COUNT_);
#undef LM_PARAM_COUNT_

// Every name, NUL-terminated one after the other, in Param order (the
// firmware keeps it in flash).
#define LM_PARAM_NAME_(id, name) name "\0"
#define LM_PARAM_NAMES LM_PARAM_LIST(LM_PARAM_NAME_)

// Host-side: the name of p ("?" out of range).
inline const char* param_text(Param p) {
  uint8_t i = static_cast<uint8_t>(p);
  if (i >= kParamCount) return "?";
  const char* s = LM_PARAM_NAMES;
  for (; i > 0; --i)
    while (*s++ != '\0') {
    }
  return s;
}

}  // namespace lm
