// Enumeration of the mechanically stable packings of 6 bidisperse disks (3 small, 3 large, ratio 1.4,
// periodic square). The physics: every isostatic class has, recounted by brute force over all periodic
// images with rattlers removed independently, exactly d (N' - 1) + 1 backbone contacts; the distinct
// packings are found with very unequal frequencies; and the invariants separate them: the spread
// within a class is far below the tolerance and the gap between classes far above it. The run is a
// function of the trials alone: 1 thread, 2 threads, 2 merged shards and 2 MPI ranks agree exactly, and
// a trial run on its own equals the same trial in the sweep. Bad input exits with status 2 and writes
// nothing.
#include <doctest/doctest.h>

#include "support/temporary_directory.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/packing.hpp"
#include "enumeration/enumeration_document.hpp"
#include "enumeration/enumeration_trials.hpp"
#include "io/packing_json.hpp"
#include "scene/scene.hpp"
#include "support/brute_force_overlap.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace hardpack;

namespace {

using hardpack::testing::TemporaryDirectory;

const char* const six_disks_scene = R"({"dimension": 2, "seed": 11,
  "particles": {"count": 6, "distribution": {"type": "bidisperse", "ratio": 1.4, "fraction_small": 0.5}}})";

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

json read_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

struct Outcome {
  int status = -1;
  std::string errors;
};

// `launcher` runs the CLI under another program (mpirun) when given.
Outcome run_cli(const TemporaryDirectory& dir, const std::vector<std::string>& args, const std::string& launcher = "") {
  std::string command = launcher + "'" HARDPACK_CLI "'";
  for (const std::string& a : args) command += " '" + a + "'";
  const std::string errors = dir / "stderr.txt";
  command += " 2> '" + errors + "'";
  const int status = std::system(command.c_str());
  std::ifstream in(errors);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

struct BruteForceBackbone {
  std::size_t particles = 0, contacts = 0;
};

// Contacts over every periodic image; rattlers (fewer than d + 1 contacts to non-rattlers) removed
// until none is left. Independent of the library's contact network.
BruteForceBackbone brute_force_backbone(const Packing& packing, double tolerance) {
  const std::vector<testing::PairGap> contacts = testing::pairs_below(packing, tolerance);
  std::vector<bool> rattler(packing.size(), false);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < packing.size(); ++i) {
      if (rattler[i]) continue;
      const auto degree = std::count_if(contacts.begin(), contacts.end(), [&](const testing::PairGap& c) {
        return (c.i == i && !rattler[c.j]) || (c.j == i && !rattler[c.i]);
      });
      if (degree < packing.dimension + 1) rattler[i] = changed = true;
    }
  }
  BruteForceBackbone backbone;
  backbone.particles = static_cast<std::size_t>(std::count(rattler.begin(), rattler.end(), false));
  backbone.contacts = static_cast<std::size_t>(std::count_if(
      contacts.begin(), contacts.end(), [&](const testing::PairGap& c) { return !rattler[c.i] && !rattler[c.j]; }));
  return backbone;
}

EnumerationRun sweep(const Scene& scene, std::uint64_t trials, unsigned threads) {
  std::vector<std::uint64_t> indices(trials);
  for (std::uint64_t k = 0; k < trials; ++k) indices[k] = k;
  EnumerationRun run{scene, trials, default_enumeration_tolerance(scene), {}};
  for (const EnumerationTrial& t : run_enumeration_trials(scene, indices, threads))
    run.records.push_back({t.index, t.invariants, trial_packing_document(t, scene.output.length_unit)});
  return run;
}

}  // namespace

TEST_CASE("6 bidisperse disks: distinct packings, isostatic by brute force, unequal frequencies, separated invariants") {
  const Scene scene = parse_scene(json::parse(six_disks_scene));
  const json document = enumeration_document(sweep(scene, 200, 2));
  const json& classes = document.at("classes");
  const std::size_t count = classes.size();
  MESSAGE(count << " distinct packings in 200 trials");
  REQUIRE(count >= 2);

  std::size_t isostatic_trials = 0, total = 0;
  double largest_frequency = 0;
  for (const json& c : classes) {
    total += c.at("count").get<std::size_t>();
    largest_frequency = std::max(largest_frequency, c.at("frequency").get<double>());
    if (c.at("stability") != "isostatic") continue;
    isostatic_trials += c.at("count").get<std::size_t>();
    const json& representative = c.at("representative");
    const BruteForceBackbone backbone =
        brute_force_backbone(packing_from_json(representative), representative.at("metrics").at("contact_tolerance").get<double>());
    CHECK(backbone.particles == c.at("backbone_particles").get<std::size_t>());
    CHECK(backbone.contacts == 2 * (backbone.particles - 1) + 1);
    CHECK(backbone.contacts == c.at("contacts").get<std::size_t>());
  }
  CHECK(total == 200);
  // LS at p = 1e12 ends jammed: nearly every trial is in an isostatic packing.
  CHECK(isostatic_trials >= 180);
  CHECK(largest_frequency > 2.0 / static_cast<double>(count));

  const json& separation = document.at("separation");
  const double tolerance = separation.at("tolerance").get<double>();
  MESSAGE("within class " << separation.at("within_class") << ", tolerance " << tolerance << ", between classes "
                          << separation.at("between_classes"));
  CHECK(separation.at("within_class").get<double>() < 1e-2 * tolerance);
  REQUIRE(separation.at("between_classes").is_number());
  CHECK(separation.at("between_classes").get<double>() > 1e2 * tolerance);
}

