#include "sim/experiment/process_pool.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <stdexcept>
#include <thread>

namespace lmsim::experiment {
namespace {

constexpr uint32_t kStop = 0xFFFFFFFFu;

bool write_all(int fd, const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

bool read_all(int fd, void* data, size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<size_t>(r);
  }
  return true;
}

std::string run_one(const std::function<std::string(size_t)>& task, size_t i) {
  try {
    return task(i);
  } catch (const std::exception& e) {
    return std::string("!") + e.what();
  } catch (...) {
    return "!unknown exception";
  }
}

struct Worker {
  pid_t pid = -1;
  int to_fd = -1;    // parent writes task indices
  int from_fd = -1;  // parent reads results
  long task = -1;    // the index it is running, -1 idle
};

[[noreturn]] void worker_loop(int in_fd, int out_fd, const std::function<std::string(size_t)>& task) {
  uint32_t index;
  while (read_all(in_fd, &index, sizeof index) && index != kStop) {
    const std::string r = run_one(task, index);
    const uint32_t len = static_cast<uint32_t>(r.size());
    if (!write_all(out_fd, &index, sizeof index) || !write_all(out_fd, &len, sizeof len) ||
        !write_all(out_fd, r.data(), r.size()))
      break;
  }
  std::fflush(nullptr);
  _exit(0);  // no atexit handlers, no static destructors: they belong to the parent
}

Worker spawn(const std::vector<Worker>& others, const std::function<std::string(size_t)>& task) {
  int down[2], up[2];
  if (pipe(down) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  if (pipe(up) != 0) {
    close(down[0]);
    close(down[1]);
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    // The other workers' pipe ends must close here, or they never see EOF.
    for (const Worker& w : others) {
      if (w.to_fd >= 0) close(w.to_fd);
      if (w.from_fd >= 0) close(w.from_fd);
    }
    close(down[1]);
    close(up[0]);
    worker_loop(down[0], up[1], task);
  }
  close(down[0]);
  close(up[1]);
  Worker w;
  w.pid = pid;
  w.to_fd = down[1];
  w.from_fd = up[0];
  return w;
}

void retire(Worker& w) {
  if (w.to_fd >= 0) {
    const uint32_t stop = kStop;
    write_all(w.to_fd, &stop, sizeof stop);
    close(w.to_fd);
  }
  if (w.from_fd >= 0) close(w.from_fd);
  if (w.pid > 0) waitpid(w.pid, nullptr, 0);
  w = Worker{};
}

std::string death_of(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) == pid && WIFSIGNALED(status))
    return "!worker process died (signal " + std::to_string(WTERMSIG(status)) + ")";
  return "!worker process died";
}

}  // namespace

int default_jobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? static_cast<int>(n) : 1;
}

std::vector<std::string> run_in_processes(size_t n, const std::function<std::string(size_t)>& task,
                                          const PoolOptions& opt) {
  std::vector<std::string> out(n);
  if (n == 0) return out;
  if (opt.jobs <= 1) {
    for (size_t i = 0; i < n; ++i) {
      out[i] = run_one(task, i);
      if (opt.on_done) opt.on_done(i + 1, n);
    }
    return out;
  }
  // A worker that dies must not take the parent with it through SIGPIPE.
  struct sigaction ignore {}, old {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &old);

  const size_t jobs = std::min(static_cast<size_t>(opt.jobs), n);
  std::vector<Worker> workers;
  std::deque<size_t> queue;
  for (size_t i = 0; i < n; ++i) queue.push_back(i);
  size_t done = 0;
  auto give = [&](Worker& w) {
    if (queue.empty()) return retire(w);
    const uint32_t index = static_cast<uint32_t>(queue.front());
    queue.pop_front();
    w.task = index;
    if (!write_all(w.to_fd, &index, sizeof index)) {  // it died: the task waits for the next worker
      queue.push_front(index);
      w.task = -1;
    }
  };
  try {
    for (size_t k = 0; k < jobs; ++k) workers.push_back(spawn(workers, task));
    for (Worker& w : workers) give(w);
    while (done < n) {
      std::vector<pollfd> fds;
      std::vector<size_t> which;
      for (size_t k = 0; k < workers.size(); ++k) {
        if (workers[k].from_fd < 0) continue;
        fds.push_back(pollfd{workers[k].from_fd, POLLIN, 0});
        which.push_back(k);
      }
      if (fds.empty()) {  // every worker gone with work left: start another
        workers.push_back(spawn(workers, task));
        give(workers.back());
        continue;
      }
      if (poll(fds.data(), fds.size(), -1) < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
      }
      for (size_t f = 0; f < fds.size(); ++f) {
        if (!(fds[f].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        Worker& w = workers[which[f]];
        uint32_t index = 0, len = 0;
        std::string r;
        bool ok = read_all(w.from_fd, &index, sizeof index) && read_all(w.from_fd, &len, sizeof len);
        if (ok) {
          r.resize(len);
          ok = len == 0 || read_all(w.from_fd, r.data(), len);
        }
        if (ok && index < n) {
          out[index] = std::move(r);
          ++done;
          if (opt.on_done) opt.on_done(done, n);
          w.task = -1;
          give(w);
          continue;
        }
        // The worker died (or spoke nonsense): its task fails, a new worker takes over.
        const long lost = w.task;
        close(w.to_fd);
        close(w.from_fd);
        const std::string why = death_of(w.pid);
        w = Worker{};
        if (lost >= 0) {
          out[static_cast<size_t>(lost)] = why;
          ++done;
          if (opt.on_done) opt.on_done(done, n);
        }
        if (!queue.empty()) {
          w = spawn(workers, task);
          give(w);
        }
      }
    }
  } catch (...) {
    for (Worker& w : workers) {
      if (w.pid > 0) kill(w.pid, SIGTERM);
      retire(w);
    }
    sigaction(SIGPIPE, &old, nullptr);
    throw;
  }
  for (Worker& w : workers) retire(w);
  sigaction(SIGPIPE, &old, nullptr);
  return out;
}

}  // namespace lmsim::experiment
