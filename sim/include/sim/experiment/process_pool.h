// Runs many independent tasks on `jobs` worker processes made with fork():
// simavr keeps global state (its logger), so processes, not threads. Each
// worker takes a task index from its pipe, runs task(index) and writes the
// string it returns back; the parent hands out the next index as each result
// arrives, so a slow task does not hold the others up. The result of task i
// depends only on i: the same whatever `jobs` is and whichever order the
// tasks finish in. A task that throws, or a worker that dies, gives the
// result "!" + the reason; a dead worker is replaced.
//
//   std::vector<std::string> out = lmsim::experiment::run_in_processes(
//       100, [](size_t i) { return std::to_string(i * i); }, {2, nullptr});
//   // out[7] == "49"
#pragma once
#include <stddef.h>

#include <functional>
#include <string>
#include <vector>

namespace lmsim::experiment {

struct PoolOptions {
  int jobs = 1;  // <= 1: run in this process, one after the other
  std::function<void(size_t done, size_t total)> on_done;  // in the parent, after each result
};

std::vector<std::string> run_in_processes(size_t n, const std::function<std::string(size_t)>& task,
                                          const PoolOptions& opt);

// std::thread::hardware_concurrency(), at least 1.
int default_jobs();

}  // namespace lmsim::experiment
