// `hardpack generate` as users run it: the binary in a child process, scene files in a temporary
// directory. Bad input exits with status 2 and names the offending key, without writing an output; a
// good scene gives a complete packing file; SIGINT gives status 130, a partial output and a checkpoint
// whose --resume reproduces the uninterrupted run.
#include <doctest/doctest.h>

#include "support/temporary_directory.hpp"
#include "support/text_file.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/packing.hpp"
#include "scene/scene.hpp"
#include "support/brute_force_overlap.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

using hardpack::testing::read_text;

namespace {

using hardpack::testing::TemporaryDirectory;

const fs::path source_dir = HARDPACK_SOURCE_DIR;

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

json read_json(const fs::path& path) { return json::parse(read_text(path)); }

struct Outcome {
  int status = -1;  // exit status, or -1 when the process did not exit normally
  std::string errors;
};

Outcome exit_outcome(int wait_status, const fs::path& stderr_path) {
  return {WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1, read_text(stderr_path)};
}

// Runs the CLI to completion with the given arguments, stderr captured.
Outcome run_cli(const TemporaryDirectory& dir, const std::vector<std::string>& args) {
  std::string command = "'" HARDPACK_CLI "'";
  for (const std::string& a : args) command += " '" + a + "'";
  const fs::path errors = dir / "stderr.txt";
  command += " 2> '" + errors.string() + "'";
  return exit_outcome(std::system(command.c_str()), errors);
}

// Starts the CLI, sends SIGINT after `delay`, and waits for it.
Outcome run_cli_interrupted(const TemporaryDirectory& dir, const std::vector<std::string>& args,
                            std::chrono::milliseconds delay) {
  const fs::path errors = dir / "stderr.txt";
  std::vector<std::string> words{HARDPACK_CLI};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const int fd = ::open(errors.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  std::this_thread::sleep_for(delay);
  ::kill(child, SIGINT);
  int wait_status = 0;
  ::waitpid(child, &wait_status, 0);
  return exit_outcome(wait_status, errors);
}

// ---------------------------------------------------------------------------------------------------

struct BadInput {
  std::string name;
  std::string scene_text;  // written to the scene file; empty: the file does not exist
  std::string named;       // what the message must name: the key path (or the file)
};

TEST_CASE("bad input: exit status 2, a message naming the key path, no output file") {
  const TemporaryDirectory dir("hardpack-cli-test");
  const std::string scene_path = (dir / "scene.json").string();
  const std::vector<BadInput> cases = {
      {"unknown key", R"({"dimension": 2, "particles": {"count": 100}, "protocol": {"growth_rat": 0.1}})",
       "protocol.growth_rat"},
      {"unknown top-level key", R"({"dimension": 2, "particles": {"count": 100}, "sed": 1})", "sed"},
      {"wrong type", R"({"dimension": 2, "particles": {"count": "100"}})", "particles.count"},
      {"out of range", R"({"dimension": 3, "particles": {"count": 100}, "protocol": {"initial_packing_fraction": 0.9}})",
       "protocol.initial_packing_fraction"},
      {"N = 0", R"({"dimension": 3, "particles": {"count": 0}})", "particles.count"},
      {"missing file", "", scene_path},
      {"JSON syntax error", R"({"dimension": 3, "particles": {"count": 100},, })", scene_path},
  };
  for (const BadInput& bad : cases) {
    CAPTURE(bad.name);
    fs::remove(scene_path);
    if (!bad.scene_text.empty()) write_text(scene_path, bad.scene_text);
    const fs::path output = dir / "out.json";
    const Outcome outcome = run_cli(dir, {"generate", scene_path, "-o", output.string(), "--quiet"});
    CAPTURE(outcome.errors);
    CHECK(outcome.status == 2);
    CHECK(outcome.errors.find(bad.named) != std::string::npos);
    CHECK_FALSE(fs::exists(output));
    CHECK_FALSE(fs::exists(output.string() + ".checkpoint.json"));
  }
  // A checkpoint that does not exist.
  const Outcome outcome = run_cli(dir, {"generate", "--resume", (dir / "none.json").string(), "-o",
                                        (dir / "out.json").string(), "--quiet"});
  CHECK(outcome.status == 2);
  CHECK(outcome.errors.find("none.json") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out.json"));
}

TEST_CASE("a small 2D bidisperse scene: a complete packing file") {
  const TemporaryDirectory dir("hardpack-cli-test");
  const fs::path scene = dir / "scene.json", output = dir / "packing.json";
  write_text(scene, R"({"dimension": 2, "seed": 5,
    "particles": {"count": 100, "distribution": {"type": "bidisperse", "ratio": 1.4, "fraction_small": 0.5}}})");
  const Outcome outcome = run_cli(dir, {"generate", scene.string(), "-o", output.string(), "--quiet"});
  INFO(outcome.errors);
  REQUIRE(outcome.status == 0);
  REQUIRE(fs::exists(output));
  const json document = read_json(output);
  for (const char* member : {"format", "version", "dimension", "box", "particles", "scene", "metrics", "contacts", "provenance"})
    CHECK_MESSAGE(document.contains(member), "missing member " << member);
  CHECK(document.value("interrupted", true) == false);
  REQUIRE(document.at("dimension") == 2);

  hardpack::Packing packing;
  packing.dimension = 2;
  packing.box = document.at("box").at("lengths").get<std::vector<double>>();
  packing.radii = document.at("particles").at("radii").get<std::vector<double>>();
  const json& positions = document.at("particles").at("positions");
  REQUIRE(positions.size() == 100);
  REQUIRE(packing.radii.size() == 100);
  std::size_t outside = 0;
  for (const json& p : positions) {
    REQUIRE(p.size() == 2);
    for (int k = 0; k < 2; ++k) {
      const double x = p[k].get<double>();
      outside += !(x >= 0 && x < packing.box[k]);
      packing.positions.push_back(x);
    }
  }
  CHECK(outside == 0);
  CHECK(hardpack::testing::smallest_relative_gap(packing) >= -1e-12);

  // The certificate rides along (N <= 2000). A backbone short of the isostatic count has floppy
  // motions by counting alone, so it must not be certified jammed.
  const json& metrics = document.at("metrics");
  REQUIRE(metrics.contains("jamming_certificate"));
  const json& certificate = metrics.at("jamming_certificate");
  MESSAGE("certificate: " << certificate.at("verdict").get<std::string>());
  const json& isostatic = metrics.at("isostatic");
  if (isostatic.at("backbone") == "hypostatic") CHECK_FALSE(certificate.at("jammed").get<bool>());
  // The plain words follow the sign of the excess over d (N' - 1) + 1, counted here from the contacts.
  const long excess = isostatic.at("backbone_contacts").get<long>() - (2 * (isostatic.at("backbone_particles").get<long>() - 1) + 1);
  CHECK(isostatic.at("excess_contacts").get<long>() == excess);
  CHECK(isostatic.at("backbone") == (excess > 0 ? "hyperstatic" : excess == 0 ? "isostatic" : "hypostatic"));
  CHECK(isostatic.at("frictional_required").get<double>() == 1.5 * isostatic.at("backbone_particles").get<double>());

  // The scene as run re-parses to itself, and to the scene file's content.
  const hardpack::Scene as_run = hardpack::parse_scene(document.at("scene"));
  CHECK(hardpack::scene_to_json(as_run) == document.at("scene"));
  CHECK(hardpack::scene_to_json(hardpack::load_scene(scene.string())) == document.at("scene"));

  const fs::path schema = source_dir / "data/schema/packing.schema.json";
  if (!fs::exists(schema)) {
    MESSAGE("skipped the JSON Schema check: " << schema.string() << " does not exist");
    return;
  }
  const std::string validate = "python3 -c \"import json, sys, jsonschema; jsonschema.validate(json.load(open(sys.argv[1])), "
                               "json.load(open(sys.argv[2])))\" '" + output.string() + "' '" + schema.string() + "'";
  CHECK(std::system(validate.c_str()) == 0);
}

// The NVE measurement through generate: its own protocol, and the form it had as an ls protocol with
// growth_rate 0 gives the same run bit for bit; the pressure is the fluid's (Carnahan–Starling).
TEST_CASE("the nve protocol: the former ls form runs the same, and measures the fluid's pressure") {
  const TemporaryDirectory dir("hardpack-cli-test");
  const fs::path nve = dir / "nve.json", former = dir / "former.json";
  write_text(nve, R"({"dimension": 3, "seed": 4, "particles": {"count": 300},
    "protocol": {"type": "nve", "packing_fraction": 0.3, "equilibration_time": 5, "time": 40}})");
  write_text(former, R"({"dimension": 3, "seed": 4, "particles": {"count": 300},
    "protocol": {"type": "ls", "initial_packing_fraction": 0.3, "growth_rate": 0, "equilibration_time": 5,
                 "stop": {"time": 40}, "finish": "none"}})");
  std::vector<json> documents;
  for (const fs::path& scene : {nve, former}) {
    const fs::path output = dir / (scene.stem().string() + "-packing.json");
    const Outcome outcome = run_cli(dir, {"generate", scene.string(), "-o", output.string(), "--quiet"});
    INFO(outcome.errors);
    REQUIRE(outcome.status == 0);
    documents.push_back(read_json(output));
  }
  CHECK(documents[0].at("particles") == documents[1].at("particles"));
  CHECK(documents[0].at("metrics") == documents[1].at("metrics"));
  CHECK(documents[0].at("scene") == documents[1].at("scene"));
  CHECK(documents[0].at("scene").at("protocol").at("type") == "nve");
  const json& metrics = documents[0].at("metrics");
  CHECK_FALSE(metrics.contains("jamming_certificate"));  // a fluid
  CHECK_FALSE(metrics.contains("jamming_finish"));
  CHECK(metrics.at("stop_reason") == "time");
  CHECK(metrics.at("measured_time").get<double>() == doctest::Approx(40).epsilon(1e-12));
  const double phi = 0.3;
  const double carnahan_starling = (1 + phi + phi * phi - phi * phi * phi) / std::pow(1 - phi, 3);
  MESSAGE("p = " << metrics.at("reduced_pressure").get<double>() << ", Carnahan-Starling " << carnahan_starling);
  CHECK(metrics.at("reduced_pressure").get<double>() == doctest::Approx(carnahan_starling).epsilon(0.04));
}

