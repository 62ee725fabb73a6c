#pragma once
// Whether the Python the CLI uses for drawing (HARDPACK_PYTHON, else Debian's python3) has matplotlib:
// the tests of pictures skip, saying so, without it.
#include <cstdlib>
#include <filesystem>
#include <string>

namespace hardpack::testing {

inline bool matplotlib_available() {
  const char* given = std::getenv("HARDPACK_PYTHON");
  const std::string python = given ? given : std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  return std::system((python + " -c 'import matplotlib, numpy' 2>/dev/null").c_str()) == 0;
}

}  // namespace hardpack::testing
