// libFuzzer: the firmware's serial console (firmware/line_reader, console,
// commands, app) on its host build with the fake board of tests/firmware,
// fed the way main.cpp feeds it: bytes while it accepts input, polls, ticks.
//
// Input: 4 header bytes, then the bytes typed on the serial line.
//   [0], [1]  left and right sensor level / 4 (ADC counts), +-1 LSB of noise per sample
//   [2]       bits 0-1: ticks after each line; bits 2-4: 1 in 2^(8-n) bytes arrives
//             with the UART's "bytes were lost" flag (0: never)
//   [3]       bytes the TX buffer drains per poll (0: it never fills), and a
//             whole tick's worth at each tick (115200 baud)
//
// Checked after every line (docs/serial.md, "Lines"):
//   - a line that ends is answered exactly once, OK or ERR, unless it is empty
//     or all spaces; the commands that answer when done (cal, save, tune)
//     within 40 s of ticks;
//   - a line answered ERR leaves every setting as it was;
//   - every setting stays within its range in the parameter table (a `save`
//     of anything else would load as bad-value);
//   - every motor command is within -255..255, and a brake has both duties 0.
// `reset` and `test hang` reboot the App (settings back from the fake EEPROM).
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "app.h"
#include "fake_board.h"
#include "params.h"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "firmware_console_fuzz: %s\n%s\n", what, detail.c_str());
  std::abort();
}

// What docs/serial.md says a line gets: a reply unless it is empty or all
// spaces after backspaces, with no bad byte, no lost byte, not too long.
class ExpectedReply {
 public:
  void lost() { lost_ = true; }
  void byte(uint8_t c, bool lost) {
    if (lost) lost_ = true;
    if (c == 0x08 || c == 0x7F) {
      if (!too_long_ && !text_.empty()) text_.pop_back();
      return;
    }
    if (c == '\t') c = ' ';
    if (c < 0x20 || c > 0x7E) {
      bad_ = true;
      return;
    }
    if (text_.size() >= lm::LineReader::kMaxLine) too_long_ = true;
    else text_ += static_cast<char>(c);
  }
  bool answered() const { return lost_ || bad_ || too_long_ || text_.find_first_not_of(' ') != std::string::npos; }
  const std::string& text() const { return text_; }
  void clear() { *this = ExpectedReply(); }

 private:
  std::string text_;
  bool lost_ = false, bad_ = false, too_long_ = false;
};

struct Harness {
  std::unique_ptr<lm::App> app;
  uint32_t now_ms = 0;
  uint16_t level[2] = {0, 0};
  uint32_t noise = 1;
  uint8_t drain = 0;
  size_t scanned = 0;      // fake.tx up to here has been counted
  size_t replies = 0;      // OK / ERR lines seen
  bool last_err = false;   // the latest reply was ERR
  size_t faults = 0;       // "# fault: ..., stopped" notes seen

  void boot(uint8_t flags) {
    app = std::make_unique<lm::App>();
    app->boot(flags);
  }

  void count_replies() {
    for (;;) {
      const size_t end = fake.tx.find('\n', scanned);
      if (end == std::string::npos) return;
      const std::string line = fake.tx.substr(scanned, end - scanned);
      scanned = end + 1;
      if (line.rfind("OK", 0) == 0 || line.rfind("ERR", 0) == 0) {
        ++replies;
        last_err = line[0] == 'E';
      }
      if (line.rfind("# fault:", 0) == 0) ++faults;
    }
    // fake.tx only grows within one input: scanned stays valid
  }

  void poll() {
    app->poll();
    if (drain) fake.room = static_cast<uint8_t>(fake.room + drain > 127 ? 127 : fake.room + drain);
    count_replies();
  }

  uint16_t sample(int side) {
    noise = noise * 1103515245u + 12345u;
    const int v = level[side] + static_cast<int>((noise >> 16) % 3) - 1;
    return static_cast<uint16_t>(v < 0 ? 0 : (v > 1023 ? 1023 : v));
  }

