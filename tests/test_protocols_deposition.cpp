// The deposition protocol: particles dropped from rest under gravity with restitution e = 0.5 settle
// (no stall: the TC model), with no overlap and no particle through a wall by an independent O(N^2)
// check, a bulk packing fraction in the range of poured random packings, disks that each rest on
// something below them, the same deposit from the same scene bit for bit, and clear errors for the
// boxes a deposition cannot settle in.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "core/validation_error.hpp"
#include "protocols/make_packing.hpp"
#include "scene/scene.hpp"
#include "support/deposition_checks.hpp"

using namespace hardpack;
using nlohmann::json;
using namespace hardpack::testing;

namespace {

const DepositionResult& deposition_of(const PackingRun& run) { return std::get<DepositionResult>(run.result); }

}  // namespace

TEST_CASE("N = 2000 spheres poured with e = 0.5 settle without overlap, bulk phi of a poured packing") {
  const Scene scene = parse_scene(json::parse(R"({"dimension": 3, "seed": 1,
    "particles": {"count": 2000}, "box": {"lengths": [10, 10, 70], "periodic": [true, true, false]},
    "protocol": {"type": "deposition", "restitution": 0.5, "collisions": 200000000}})"));
  const PackingRun run = make_packing(scene);
  const DepositionResult& d = deposition_of(run);
  MESSAGE("settled " << d.settled << " at t " << d.time << ", KE/N " << d.kinetic_energy_per_particle << ", "
          << d.collisions << " collisions, " << d.wall_contacts << " wall contacts, bulk phi " << d.bulk_packing_fraction
          << " over " << d.bulk_particles << " particles, " << d.seconds << " s");
  CHECK(d.settled);
  CHECK(d.kinetic_energy_per_particle < scene.deposition.settled_kinetic_energy);
  CHECK(smallest_pair_gap(d.packing) >= -1e-10);
  CHECK(deepest_wall_penetration(d.packing) <= 1e-10);
  // Poured hard spheres, 4 diameters from the floor and the top: between loose and close random packing.
  CHECK(d.bulk_packing_fraction > 0.55);
  CHECK(d.bulk_packing_fraction < 0.65);
  CHECK(d.bulk_particles > 500);
  // Settled: the potential energy per particle is about half the deposit's height (m g <d> units).
  double top = 0;
  for (std::size_t i = 0; i < d.packing.size(); ++i) top = std::max(top, d.packing.position(i)[2]);
  CHECK(d.potential_energy_per_particle == doctest::Approx(top / 2).epsilon(0.1));
}

TEST_CASE("a few disks deposited in a walled box rest on something below them, and repeat bit for bit") {
  const json document = json::parse(R"({"dimension": 2, "seed": 3,
    "particles": {"count": 12, "distribution": {"type": "bidisperse", "ratio": 1.4}},
    "box": {"lengths": [5, 20], "periodic": [false, false]},
    "protocol": {"type": "deposition", "restitution": 0.5, "settled_kinetic_energy": 1e-7}})");
  const Scene scene = parse_scene(document);
  const PackingRun first = make_packing(scene), second = make_packing(scene);
  const DepositionResult& d = deposition_of(first);
  CHECK(d.settled);
  CHECK(d.packing.positions == deposition_of(second).packing.positions);
  CHECK(smallest_pair_gap(d.packing) >= -1e-10);
  CHECK(deepest_wall_penetration(d.packing) <= 1e-10);
  // A disk at rest under gravity has a contact below its centre: the floor, or a disk lower than it.
  const Packing& p = d.packing;
  for (std::size_t i = 0; i < p.size(); ++i) {
    INFO("disk " << i << " at height " << p.position(i)[1] << ", radius " << p.radii[i] << ", tolerance " << d.contact_tolerance);
    CHECK(supported_from_below(p, i, d.contact_tolerance));
  }
}

TEST_CASE("boxes a deposition cannot settle in are refused, naming the key") {
  const auto error_of = [](const std::string& text) {
    try {
      parse_scene(json::parse(text));
    } catch (const ValidationError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string head = R"({"dimension": 3, "particles": {"count": 100}, )";
  CHECK(error_of(head + R"("box": {"lengths": [6, 6, 30]}, "protocol": {"type": "deposition"}})").find("box.periodic") == 0);
  CHECK(error_of(head + R"("box": {"periodic": [true, true, false]}, "protocol": {"type": "deposition"}})").find("box.lengths") == 0);
  CHECK(error_of(head + R"("box": {"lengths": [6, 6, 30], "periodic": [true, true, false]},
                 "protocol": {"type": "deposition", "restitution": 1}})").find("protocol.restitution") == 0);
  CHECK(error_of(head + R"("box": {"lengths": [6, 6, 30], "periodic": [true, true, false]},
                 "protocol": {"type": "deposition", "gravity": -1}})").find("protocol.gravity") == 0);
  CHECK(error_of(head + R"("box": {"lengths": [8, 8, 30], "periodic": [false, false, true]},
                 "container": {"type": "cylinder", "axis": "z", "radius": 3}, "protocol": {"type": "deposition"}})").find("box.periodic") == 0);
  CHECK(error_of(head + R"("box": {"lengths": [8, 30, 8], "periodic": [false, false, false]},
                 "container": {"type": "cylinder", "axis": "y", "radius": 3}, "protocol": {"type": "deposition"}})").find("container") == 0);
}
