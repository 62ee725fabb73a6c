#pragma once
// Bounds on a test's own time and memory, set from inside the test: an alarm ends a test that hangs
// (SIGALRM's default action kills the process, which CTest reports as a failure), a limit on the
// address space turns a memory blow-up into std::bad_alloc, and the peak resident size is read back.
#include <sys/resource.h>
#include <unistd.h>

#include <cstddef>
#include <fstream>
#include <string>

namespace hardpack::testing {

// Kills the process after `seconds` of wall time and caps its address space at `bytes` from now on.
inline void bound_time_and_memory(unsigned seconds, std::size_t bytes) {
  ::alarm(seconds);
  const rlimit limit{bytes, bytes};
  ::setrlimit(RLIMIT_AS, &limit);
}

// Peak resident set size of this process so far (VmHWM in /proc/self/status), in bytes; 0 if unknown.
inline std::size_t peak_resident_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string key; status >> key;) {
    if (key == "VmHWM:") {
      std::size_t kilobytes = 0;
      status >> kilobytes;
      return kilobytes * 1024;
    }
  }
  return 0;
}

}  // namespace hardpack::testing
