#pragma once
// One number through a printf format, for the benchmark tables.
#include <cstdio>
#include <string>

namespace hardpack {

inline std::string format_number(const char* format, double x) {
  char text[64];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

}  // namespace hardpack
