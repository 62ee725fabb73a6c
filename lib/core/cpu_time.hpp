#pragma once
// CPU and wall time, in seconds, for the timings that outputs and benchmarks report.
#include <chrono>

namespace hardpack {

// CPU time of the whole process (every thread, user and system): clock_gettime(CLOCK_PROCESS_CPUTIME_ID).
double cpu_seconds();

// CPU time of the calling thread (user and system): runs that share the machine side by side are each
// charged their own time.
double thread_cpu_seconds();

// Wall time since `start`.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace hardpack
