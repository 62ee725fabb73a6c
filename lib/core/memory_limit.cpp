#include "core/memory_limit.hpp"

#include <unistd.h>

#include <cstdio>

#include "core/validation_error.hpp"

namespace hardpack {
namespace {

// "1.2 TB", "830 MB": bytes in decimal units, 2 significant digits.
std::string readable_bytes(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  std::size_t unit = 0;
  while (bytes >= 1000 && unit + 1 < std::size(units)) {
    bytes /= 1000;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.2g %s", bytes, units[unit]);
  return text;
}

}  // namespace

std::uint64_t physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page_size = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page_size > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size) : 0;
}

void require_memory_for(const std::string& field, std::uint64_t count, double bytes_per_particle) {
  const double needed = static_cast<double>(count) * bytes_per_particle;
  const std::uint64_t available = physical_memory_bytes();
  if (available == 0 || needed <= static_cast<double>(available)) return;
  char bytes[64];
  std::snprintf(bytes, sizeof bytes, "%.0f", needed);
  throw ValidationError(field + ": " + std::to_string(count) + " particles need about " + readable_bytes(needed) + " (" +
                        bytes + " bytes, " + readable_bytes(bytes_per_particle) + " per particle), more than this machine's " +
                        readable_bytes(static_cast<double>(available)) + " of physical memory");
}

}  // namespace hardpack
