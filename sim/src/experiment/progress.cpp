#include "sim/experiment/progress.h"

#include <cmath>
#include <cstdio>

namespace lmsim::experiment {

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char b[32];
  if (s < 60) std::snprintf(b, sizeof b, "%lds", s);
  else if (s < 3600) std::snprintf(b, sizeof b, "%ldm%02lds", s / 60, s % 60);
  else std::snprintf(b, sizeof b, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  return b;
}

std::string progress_text(size_t done, size_t total, double elapsed_s) {
  constexpr int kWidth = 20;
  const double f = total ? static_cast<double>(done) / total : 1.0;
  const int filled = static_cast<int>(f * kWidth);
  std::string bar = "[" + std::string(filled, '#') + std::string(kWidth - filled, '.') + "]";
  std::string s = bar + "  " + std::to_string(done) + "/" + std::to_string(total) + " trials  " +
                  format_duration(elapsed_s) + " elapsed";
  if (done > 0 && done < total) s += ", ~" + format_duration(elapsed_s / done * (total - done)) + " left";
  return s;
}

Progress::Progress(size_t total, bool tty, bool quiet)
    : total_(total), tty_(tty), quiet_(quiet), start_(std::chrono::steady_clock::now()) {}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(size_t done) {
  if (quiet_) return;
  const double t = elapsed_s();
  if (tty_) {
    std::fprintf(stderr, "\r  %s ", progress_text(done, total_, t).c_str());
    std::fflush(stderr);
    drawn_ = true;
    return;
  }
  if (done >= next_line_at_ || t - last_line_s_ >= 30 || done == total_) {
    std::fprintf(stderr, "  %s\n", progress_text(done, total_, t).c_str());
    next_line_at_ = done + std::max<size_t>(1, total_ / 10);
    last_line_s_ = t;
  }
}

void Progress::finish() {
  if (drawn_) std::fprintf(stderr, "\r%100s\r", "");
  drawn_ = false;
}

}  // namespace lmsim::experiment
