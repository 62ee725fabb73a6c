// run_parallel_jobs, the one worker pool (enumeration trials, the accuracy sweeps): every job runs
// exactly once on any number of threads, the first failure is rethrown and no job starts after it, and
// `stop` ends the run between jobs without an exception.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/parallel_jobs.hpp"

TEST_CASE("every job runs exactly once, whatever the number of threads") {
  for (unsigned threads : {0u, 1u, 2u, 7u}) {
    std::vector<std::atomic<int>> runs(1000);
    hardpack::run_parallel_jobs(runs.size(), threads, [&](std::size_t k) { ++runs[k]; });
    for (const auto& r : runs) CHECK(r.load() == 1);
  }
  // parallel_results keeps the order of k.
  const std::vector<std::size_t> squares =
      hardpack::parallel_results<std::size_t>(100, 3, [](std::size_t k) { return k * k; });
  for (std::size_t k = 0; k < squares.size(); ++k) CHECK(squares[k] == k * k);
}

TEST_CASE("the first failure is rethrown once the threads stop, and no job starts after it") {
  std::atomic<std::size_t> started{0};
  const auto job = [&](std::size_t k) {
    ++started;
    if (k == 10) {
      throw std::runtime_error("job 10");
    }
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  };
  CHECK_THROWS_WITH_AS(hardpack::run_parallel_jobs(10000, 2, job), "job 10", std::runtime_error);
  // Jobs 0 to 10 were taken in order; the other thread finishes its job and may take one more
  // before it sees the failure: not thousands.
  CHECK(started.load() >= 11);
  CHECK(started.load() <= 13);
}

TEST_CASE("stop ends the run between jobs, without an exception") {
  std::atomic<std::size_t> done{0};
  hardpack::run_parallel_jobs(
      10000, 2, [&](std::size_t) { ++done; }, [&] { return done.load() >= 50; });
  CHECK(done.load() >= 50);
  CHECK(done.load() <= 52);  // each thread finishes the job it had started
}
