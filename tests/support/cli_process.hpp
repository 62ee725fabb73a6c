#pragma once
// The CLI in a child process, as users run it, for the CLI tests: stderr captured, stdout discarded,
// and killed when it outlives its time limit, so that a hang fails the test instead of stalling it.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/temporary_directory.hpp"
#include "support/text_file.hpp"

namespace hardpack::testing {

struct CliOutcome {
  int status = -1;  // exit status; -1 when the process did not exit normally or was killed at the limit
  std::string errors;
};

// Runs HARDPACK_CLI with the given arguments to completion, or kills it after `seconds`.
inline CliOutcome run_cli(const TemporaryDirectory& dir, const std::vector<std::string>& args, int seconds = 600) {
  std::string command = "timeout -s KILL " + std::to_string(seconds) + " '" HARDPACK_CLI "'";
  for (const std::string& a : args) command += " '" + a + "'";
  const std::filesystem::path errors = dir / "stderr.txt";
  command += " > /dev/null 2> '" + errors.string() + "'";
  const int status = std::system(command.c_str());
  constexpr int killed_by_timeout = 128 + 9;
  const bool exited = WIFEXITED(status) && WEXITSTATUS(status) != killed_by_timeout;
  return {exited ? WEXITSTATUS(status) : -1, read_text(errors)};
}

}  // namespace hardpack::testing
