// The supervisor's states and the names the firmware prints for them (status,
// telemetry `state` column), defined once for the core, the firmware and the
// simulator. IDLE is not an FSM state: it is what the firmware prints while
// it is stopped.
//
//   lm::State s = lm::State::Avoid;
//   const char* name = lm::state_text(s);            // "AVOID" (host tools)
//   lm::RunState r;
//   if (lm::parse_run_state("IDLE", &r)) ...          // r == lm::RunState::Idle
#pragma once
#include <stdint.h>

namespace lm {

enum class State : uint8_t { Follow = 0, Detect, Avoid, Recover, Search };
constexpr uint8_t kStateCount = 5;

// What the telemetry and status show: a State while the supervisor runs, Idle
// when stopped, Cal during `cal auto` (spinning, then following a straight),
// Tune during `tune` (following with the relay).
enum class RunState : uint8_t { Follow = 0, Detect, Avoid, Recover, Search, Idle, Cal, Tune };
constexpr uint8_t kRunStateCount = 8;

constexpr RunState run_state(State s, bool running) {
  return running ? static_cast<RunState>(s) : RunState::Idle;
}
// FOLLOW and DETECT drive with the line controller.
constexpr bool is_following(RunState s) { return s == RunState::Follow || s == RunState::Detect; }

// The names in RunState order, NUL-separated: the firmware keeps this string
// in flash and walks it; host code uses run_state_text().
#define LM_RUN_STATE_NAMES "FOLLOW\0DETECT\0AVOID\0RECOVER\0SEARCH\0IDLE\0CAL\0TUNE"

// Host-side helpers (plain strings: not for the AVR, where they would sit in SRAM).
inline const char* run_state_text(RunState s) {
  uint8_t i = static_cast<uint8_t>(s);
  if (i >= kRunStateCount) return "?";
  const char* p = LM_RUN_STATE_NAMES;
  for (; i > 0; --i)
    while (*p++ != '\0') {
    }
  return p;
}
inline const char* state_text(State s) { return run_state_text(static_cast<RunState>(s)); }

inline bool text_is(const char* a, const char* b) {
  while (*a && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

// "FOLLOW" .. "TUNE" -> RunState; false for any other text.
inline bool parse_run_state(const char* text, RunState* out) {
  for (uint8_t i = 0; i < kRunStateCount; ++i) {
    if (text_is(text, run_state_text(static_cast<RunState>(i)))) {
      *out = static_cast<RunState>(i);
      return true;
    }
  }
  return false;
}

}  // namespace lm
