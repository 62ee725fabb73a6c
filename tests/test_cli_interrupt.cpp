// SIGINT and SIGTERM in every long phase, sent to the CLI in a child process once its stderr shows
// the phase: the command exits with status 130 within seconds and writes what is valid, marked
// interrupted: generate the packing so far (no overlaps, by brute force) in the compression's
// linear-programming finish (stopped inside a CLP solve), in MC growth, and the finished packing
// without a certificate (written before it) when the certificate is interrupted; enumerate, on two
// threads, the finished trials, equal to the same trials of an uninterrupted run; certify and
// analyze nothing at all.
#include <doctest/doctest.h>

#include "support/brute_force_overlap.hpp"
#include "support/cli_child.hpp"
#include "support/temporary_directory.hpp"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/packing.hpp"
#include "io/packing_json.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using hardpack::testing::CliChild;
using hardpack::testing::TemporaryDirectory;
using namespace std::chrono_literals;

namespace {

// Bounds: the phases start within minutes on a loaded machine, and an interrupt acts within seconds.
constexpr auto phase_limit = 600s;
constexpr auto exit_limit = 30s;
constexpr double prompt_seconds = 5;

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

json read_json(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

int run_cli(const TemporaryDirectory& dir, const std::vector<std::string>& args) {
  std::string command = "'" HARDPACK_CLI "'";
  for (const std::string& a : args) command += " '" + a + "'";
  command += " > /dev/null 2> '" + (dir / "run.txt").string() + "'";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Starts the command, waits for `phase_text` on its stderr, waits `delay` more, sends `signal`, and
// checks that it exits promptly with status 130.
void interrupt_in_phase(const TemporaryDirectory& dir, const std::vector<std::string>& args, const std::string& phase_text,
                        int signal, std::chrono::milliseconds delay = 0ms) {
  CliChild child(args, dir / "stderr.txt");
  REQUIRE(child.started());
  const bool reached = child.wait_for(phase_text, phase_limit);
  INFO(child.errors());
  REQUIRE_MESSAGE(reached, "the phase's line \"" << phase_text << "\" never came");
  std::this_thread::sleep_for(delay);
  const CliChild::Exit exit = child.interrupt(signal, exit_limit);
  INFO(child.errors());
  CHECK(exit.status == 130);
  CHECK(exit.seconds < prompt_seconds);
  MESSAGE(args[0] << ": exit " << exit.status << " " << exit.seconds << " s after signal " << signal << " in \""
                  << phase_text << "\"");
}

// A packing file that an interrupt wrote: every particle there, none overlapping (brute force), marked.
hardpack::Packing check_interrupted_packing(const json& document, std::size_t particles, const std::string& phase) {
  CHECK(document.at("interrupted") == true);
  CHECK(document.value("interrupted_during", "") == phase);
  const hardpack::Packing packing = hardpack::packing_from_json(document);
  REQUIRE(packing.size() == particles);
  CHECK(hardpack::testing::smallest_relative_gap(packing) >= -1e-12);
  return packing;
}

TEST_CASE("SIGTERM inside the linear-programming finish: status 130 within seconds, the packing so far, a checkpoint") {
  const TemporaryDirectory dir("hardpack-interrupt-test");
  const fs::path output = dir / "packing.json", checkpoint = output.string() + ".checkpoint.json";
  // The default scene (3D N = 1000): its finish solves programs for several seconds, the first of
  // them a primal simplex from scratch.
  interrupt_in_phase(dir, {"generate", HARDPACK_SOURCE_DIR "/data/scenes/default.json", "-o", output.string()},
                     "linear_programming", SIGTERM, 500ms);
  const json document = read_json(output);
  check_interrupted_packing(document, 1000, "linear_programming");
  CHECK(document.at("metrics").at("stop_reason") == "interrupted");
  CHECK(document.at("metrics").at("linear_programming_finish").at("converged") == false);
  CHECK_FALSE(document.at("metrics").contains("jamming_certificate"));
  // The checkpoint is the compression's end, from which --resume repeats the finish (the library test
  // checks that the resumed run is the uninterrupted one, bit for bit).
  const json state = read_json(checkpoint).at("state");
  CHECK(state.at("stage") == "linear_programming");
  CHECK(state.at("positions").size() == 3000);
}

TEST_CASE("SIGINT in the certificate: the finished packing without a certificate; certify and analyze write nothing") {
  const TemporaryDirectory dir("hardpack-interrupt-test");
  const fs::path scene = dir / "scene.json", output = dir / "packing.json", whole = dir / "whole.json";
  // Stopped at p = 1e6 without a finish: the contact gaps are too wide for the linear algebra's proof,
  // so the certificate solves its programs (several seconds at N = 1000).
  write_text(scene, R"({"dimension": 3, "seed": 1, "particles": {"count": 1000},
    "protocol": {"growth_rate": 0.01, "rescale_period": 2, "stop": {"reduced_pressure": 1e6}, "finish": "none"}})");
  interrupt_in_phase(dir, {"generate", scene.string(), "-o", output.string()}, "jamming certificate", SIGINT);
  const json document = read_json(output);
  check_interrupted_packing(document, 1000, "jamming_certificate");
  CHECK_FALSE(document.at("metrics").contains("jamming_certificate"));
  CHECK(document.at("metrics").at("stop_reason") == "reduced_pressure");
  CHECK_FALSE(fs::exists(output.string() + ".checkpoint.json"));
  // The packing is the finished run's: the same as without the certificate.
  REQUIRE(run_cli(dir, {"generate", scene.string(), "-o", whole.string(), "--no-certify", "--quiet"}) == 0);
  CHECK(document.at("particles") == read_json(whole).at("particles"));

  // certify and analyze of that packing, interrupted inside the same programs: nothing written.
  const fs::path certificate = dir / "certificate.json", analysis = dir / "analysis.json";
  for (const auto& [args, written] : std::vector<std::pair<std::vector<std::string>, fs::path>>{
           {{"certify", whole.string(), "-o", certificate.string()}, certificate},
           {{"analyze", whole.string(), "--only", "contacts,certify", "-o", analysis.string()}, analysis}}) {
    CliChild child(args, dir / "stderr.txt");
    REQUIRE(child.started());
    std::this_thread::sleep_for(1s);
    const CliChild::Exit exit = child.interrupt(args[0] == "certify" ? SIGINT : SIGTERM, exit_limit);
    const std::string errors = child.errors();
    CAPTURE(errors);
    CHECK(exit.status == 130);
    CHECK(exit.seconds < prompt_seconds);
    CHECK(errors.find("hardpack " + args[0] + ": interrupted; nothing written") != std::string::npos);
    CHECK_FALSE(fs::exists(written));
    MESSAGE(args[0] << ": exit " << exit.status << " " << exit.seconds << " s after the signal");
  }
}

TEST_CASE("SIGINT in MC growth: the packing so far") {
  const TemporaryDirectory dir("hardpack-interrupt-test");
  const fs::path scene = dir / "scene.json", output = dir / "packing.json";
  write_text(scene, R"({"dimension": 3, "seed": 1, "particles": {"count": 1000},
    "protocol": {"type": "mc", "iterations": 1000000, "tolerance": 0}})");
  interrupt_in_phase(dir, {"generate", scene.string(), "-o", output.string()}, "mc iteration", SIGINT);
  const json document = read_json(output);
  check_interrupted_packing(document, 1000, "mc_growth");
  CHECK(document.at("metrics").at("iterations").get<std::uint64_t>() < 1000000);
  CHECK(document.at("metrics").at("iterations").get<std::uint64_t>() > 0);
}

// Invariants by trial index.
std::map<std::uint64_t, json> trial_invariants(const json& document) {
  std::map<std::uint64_t, json> by_trial;
  for (const json& t : document.at("trial_invariants")) by_trial[t.at("trial").get<std::uint64_t>()] = t;
  return by_trial;
}

TEST_CASE("SIGINT in enumerate --threads 2: the finished trials, as an uninterrupted run has them; --resume completes") {
  const TemporaryDirectory dir("hardpack-interrupt-test");
  const fs::path scene = dir / "scene.json", partial = dir / "partial.json";
  write_text(scene, R"({"dimension": 2, "seed": 5, "protocol": {"type": "ls"},
    "particles": {"count": 6, "distribution": {"type": "bidisperse", "ratio": 1.4, "fraction_small": 0.5}}})");
  interrupt_in_phase(dir, {"enumerate", scene.string(), "--trials", "1000000", "--threads", "2", "-o", partial.string()},
                     "trial ", SIGINT);
  const json document = read_json(partial);
  CHECK(document.at("interrupted") == true);
  CHECK(document.at("trials") == 1000000);
  const std::map<std::uint64_t, json> finished = trial_invariants(document);
  REQUIRE(finished.size() >= 1);
  CHECK(document.at("trials_run") == finished.size());
  CHECK(document.at("assignments").size() == finished.size());
  // The same trials in a run of the first K, uninterrupted: trial k is seeded by its index alone.
  const std::uint64_t first_k = finished.rbegin()->first + 1;
  const fs::path uninterrupted = dir / "uninterrupted.json";
  REQUIRE(run_cli(dir, {"enumerate", scene.string(), "--trials", std::to_string(first_k), "-o", uninterrupted.string(),
                        "--quiet"}) == 0);
  const std::map<std::uint64_t, json> expected = trial_invariants(read_json(uninterrupted));
  for (const auto& [trial, invariants] : finished) {
    CAPTURE(trial);
    REQUIRE(expected.contains(trial));
    CHECK(invariants == expected.at(trial));
  }
  MESSAGE(finished.size() << " trials finished, the last " << first_k - 1);

  // --resume runs what a result lacks (here: shard 0 of 2 stands for a partial result) and gives the
  // result of the whole run.
  const fs::path half = dir / "half.json", resumed = dir / "resumed.json", whole = dir / "whole.json";
  REQUIRE(run_cli(dir, {"enumerate", scene.string(), "--trials", "40", "--shard", "0/2", "-o", half.string(), "--quiet"}) == 0);
  REQUIRE(run_cli(dir, {"enumerate", scene.string(), "--trials", "40", "--threads", "2", "--resume", half.string(), "-o",
                        resumed.string(), "--quiet"}) == 0);
  REQUIRE(run_cli(dir, {"enumerate", scene.string(), "--trials", "40", "-o", whole.string(), "--quiet"}) == 0);
  json got = read_json(resumed), want = read_json(whole);
  got.erase("provenance");
  want.erase("provenance");
  CHECK(got == want);
  // A result of another K is refused before any trial runs.
  CHECK(run_cli(dir, {"enumerate", scene.string(), "--trials", "41", "--resume", half.string(), "-o",
                      (dir / "refused.json").string(), "--quiet"}) == 2);
  CHECK_FALSE(fs::exists(dir / "refused.json"));
}

}  // namespace
