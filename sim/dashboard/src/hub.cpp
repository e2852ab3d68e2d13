#include "dashboard/hub.h"

#include <algorithm>

namespace lmsim::dashboard {

uint64_t Hub::publish(std::string json) {
  uint64_t n;
  {
    std::lock_guard<std::mutex> lock(mu_);
    events_.push_back(std::move(json));
    if (events_.size() > keep_) {
      events_.pop_front();
      ++first_;
    }
    n = last();
  }
  cv_.notify_all();
  return n;
}

uint64_t Hub::start_for_reader(size_t backlog) const {
  std::lock_guard<std::mutex> lock(mu_);
  const uint64_t newest = last();
  const uint64_t oldest_wanted = newest >= backlog ? newest - backlog + 1 : 1;
  return std::max(oldest_wanted, first_) - 1;
}

uint64_t Hub::wait(uint64_t seen, std::chrono::milliseconds timeout, std::vector<std::string>* out, size_t max) {
  std::unique_lock<std::mutex> lock(mu_);
  cv_.wait_for(lock, timeout, [&] { return closed_ || last() > seen; });
  if (seen + 1 < first_) seen = first_ - 1;  // fell behind the kept window: skip ahead
  while (seen < last() && max-- > 0) {
    ++seen;
    out->push_back(events_[seen - first_]);
  }
  return seen;
}

void Hub::close() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    closed_ = true;
  }
  cv_.notify_all();
}

bool Hub::closed() const {
  std::lock_guard<std::mutex> lock(mu_);
  return closed_;
}

}  // namespace lmsim::dashboard
