#include "names.h"

#include "hal/progmem.h"

namespace lm {

const char* state_flash_name(State s, bool running) {
  if (!running) return LM_F("IDLE");
  switch (s) {
    case State::Follow: return LM_F("FOLLOW");
    case State::Detect: return LM_F("DETECT");
    case State::Avoid: return LM_F("AVOID");
    case State::Recover: return LM_F("RECOVER");
    case State::Search: return LM_F("SEARCH");
  }
  return LM_F("?");
}

const char* cal_status_flash_name(CalStatus s) {
  switch (s) {
    case CalStatus::Ok: return LM_F("ok");
    case CalStatus::TooFewSamples: return LM_F("too-few-samples");
    case CalStatus::Noisy: return LM_F("noisy");
    case CalStatus::LowContrast: return LM_F("low-contrast");
    case CalStatus::Inverted: return LM_F("inverted");
  }
  return LM_F("?");
}

const char* load_result_flash_name(LoadResult r) {
  switch (r) {
    case LoadResult::Ok: return LM_F("ok");
    case LoadResult::Empty: return LM_F("empty");
    case LoadResult::BadMagic: return LM_F("bad-magic");
    case LoadResult::BadVersion: return LM_F("bad-version");
    case LoadResult::BadLength: return LM_F("bad-length");
    case LoadResult::BadCrc: return LM_F("bad-crc");
    case LoadResult::BadValue: return LM_F("bad-value");
  }
  return LM_F("?");
}

}  // namespace lm
