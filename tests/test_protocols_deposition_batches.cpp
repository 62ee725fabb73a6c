// The deposition's batches and its final compaction. Batches: every particle poured once, each batch
// settled (kinetic energy per particle below the threshold) before the next comes, a deposit without
// overlap or wall penetration (independent O(N^2) checks) whose disks each rest on something, the
// same deposit bit for bit from the same seed, and a box too short for a batch refused naming the
// keys. Compaction: the deposit brought to rest under gravity, every particle's weight balanced by
// the document's contact_forces and wall_forces (unit vectors from the positions, own arithmetic) to
// 1e-9 weights along gravity and to the settling's lateral cost across it, every force-bearing pair touching, the potential energy lowered by exactly the
// reported decrease, and `hardpack analyze --only forces` reading those forces.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/validation_error.hpp"
#include "io/packing_json.hpp"
#include "jamming/gravity_settling.hpp"
#include "protocols/make_packing.hpp"
#include "scene/initial_conditions.hpp"
#include "scene/scene.hpp"
#include "support/cli_analysis.hpp"
#include "support/deposition_checks.hpp"
#include "support/temporary_directory.hpp"

using namespace hardpack;
using namespace hardpack::testing;
using nlohmann::json;

namespace {

const DepositionResult& deposition_of(const PackingRun& run) { return std::get<DepositionResult>(run.result); }

double mean_height(const Packing& p) {
  double sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) sum += p.position(i)[p.dimension - 1];
  return sum / static_cast<double>(p.size());
}

std::string error_of(const std::string& text) {
  try {
    parse_scene(json::parse(text));
  } catch (const ValidationError& e) {
    return e.what();
  }
  return "accepted";
}

const char* disks_scene = R"({"dimension": 2, "seed": 4,
  "particles": {"count": 40, "distribution": {"type": "bidisperse", "ratio": 1.4}},
  "box": {"lengths": [7, 24], "periodic": [false, false]},
  "protocol": {"type": "deposition", "restitution": 0.5, "settled_kinetic_energy": 1e-5, "batches": 4}})";

}  // namespace

TEST_CASE("disks poured in four batches: each settles before the next, all poured, no overlap, repeatable") {
  const Scene scene = parse_scene(json::parse(disks_scene));
  std::vector<DepositionProgress> reports;
  ProtocolHooks hooks;
  hooks.progress = [&](const ProtocolProgress& p) { reports.push_back(std::get<DepositionProgress>(p)); };
  const PackingRun run = make_packing(scene, hooks);
  const DepositionResult& d = deposition_of(run);
  MESSAGE("settled " << d.settled << " at t " << d.time << " after " << d.collisions << " collisions, " << reports.size()
                     << " progress reports");
  REQUIRE(d.settled);
  CHECK(d.batches_poured == 4);
  CHECK(d.packing.size() == 40);
  CHECK(d.packing.radii == make_packing(parse_scene(json::parse(disks_scene))).packing().radii);
  // Batches in order 1..4, each falling (a report above the threshold) and settled (its last report
  // below it) before the next.
  REQUIRE(!reports.empty());
  CHECK(reports.front().batch == 1);
  CHECK(reports.back().batch == 4);
  std::vector<int> fell(5, 0);
  for (std::size_t r = 0; r < reports.size(); ++r) {
    CHECK(reports[r].batches == 4);
    const bool last_of_batch = r + 1 == reports.size() || reports[r + 1].batch != reports[r].batch;
    if (r + 1 < reports.size()) CHECK((reports[r + 1].batch == reports[r].batch || reports[r + 1].batch == reports[r].batch + 1));
    if (last_of_batch) CHECK(reports[r].kinetic_energy_per_particle < scene.deposition.settled_kinetic_energy);
    if (reports[r].kinetic_energy_per_particle > 100 * scene.deposition.settled_kinetic_energy) fell[reports[r].batch] = 1;
  }
  CHECK(fell == std::vector<int>{0, 1, 1, 1, 1});
  CHECK(smallest_pair_gap(d.packing) >= -1e-10);
  CHECK(deepest_wall_penetration(d.packing) <= 1e-10);
  for (std::size_t i = 0; i < d.packing.size(); ++i) {
    INFO("disk " << i << " at height " << d.packing.position(i)[1]);
    CHECK(supported_from_below(d.packing, i, d.contact_tolerance));
  }
  CHECK(make_packing(scene).packing().positions == d.packing.positions);
}

TEST_CASE("batches: bad values and a box too short for a batch are refused, naming the keys") {
  const std::string head = R"({"dimension": 2, "particles": {"count": 20, "distribution": {"type": "bidisperse", "ratio": 1.4}},
    "box": {"lengths": [6, 30], "periodic": [false, false]},
    "protocol": {"type": "deposition", )";
  CHECK(error_of(head + R"("batches": 0}})").find("protocol.batches") == 0);
  CHECK(error_of(head + R"("batches": 21}})").find("protocol.batches") == 0);
  CHECK(error_of(head + R"("batches": 2.5}})").find("protocol.batches") == 0);
  CHECK(error_of(head + R"("final_compaction": "yes"}})").find("protocol.final_compaction") == 0);
  CHECK(error_of(head + R"("batches": 20, "final_compaction": true}})") == "accepted");
  // A scene built in code with a box the first batch of two cannot be inserted in (half the particles
  // at 0.6 of the box's area, above random insertion's 0.5 in 2D).
  Scene scene = parse_scene(json::parse(head + R"("batches": 2}})"));
  double area = 0;
  for (const double r : make_relative_radii(scene)) area += M_PI * r * r;
  scene.lengths = {4, area / 2 / 0.6 / 4};
  try {
    make_packing(scene);
    FAIL("accepted a box too short for the batch");
  } catch (const ValidationError& e) {
    INFO(std::string(e.what()));
    CHECK(std::string(e.what()).find("box.lengths, protocol.batches: batch 1 of 2") == 0);
  }
}

