#include "core/parallel_jobs.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace hardpack {

void run_parallel_jobs(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& job,
                       const std::function<bool()>& stop) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex mutex;  // guards failure
  const auto work = [&] {
    for (std::size_t k; !(stop && stop()) && (k = next.fetch_add(1)) < count;) {
      try {
        job(k);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        next.store(count);  // no job starts after a failure
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (unsigned t = 1; t < std::max(threads, 1u); ++t) pool.emplace_back(work);
    work();
  }  // joins
  if (failure) std::rethrow_exception(failure);
}

}  // namespace hardpack
