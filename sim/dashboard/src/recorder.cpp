#include "dashboard/recorder.h"

#include <cerrno>
#include <cstring>

#include "sim/telemetry_csv.h"

namespace lmsim::dashboard {

bool Recorder::start(const std::string& path, std::string* error) {
  if (active()) stop();
  file_.open(path, std::ios::out | std::ios::trunc);
  if (!file_) {
    *error = path + ": cannot create (" + std::strerror(errno) + ")";
    return false;
  }
  begun_ = false;
  summary_ = Summary{path, 0, 0};
  return true;
}

void Recorder::line(const std::string& text) {
  if (!active()) return;
  if (!begun_ && text.rfind("OK stream on", 0) != 0) return;
  begun_ = true;
  file_ << text << "\n";
  ++summary_.lines;
  if (looks_like_telemetry_row(text)) ++summary_.rows;
  if (summary_.lines % 50 == 0) file_.flush();  // a crash loses at most a second
}

Recorder::Summary Recorder::stop() {
  if (active()) file_.close();
  begun_ = false;
  return summary_;
}

}  // namespace lmsim::dashboard