  void tick() {
    uint16_t l[lm::kMaxSamplesPerTick], r[lm::kMaxSamplesPerTick];
    const uint8_t n = app->samples_per_tick();
    for (uint8_t i = 0; i < n; ++i) {
      l[i] = sample(0);
      r[i] = sample(1);
    }
    fake.adc[0] = l[n - 1];
    fake.adc[1] = r[n - 1];
    now_ms += app->tick_ms();
    // Over a whole tick the UART drains 11.5 bytes per ms (115200 baud), more
    // than any tick prints: the buffer is short only between a tick's polls.
    if (drain) fake.room = static_cast<uint8_t>(fake.room + 11u * app->tick_ms() > 127 ? 127 : fake.room + 11u * app->tick_ms());
    const lm::EchoSample echo{lm::EchoStatus::NoEcho, 0};
    const lm::MotorCommand c = app->tick(now_ms, l, r, n, &echo, 1);
    check_motors(c);
    check_motors(fake.motors);
    app->button(false);
    for (int k = 0; k < 3; ++k) poll();
  }

  static void check_motors(const lm::MotorCommand& c) {
    if (c.left_pwm < -255 || c.left_pwm > 255 || c.right_pwm < -255 || c.right_pwm > 255)
      fail("motor duty outside -255..255", std::to_string(c.left_pwm) + " " + std::to_string(c.right_pwm));
    if (c.brake && (c.left_pwm != 0 || c.right_pwm != 0)) fail("brake with a duty", std::to_string(c.left_pwm));
  }

  void check_ranges(const std::string& after) const {
    for (uint8_t i = 0; i < lm::param_count(); ++i) {
      lm::ParamInfo info;
      lm::param_info(i, &info);
      if (!lm::param_in_range(info, lm::param_get_raw(app->settings(), i)))
        fail("a setting is outside its range", "parameter " + std::to_string(i) + " = " +
                                                   std::to_string(lm::param_get_raw(app->settings(), i)) +
                                                   " after '" + after + "'");
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 4) return 0;
  fake.reset();
  Harness h;
  h.level[0] = static_cast<uint16_t>(data[0] * 4);
  h.level[1] = static_cast<uint16_t>(data[1] * 4);
  const int ticks_per_line = data[2] & 3;
  const int lost_shift = (data[2] >> 2) & 7;
  const uint32_t lost_mask = lost_shift ? (1u << (8 - lost_shift)) - 1 : 0;
  h.drain = data[3];
  fake.fill = h.drain != 0;
  h.boot(lm::kResetPowerOn);
  h.count_replies();

  ExpectedReply line;
  std::string raw;  // the bytes of the line, for messages
  size_t expected = 0;
  uint32_t lost_rng = data[0] | data[1] << 8 | 0x10000u;
  for (size_t i = 4; i < size; ++i) {
    const uint8_t c = data[i];
    bool lost = false;
    if (lost_mask) {
      lost_rng = lost_rng * 1664525u + 1013904223u;
      lost = ((lost_rng >> 24) & lost_mask) == 0;
    }
    // main.cpp feeds bytes only while the console accepts them (the others
    // wait in the UART's buffer): a finished line, even an all-space one,
    // waits for TX room before it is taken.
    for (uint32_t t = 0; !h.app->accepts_input(); ++t) {
      if (t > 40000u / h.app->tick_ms()) fail("the console stopped taking input", raw);
      h.tick();
    }
    const lm::Settings before = h.app->settings();
    h.app->on_byte(c, lost);
    if (lost) line.lost();  // bytes lost before a line's end spoil that line too
    if (c != '\r' && c != '\n') {
      line.byte(c, false);
      raw += static_cast<char>(c);
      continue;
    }
    const bool answered = line.answered();
    expected += answered;
    const size_t replies_before = h.replies;
    for (int k = 0; k < 4; ++k) h.poll();
    if (answered && h.replies == replies_before + 1 && h.last_err &&
        memcmp(&before, &h.app->settings(), sizeof before) != 0)
      fail("a line answered ERR changed a setting", raw);
    // Commands that answer when their work is done: at most 40 s of ticks.
    const uint32_t wait_ticks = 40000u / h.app->tick_ms() + 1;
    for (uint32_t t = 0; t < wait_ticks && h.replies < expected; ++t) {
      h.tick();
    }
    if (h.replies != expected)
      fail(h.replies < expected ? "a line was not answered" : "a line was answered more than once",
           "'" + raw + "': " + std::to_string(h.replies) + " replies to " + std::to_string(expected) +
               " lines\n--- serial ---\n" + fake.tx);
    for (int t = 0; t < ticks_per_line; ++t) h.tick();
    h.check_ranges(raw);
    if (h.app->reset_requested() || h.app->hang_requested()) h.boot(lm::kResetWatchdog);
    line.clear();
    raw.clear();
  }
  return 0;
}
