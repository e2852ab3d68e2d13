// The dashboard's events on their way to the browser tabs: one publisher
// (the session's pump thread) appends JSON texts, numbered from 1; any
// number of readers (one per open tab's event stream) wait for the ones
// after the last they saw. The last `keep` events are kept, so a tab that
// opens late gets the recent past, and a reader too slow to keep up skips
// ahead rather than holding anything up: the robot never waits for a tab.
//
//   lmsim::dashboard::Hub hub(4000);
//   hub.publish(R"({"k":"line","text":"OK go"})");
//   uint64_t seen = hub.start_for_reader(2000);      // a new tab: the last 2000
//   std::vector<std::string> ev;
//   seen = hub.wait(seen, std::chrono::milliseconds(1000), &ev);
#pragma once
#include <stdint.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

namespace lmsim::dashboard {

class Hub {
 public:
  explicit Hub(size_t keep = 4000) : keep_(keep) {}

  uint64_t publish(std::string json);  // its number
  // Where a new reader starts: this many kept events before the newest.
  uint64_t start_for_reader(size_t backlog) const;
  // Appends the events numbered after `seen` (at most max, oldest first),
  // waiting up to `timeout` for one; returns the number of the last one
  // appended (`seen` if none). Returns at once after close().
  uint64_t wait(uint64_t seen, std::chrono::milliseconds timeout, std::vector<std::string>* out, size_t max = 1000);
  void close();  // wakes every reader; they end
  bool closed() const;

 private:
  uint64_t last() const { return first_ + events_.size() - 1; }  // the newest event's number; mu_ held

  const size_t keep_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::string> events_;  // numbers first_ .. first_ + size - 1
  uint64_t first_ = 1;
  bool closed_ = false;
};

}  // namespace lmsim::dashboard
