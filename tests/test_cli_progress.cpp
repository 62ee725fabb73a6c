// Progress on stderr as a log file gets it (not a terminal): generate's linear-programming finish
// reports its programs and growth eps, down to the converged one below the finish's tolerance;
// enumerate writes at most one progress line every 5 seconds and its summary, and nothing with --quiet.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "jamming/sequential_lp_jamming.hpp"
#include "support/cli_process.hpp"
#include "support/temporary_directory.hpp"

namespace fs = std::filesystem;
using hardpack::testing::run_cli;
using hardpack::testing::TemporaryDirectory;

TEST_CASE("generate: the linear-programming finish reports programs and eps, the last below the tolerance") {
  const TemporaryDirectory dir("hardpack-progress-test");
  const fs::path scene = dir / "scene.json";
  std::ofstream(scene) << R"({"dimension": 2, "seed": 5,
    "particles": {"count": 100, "distribution": {"type": "bidisperse", "ratio": 1.4, "fraction_small": 0.5}}})";
  const hardpack::testing::CliOutcome outcome =
      run_cli(dir, {"generate", scene.string(), "-o", (dir / "packing.json").string(), "--no-certify"}, 300);
  CAPTURE(outcome.errors);
  REQUIRE(outcome.status == 0);
  std::istringstream lines(outcome.errors);
  std::string line;
  int last_programs = -1, reports = 0;
  double last_eps = -1;
  while (std::getline(lines, line)) {
    const std::size_t at = line.find("programs ");
    if (line.rfind("linear_programming", 0) != 0 || at == std::string::npos) continue;
    int programs = 0;
    double eps = 0;
    REQUIRE(std::sscanf(line.c_str() + at, "programs %d  growth eps %lf", &programs, &eps) == 2);
    CHECK(programs > last_programs);
    last_programs = programs, last_eps = eps, ++reports;
  }
  CHECK(reports >= 2);  // before the first program and after the converged one
  CHECK(last_programs >= 1);
  CHECK(last_eps < hardpack::SequentialLpJammingOptions{}.growth_tolerance);
}

TEST_CASE("enumerate: at most one progress line every 5 seconds, the summary; --quiet prints nothing") {
  const TemporaryDirectory dir("hardpack-progress-test");
  const fs::path scene = dir / "scene.json";
  std::ofstream(scene) << R"({"dimension": 2, "seed": 5,
    "particles": {"count": 6, "distribution": {"type": "bidisperse", "ratio": 1.4, "fraction_small": 0.5}},
    "protocol": {"type": "ls", "stop": {"reduced_pressure": 1e8}}})";
  const auto start = std::chrono::steady_clock::now();
  const hardpack::testing::CliOutcome outcome =
      run_cli(dir, {"enumerate", scene.string(), "--trials", "2500", "--threads", "1", "-o", (dir / "result.json").string()}, 300);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CAPTURE(outcome.errors);
  REQUIRE(outcome.status == 0);
  std::istringstream lines(outcome.errors);
  std::string line;
  int progress = 0, summary = 0;
  while (std::getline(lines, line)) {
    progress += line.rfind("trial ", 0) == 0;
    summary += line.find("distinct packings") != std::string::npos;
  }
  MESSAGE(progress << " progress lines in " << seconds << " s");
  // About 10 s: the former once-a-second rule would print about 10 lines.
  CHECK(progress <= seconds / 5 + 1);
  if (seconds > 6) CHECK(progress >= 1);
  CHECK(summary == 1);

  const hardpack::testing::CliOutcome quiet =
      run_cli(dir, {"enumerate", scene.string(), "--trials", "20", "-o", (dir / "quiet.json").string(), "--quiet"}, 300);
  CHECK(quiet.status == 0);
  CHECK(quiet.errors.empty());
}