// LS (to p = 1e4) and MC growth (1000 iterations), each finished by linear programming, jam the same
// 6 disks into exactly jammed packings: every class of either method is isostatic, and every packing
// LS finds in more than 0.5 % of its trials MC finds too, at the same phi and q2 to round-off. The
// methods weight the packings differently (the frequencies differ), and MC, whose random points start
// far from equilibrium, also reaches looser packings that LS's equilibrated compression rarely does.
TEST_CASE("6 bidisperse disks: LS and MC, both finished exactly, find the same isostatic packings at other frequencies") {
  json ls_scene = json::parse(six_disks_scene), mc_scene = ls_scene;
  ls_scene["protocol"] = {{"type", "ls"}, {"stop", {{"reduced_pressure", 1e4}}}, {"finish", "linear_programming"}};
  mc_scene["protocol"] = {{"type", "mc"}, {"iterations", 1000}, {"finish", "linear_programming"}};
  const std::uint64_t trials = 2000;
  const json ls = enumeration_document(sweep(parse_scene(ls_scene), trials, 2)).at("classes");
  const json mc = enumeration_document(sweep(parse_scene(mc_scene), trials, 2)).at("classes");
  MESSAGE("LS: " << ls.size() << " classes, MC: " << mc.size() << " classes in " << trials << " trials each");
  for (const json* classes : {&ls, &mc})
    for (const json& c : *classes) {
      CHECK(c.at("stability") == "isostatic");
      // 2N' - 1: 11 without rattlers, 9 with one
      CHECK(c.at("contacts").get<std::size_t>() == 2 * c.at("backbone_particles").get<std::size_t>() - 1);
    }
  std::size_t shared = 0;
  double largest_frequency_ratio = 1;
  for (const json& a : ls) {
    const double phi = a.at("packing_fraction").get<double>(), q2 = a.at("q2").get<double>();
    const auto match = std::find_if(mc.begin(), mc.end(), [&](const json& b) {
      return std::abs(b.at("packing_fraction").get<double>() - phi) < 1e-6;
    });
    if (a.at("count").get<std::uint64_t>() * 200 <= trials) continue;  // rare in LS: MC need not have met it
    CAPTURE(phi);
    REQUIRE(match != mc.end());
    ++shared;
    CHECK(std::abs(match->at("packing_fraction").get<double>() - phi) < 1e-12);
    CHECK(std::abs(match->at("q2").get<double>() - q2) < 1e-9 * std::abs(q2));
    const double ratio = a.at("frequency").get<double>() / match->at("frequency").get<double>();
    largest_frequency_ratio = std::max({largest_frequency_ratio, ratio, 1 / ratio});
  }
  CHECK(shared >= 5);
  // Counts of ~100 or more in 2000 trials scatter by ~10 %: a factor 2 is a real difference.
  CHECK(largest_frequency_ratio > 2);
}

