// generate's collision estimate (scene/scene.hpp expected_ls_collisions): a normal growth rate prints
// it, and the run's measured collision count lies near it; a growth rate whose estimate passes the
// bound is refused as bad input, at once, naming protocol.growth_rate.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_process.hpp"
#include "support/temporary_directory.hpp"

namespace fs = std::filesystem;
using hardpack::testing::run_cli;
using hardpack::testing::TemporaryDirectory;

TEST_CASE("growth rate 1e-12: refused within seconds, exit 2, naming protocol.growth_rate") {
  const TemporaryDirectory dir("hardpack-estimate-test");
  const fs::path scene = dir / "scene.json", output = dir / "packing.json";
  std::ofstream(scene) << R"({"dimension": 3, "particles": {"count": 1000}, "protocol": {"type": "ls", "growth_rate": 1e-12}})";
  const auto start = std::chrono::steady_clock::now();
  const hardpack::testing::CliOutcome outcome = run_cli(dir, {"generate", scene.string(), "-o", output.string()}, 20);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CAPTURE(outcome.errors);
  CHECK(outcome.status == 2);
  CHECK(seconds < 10);
  CHECK(outcome.errors.find("protocol.growth_rate") != std::string::npos);
  CHECK_FALSE(fs::exists(output));
}

TEST_CASE("growth rate 0.03: the printed estimate lies within 30 % of the collisions the run takes") {
  const TemporaryDirectory dir("hardpack-estimate-test");
  const fs::path scene = dir / "scene.json", output = dir / "packing.json";
  // Another N, seed and stop pressure than the N = 1000 runs the estimate was fitted to.
  std::ofstream(scene) << R"({"dimension": 3, "particles": {"count": 400}, "seed": 9,
    "protocol": {"type": "ls", "growth_rate": 0.03, "finish": "none", "stop": {"reduced_pressure": 1e9}}})";
  const hardpack::testing::CliOutcome outcome = run_cli(dir, {"generate", scene.string(), "-o", output.string(), "--no-certify"}, 300);
  CAPTURE(outcome.errors);
  REQUIRE(outcome.status == 0);
  const std::size_t at = outcome.errors.find("collisions expected");
  REQUIRE(at != std::string::npos);
  double estimate = 0;
  REQUIRE(std::sscanf(outcome.errors.c_str() + outcome.errors.rfind("about ", at), "about %lf", &estimate) == 1);
  const double collisions = nlohmann::json::parse(hardpack::testing::read_text(output))["metrics"]["collisions"].get<double>();
  MESSAGE("estimate " << estimate << ", collisions " << collisions);
  CHECK(estimate == doctest::Approx(collisions).epsilon(0.3));

  // --quiet prints nothing before the run.
  const hardpack::testing::CliOutcome quiet =
      run_cli(dir, {"generate", scene.string(), "-o", (dir / "quiet.json").string(), "--no-certify", "--quiet"}, 300);
  CHECK(quiet.status == 0);
  CHECK(quiet.errors.find("collisions expected") == std::string::npos);
}