TEST_CASE("final compaction: weights balanced by the contacts, forces on touching pairs, energy lowered") {
  json document = json::parse(disks_scene);
  document["protocol"]["batches"] = 1;
  const PackingRun deposited = make_packing(parse_scene(document));
  document["protocol"]["final_compaction"] = true;
  const PackingRun compacted = make_packing(parse_scene(document));
  const DepositionResult& d = deposition_of(compacted);
  REQUIRE(d.settled);
  REQUIRE(d.compaction);
  const FinalCompaction& c = *d.compaction;
  const Packing& p = d.packing;
  MESSAGE(c.programs << " programs, energy decrease per particle " << c.energy_decrease_per_particle);
  CHECK(c.converged);
  // The compaction starts from the deposit the run without it ends with.
  const double before = mean_height(deposited.packing()), after = mean_height(p);
  CHECK(c.energy_decrease_per_particle > 0);
  CHECK(before - after == doctest::Approx(c.energy_decrease_per_particle).epsilon(1e-9));
  CHECK(d.potential_energy_per_particle == doctest::Approx(after).epsilon(1e-14));
  CHECK(smallest_pair_gap(p) >= -1e-10);
  CHECK(deepest_wall_penetration(p) <= 1e-10);
  // The document's forces, in weights (equal masses: 1 each).
  const json& members = compacted.members;
  std::vector<PairForce> pairs;
  std::vector<WallForce> walls;
  for (const json& e : members.at("contact_forces")) {
    pairs.push_back({e[0].get<std::size_t>(), e[1].get<std::size_t>(), e[2].get<double>()});
    CHECK(e[2].get<double>() > 0);
    CHECK(walled_relative_gap(p, pairs.back().i, pairs.back().j) < compacted_contact_tolerance);
  }
  for (const json& e : members.at("wall_forces")) {
    walls.push_back({e[0].get<std::size_t>(), e[1].get<int>(), e[2].get<double>()});
    const WallForce& w = walls.back();
    const double x = p.position(w.i)[w.wall / 2], r = p.radii[w.i];
    CHECK((w.wall % 2 == 0 ? x : p.box[w.wall / 2] - x) / r - 1 < compacted_contact_tolerance);
  }
  CHECK(pairs.size() > p.size() / 2);
  const auto net = net_forces(p, pairs, walls, std::vector<double>(p.size(), 1.0));
  for (std::size_t i = 0; i < p.size(); ++i) {
    INFO("disk " << i << " at " << p.position(i)[0] << ", " << p.position(i)[1] << " r " << p.radii[i] << ": net force " << net[i][0] << ", " << net[i][1] << " members " << members.dump());
    CHECK(std::abs(net[i][0]) <= 2 * gravity_settling_lateral_cost);  // across gravity: to the lateral cost
    CHECK(std::abs(net[i][1]) < 1e-9);
  }
  // The floor carries every weight.
  double floor = 0;
  for (const WallForce& w : walls) floor += w.wall == 2 ? w.force : 0;
  CHECK(floor == doctest::Approx(static_cast<double>(p.size())).epsilon(1e-8));
}

TEST_CASE("hardpack analyze --only forces reads a compacted deposit's contact and wall forces") {
  const TemporaryDirectory dir("hardpack-deposition-forces");
  json scene = json::parse(disks_scene);
  scene["protocol"]["final_compaction"] = true;
  const std::filesystem::path packing = generated_packing(dir, scene.dump());
  const json written = json::parse(read_text(packing));
  REQUIRE(written.contains("contact_forces"));
  REQUIRE(written.contains("wall_forces"));
  CHECK(written["metrics"]["deposition"]["final_compaction"]["converged"] == true);
  const json a = analysis_document(dir, packing, {"--only", "forces"});
  CHECK(a["forces"]["source"] == "contact_forces");
  CHECK(a["forces"]["force_bearing_contacts"].get<std::size_t>() <= written["contact_forces"].size() + written["wall_forces"].size());
  CHECK(a["forces"]["force_bearing_contacts"].get<std::size_t>() >= written["contact_forces"].size() / 2);
}

TEST_CASE("the examples: 150 spheres poured in 3 batches into a walled box and compacted, 12 disks compacted") {
  for (const char* name : {"deposition-walled-box-3d-batches.json", "deposition-2d-disks-compacted.json"}) {
    const Scene scene = load_scene(std::string(HARDPACK_SOURCE_DIR "/data/scenes/") + name);
    const PackingRun run = make_packing(scene);
    const DepositionResult& d = deposition_of(run);
    INFO(name);
    CHECK(d.settled);
    CHECK(d.batches_poured == scene.deposition.batches);
    REQUIRE(d.compaction);
    CHECK(d.compaction->converged);
    CHECK(d.compaction->energy_decrease_per_particle > 0);
    CHECK(d.packing.size() == scene.count);
    CHECK(smallest_pair_gap(d.packing) >= -1e-10);
    CHECK(deepest_wall_penetration(d.packing) <= 1e-10);
  }
}
