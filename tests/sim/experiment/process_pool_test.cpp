#include "sim/experiment/process_pool.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

namespace {

using namespace lmsim::experiment;

std::string square(size_t i) { return std::to_string(i * i); }

TEST(ExperimentProcessPool, SameResultsWhateverTheJobs) {
  const size_t n = 37;
  const std::vector<std::string> one = run_in_processes(n, square, {1, nullptr});
  for (int jobs : {2, 3, 8}) {
    size_t calls = 0, last = 0;
    PoolOptions o{jobs, [&](size_t done, size_t total) {
                    ++calls;
                    EXPECT_EQ(total, n);
                    EXPECT_EQ(done, last + 1);
                    last = done;
                  }};
    EXPECT_EQ(run_in_processes(n, square, o), one) << jobs << " jobs";
    EXPECT_EQ(calls, n);
  }
  EXPECT_EQ(one[6], "36");
}

TEST(ExperimentProcessPool, LargeResultsCrossThePipe) {
  const auto big = [](size_t i) { return std::string(100000 + i, static_cast<char>('a' + i % 26)); };
  const std::vector<std::string> r = run_in_processes(6, big, {3, nullptr});
  for (size_t i = 0; i < r.size(); ++i) EXPECT_EQ(r[i], big(i));
}

TEST(ExperimentProcessPool, ExceptionsBecomeFailedResults) {
  const auto task = [](size_t i) -> std::string {
    if (i == 2) throw std::runtime_error("no track");
    return "ok";
  };
  for (int jobs : {1, 2}) {
    const std::vector<std::string> r = run_in_processes(4, task, {jobs, nullptr});
    EXPECT_EQ(r[2], "!no track");
    EXPECT_EQ(r[3], "ok");
  }
}

TEST(ExperimentProcessPool, ADeadWorkerFailsOnlyItsTask) {
  const auto task = [](size_t i) -> std::string {
    if (i == 3) std::_Exit(7);  // the worker dies mid-task
    return std::to_string(i);
  };
  const std::vector<std::string> r = run_in_processes(10, task, {2, nullptr});
  EXPECT_EQ(r[3].rfind("!worker process died", 0), 0u) << r[3];
  for (size_t i = 0; i < r.size(); ++i)
    if (i != 3) {
      EXPECT_EQ(r[i], std::to_string(i));
    }
}

TEST(ExperimentProcessPool, NothingToDo) { EXPECT_TRUE(run_in_processes(0, square, {4, nullptr}).empty()); }

TEST(ExperimentProcessPool, DefaultJobsIsAtLeastOne) { EXPECT_GE(default_jobs(), 1); }

}  // namespace
