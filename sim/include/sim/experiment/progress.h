// Trials done and time left, on stderr: on a terminal a bar redrawn in place,
// otherwise a plain line every 10 % of the trials (and at least every 30 s).
// Time left = elapsed / done x (total - done).
//
//   lmsim::experiment::Progress p(total, isatty(STDERR_FILENO));
//   p.update(done);      // from PoolOptions::on_done
//   p.finish();          // clears the bar
//   progress_text(120, 500, 65) == "[#####...............]  120/500 trials  1m05s elapsed, ~3m26s left"
#pragma once
#include <stddef.h>

#include <chrono>
#include <string>

namespace lmsim::experiment {

std::string format_duration(double seconds);  // "42s", "3m05s", "1h02m"
std::string progress_text(size_t done, size_t total, double elapsed_s);

class Progress {
 public:
  Progress(size_t total, bool tty, bool quiet = false);
  void update(size_t done);
  void finish();
  double elapsed_s() const;

 private:
  size_t total_;
  bool tty_, quiet_;
  std::chrono::steady_clock::time_point start_;
  size_t next_line_at_ = 0;
  double last_line_s_ = 0;
  bool drawn_ = false;
};

}  // namespace lmsim::experiment