TEST_CASE("enumerate: 1 thread, 2 threads, merged shards and 2 MPI ranks agree; a trial alone equals it in the sweep") {
  TemporaryDirectory dir("hardpack-enumeration-test");
  const std::string scene = dir / "scene.json";
  write_text(scene, six_disks_scene);
  const std::string trials = "24";
  REQUIRE(run_cli(dir, {"enumerate", scene, "--trials", trials, "-o", dir / "one.json", "--quiet"}).status == 0);
  REQUIRE(run_cli(dir, {"enumerate", scene, "--trials", trials, "--threads", "2", "-o", dir / "two.json", "--csv",
                        dir / "two.csv", "--quiet"}).status == 0);
  REQUIRE(run_cli(dir, {"enumerate", scene, "--trials", trials, "--shard", "0/2", "-o", dir / "s0.json", "--quiet"}).status == 0);
  REQUIRE(run_cli(dir, {"enumerate", scene, "--trials", trials, "--shard", "1/2", "-o", dir / "s1.json", "--quiet"}).status == 0);
  REQUIRE(run_cli(dir, {"merge", dir / "s1.json", dir / "s0.json", "-o", dir / "merged.json"}).status == 0);
  REQUIRE(run_cli(dir, {"enumerate", scene, "--trials", trials, "--shard", "7/24", "-o", dir / "alone.json", "--quiet"}).status == 0);
  std::vector<const char*> same_as_one = {"two.json", "merged.json"};
  const std::string mpiexec = HARDPACK_MPIEXEC;
  if (mpiexec.empty()) {
    MESSAGE("skipped: hardpack was built without MPI (libopenmpi-dev absent at configure time)");
  } else {
    // Open MPI refuses root unless told; --oversubscribe lets 2 ranks run on a 1-core machine too.
    const std::string launcher = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 '" + mpiexec +
                                 "' -np 2 --oversubscribe ";
    const Outcome ranks = run_cli(dir, {"enumerate", scene, "--trials", trials, "-o", dir / "ranks.json", "--quiet"}, launcher);
    REQUIRE_MESSAGE(ranks.status == 0, ranks.errors);
    CHECK(read_json(dir / "ranks.json").at("provenance").at("mpi_ranks") == 2);
    same_as_one.push_back("ranks.json");
  }

  const json one = read_json(dir / "one.json");
  CHECK(one.at("format") == "hardpack-enumeration");
  CHECK(one.at("assignments").size() == 24);
  for (const char* name : same_as_one) {
    const json other = read_json(dir / name);
    for (const char* member : {"scene", "trials", "trials_run", "classes", "assignments", "separation", "trial_invariants"})
      CHECK_MESSAGE(other.at(member) == one.at(member), name << ": " << member);
  }
  const json alone = read_json(dir / "alone.json");
  REQUIRE(alone.at("trial_invariants").size() == 1);
  CHECK(alone.at("trial_invariants")[0] == one.at("trial_invariants")[7]);

  std::ifstream csv(dir / "two.csv");
  std::string header, row;
  std::getline(csv, header);
  std::size_t rows = 0;
  while (std::getline(csv, row)) ++rows;
  CHECK(header.rfind("class,count,frequency,packing_fraction", 0) == 0);
  CHECK(rows == one.at("classes").size());
}

TEST_CASE("enumerate and merge: bad input exits with status 2, names the problem and writes nothing") {
  TemporaryDirectory dir("hardpack-enumeration-test");
  const std::string scene = dir / "scene.json", other = dir / "other.json";
  write_text(scene, six_disks_scene);
  write_text(other, R"({"dimension": 2, "seed": 12, "particles": {"count": 6, "distribution": {"type": "bidisperse"}}})");
  write_text(dir / "two.json", R"({"dimension": 2, "particles": {"count": 2}})");
  write_text(dir / "many.json", R"({"dimension": 2, "particles": {"count": 65}})");
  REQUIRE(run_cli(dir, {"enumerate", scene, "--trials", "4", "--shard", "0/2", "-o", dir / "a.json", "--quiet"}).status == 0);
  REQUIRE(run_cli(dir, {"enumerate", other, "--trials", "4", "--shard", "1/2", "-o", dir / "b.json", "--quiet"}).status == 0);

  const std::string out = dir / "out.json";
  struct Case {
    std::vector<std::string> args;
    std::string named;
  };
  const std::vector<Case> cases = {
      {{"enumerate", dir / "two.json", "--trials", "4", "-o", out}, "particles.count"},
      {{"enumerate", dir / "many.json", "--trials", "4", "-o", out}, "particles.count"},
      {{"enumerate", scene, "--trials", "0", "-o", out}, "--trials"},
      {{"enumerate", scene, "-o", out}, "--trials"},
      {{"enumerate", scene, "--trials", "4", "--shard", "3/2", "-o", out}, "--shard"},
      {{"enumerate", scene, "--trials", "4", "--shard", "1/0", "-o", out}, "--shard"},
      {{"enumerate", scene, "--trials", "4", "--shard", "x", "-o", out}, "--shard"},
      {{"merge", dir / "a.json", dir / "b.json", "-o", out}, "scene differs"},
      {{"merge", dir / "a.json", dir / "a.json", "-o", out}, "both hold trial"},
  };
  for (const Case& c : cases) {
    const Outcome outcome = run_cli(dir, c.args);
    CHECK_MESSAGE(outcome.status == 2, c.args[1] << " " << c.named << ": " << outcome.errors);
    CHECK_MESSAGE(outcome.errors.find(c.named) != std::string::npos, outcome.errors);
    CHECK(!fs::exists(out));
  }
}