TEST_CASE("SIGINT: exit 130, a partial output and a checkpoint; --resume reproduces the uninterrupted run") {
  const TemporaryDirectory dir("hardpack-cli-test");
  const fs::path scene = dir / "scene.json";
  // Several seconds of compression.
  write_text(scene, R"({"dimension": 3, "seed": 2, "particles": {"count": 150}})");
  const fs::path whole = dir / "whole.json", partial = dir / "partial.json", resumed = dir / "resumed.json";
  const fs::path checkpoint = partial.string() + ".checkpoint.json";

  const auto started = std::chrono::steady_clock::now();
  const Outcome uninterrupted = run_cli(dir, {"generate", scene.string(), "-o", whole.string(), "--quiet"});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  INFO(uninterrupted.errors);
  REQUIRE(uninterrupted.status == 0);

  // SIGINT after 1 s, or a quarter of the run on a machine where it takes less than 4 s.
  const auto delay = std::chrono::milliseconds(static_cast<int>(std::min(1000.0, 250 * seconds)));
  const Outcome interrupted =
      run_cli_interrupted(dir, {"generate", scene.string(), "-o", partial.string(), "--quiet"}, delay);
  INFO(interrupted.errors);
  REQUIRE(interrupted.status == 130);
  REQUIRE(fs::exists(partial));
  REQUIRE(fs::exists(checkpoint));
  const json partial_document = read_json(partial);
  CHECK(partial_document.at("interrupted") == true);
  CHECK(partial_document.at("particles").at("radii").size() == 150);

  // A different scene with the checkpoint is refused.
  const fs::path other = dir / "other.json";
  write_text(other, R"({"dimension": 3, "seed": 3, "particles": {"count": 150}})");
  const Outcome mismatch =
      run_cli(dir, {"generate", other.string(), "--resume", checkpoint.string(), "-o", resumed.string(), "--quiet"});
  CHECK(mismatch.status == 2);
  CHECK_FALSE(fs::exists(resumed));

  const Outcome resume = run_cli(dir, {"generate", "--resume", checkpoint.string(), "-o", resumed.string(), "--quiet"});
  INFO(resume.errors);
  REQUIRE(resume.status == 0);
  const json expected = read_json(whole), got = read_json(resumed);
  CHECK(got.at("interrupted") == false);
  CHECK(got.at("particles") == expected.at("particles"));
  CHECK(got.at("scene") == expected.at("scene"));
  CHECK(got.at("contacts") == expected.at("contacts"));
  // Member by member, so that a failure names the metric.
  CHECK(got.at("metrics").size() == expected.at("metrics").size());
  for (const auto& [name, value] : expected.at("metrics").items()) {
    CAPTURE(name);
    CHECK(got.at("metrics").value(name, json()) == value);
  }
  MESSAGE("uninterrupted run " << seconds << " s");
}

}  // namespace
