#pragma once
// One worker pool: jobs 0 .. count-1 taken in order by up to `threads` threads (the caller's among
// them), each job once. The first exception a job throws stops new jobs from starting and is rethrown
// once every thread has finished its current job; so does `stop` returning true, checked before each
// job starts (an interrupt: interrupt_requested, core/interrupt.hpp), without an exception.
#include <cstddef>
#include <functional>
#include <vector>

namespace hardpack {

void run_parallel_jobs(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& job,
                       const std::function<bool()>& stop = {});

// The results of job(k), in the order of k.
template <class Result>
std::vector<Result> parallel_results(std::size_t count, unsigned threads, const std::function<Result(std::size_t)>& job) {
  std::vector<Result> results(count);
  run_parallel_jobs(count, threads, [&](std::size_t k) { results[k] = job(k); });
  return results;
}

}  // namespace hardpack
