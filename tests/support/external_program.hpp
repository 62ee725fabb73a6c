#pragma once
// The real external programs (LAMMPS, LIGGGHTS) for the interop tests: found on PATH, run in a
// directory with their output captured.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "interop/text_lines.hpp"

namespace hardpack::testing {

// The program's path on PATH, if it is installed.
inline std::optional<std::filesystem::path> find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  for (std::string_view directory : hardpack::split_fields(path ? path : "", ":")) {
    const std::filesystem::path candidate = std::filesystem::path(directory) / name;
    if (std::filesystem::exists(candidate)) return candidate;
  }
  return std::nullopt;
}

// Runs the shell command in the directory, its output into client.out there; its exit status, or -1.
inline int run_in(const std::filesystem::path& directory, const std::string& command) {
  const std::string line = "cd '" + directory.string() + "' && " + command + " > client.out 2>&1";
  const int status = std::system(line.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace hardpack::testing
