// A deposit in a cylinder through the real LIGGGHTS with the walls `convert --liggghts-input` writes:
// hardpack pours ~300 spheres into a closed can along z (the deposition protocol), convert writes the
// data file and the snippet (boundary f f f, zplane floor and lid, zcylinder), LIGGGHTS relaxes the
// deposit under gravity with Hertz-Mindlin friction, and its dump comes back through convert
// (--container, --box) into analyze. The physics ties the result to the run: the count and radii
// survive exactly; no particle leaves the can by more than the Hertz overlap that the whole
// deposit's weight could make; the floor carries the deposit (particles overlap it); the centre of
// mass stays within a small fraction of a diameter; analyze's contacts and wall contacts are the
// overlapping pairs and particle-wall overlaps counted here by brute force. The LAMMPS snippet
// (fix wall/gran, wall/gran/region) runs too. Each part skips, saying so, when its program is absent.
// Without a program: a sphere container, which LIGGGHTS has no wall for, is refused with nothing
// written, and the snippets apply to data file output only.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "interop/format_dispatch.hpp"
#include "interop/text_lines.hpp"
#include "io/packing_json.hpp"
#include "support/cli_analysis.hpp"
#include "support/cli_process.hpp"
#include "support/external_program.hpp"
#include "support/temporary_directory.hpp"
#include "support/text_file.hpp"

namespace fs = std::filesystem;
using hardpack::Packing;
using hardpack::testing::find_program;
using hardpack::testing::read_text;
using hardpack::testing::run_cli;
using hardpack::testing::run_in;
using hardpack::testing::TemporaryDirectory;

namespace {

// 300 spheres poured into a closed can: radius 4, height 16 (mean diameters).
constexpr double can_radius = 4;
const std::string scene = R"({"dimension": 3, "particles": {"count": 300, "distribution": {"type": "monodisperse"}},
  "box": {"lengths": [8, 8, 16], "periodic": [false, false, false]},
  "container": {"type": "cylinder", "axis": "z", "radius": 4},
  "protocol": {"type": "deposition", "gravity": 1, "restitution": 0.5}, "seed": 5})";

// LIGGGHTS in SI with one hardpack length = 2^-10 m (a power of two: scaling there and back is exact).
constexpr double scale = 0x1p-10;
constexpr double young = 5e6, poisson = 0.45, density = 2500, gravity = 9.81;
constexpr int steps = 4000;
constexpr double timestep = 2e-6;

std::string liggghts_script() {
  return "atom_style sphere\natom_modify map array\nnewton off\ncommunicate single vel yes\nunits si\n"
         "include walls.in\n"
         "neighbor 0.0002 bin\nneigh_modify delay 0\n"
         "fix m1 all property/global youngsModulus peratomtype " + hardpack::format_double(young) + "\n"
         "fix m2 all property/global poissonsRatio peratomtype " + hardpack::format_double(poisson) + "\n"
         "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5\n"
         "fix m4 all property/global coefficientFriction peratomtypepair 1 0.5\n"
         "pair_style gran model hertz tangential history\npair_coeff * *\n"
         "timestep " + hardpack::format_double(timestep) + "\n"
         "fix g all gravity " + hardpack::format_double(gravity) + " vector 0 0 -1\nfix integrate all nve/sphere\n"
         "thermo 1000\nthermo_style custom step atoms ke\n"
         "dump out all custom " + std::to_string(steps) + " out.dump id x y z radius\n"
         "dump_modify out format \"%d %.17g %.17g %.17g %.17g\" sort id\nrun " + std::to_string(steps) + "\n";
}

double centre_of_mass_height(const Packing& p) {
  double weighted = 0, mass = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double m = std::pow(p.radii[i], 3);
    weighted += m * p.position(i)[2];
    mass += m;
  }
  return weighted / mass;
}

// Pairs with a negative relative gap, by brute force (every axis walled: no images).
std::size_t overlapping_pairs(const Packing& p) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double* a = p.position(i);
      const double* b = p.position(j);
      count += std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) < p.radii[i] + p.radii[j];
    }
  return count;
}

// The distances to the can's walls: floor, lid and the cylinder about the box's centre line.
struct WallClearances {
  double floor, lid, side;
};
WallClearances clearances(const Packing& p, std::size_t i, double radius) {
  const double* x = p.position(i);
  return {x[2], p.box[2] - x[2], radius - std::hypot(x[0] - p.box[0] / 2, x[1] - p.box[1] / 2)};
}

}  // namespace

TEST_CASE("LIGGGHTS relaxes a deposit in hardpack's cylinder walls: it stays in the can, settled, read back by convert and analyze") {
  const auto program = find_program("liggghts");
  if (!program) {
    MESSAGE("skipped: liggghts is not installed (Debian package liggghts)");
    return;
  }
  const TemporaryDirectory dir("hardpack-interop-liggghts-walls");
  const fs::path packing_path = hardpack::testing::generated_packing(dir, scene);
  const Packing deposit = hardpack::load_packing(packing_path.string());
  REQUIRE(deposit.size() == 300);

  const auto converted = run_cli(dir, {"convert", packing_path.string(), (dir / "packing.data").string(), "--scale",
                                       hardpack::format_double(scale), "--density", hardpack::format_double(density),
                                       "--liggghts-input", (dir / "walls.in").string()}, 60);
  CAPTURE(converted.errors);
  REQUIRE(converted.status == 0);
  const std::string walls = read_text(dir / "walls.in");
  CAPTURE(walls);
  CHECK(walls.find("boundary f f f\n") != std::string::npos);
  CHECK(walls.find("zcylinder " + hardpack::format_double(can_radius * scale) + " " +
                   hardpack::format_double(4 * scale) + " " + hardpack::format_double(4 * scale) + "\n") != std::string::npos);

  std::ofstream(dir / "in.run") << liggghts_script();
  const auto start = std::chrono::steady_clock::now();
  REQUIRE_MESSAGE(run_in(dir.path(), "timeout -s KILL 60 '" + program->string() + "' -in in.run -log log.txt -screen none") == 0,
                  read_text(dir / "log.txt"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  MESSAGE("LIGGGHTS: " << steps << " steps of " << deposit.size() << " spheres in " << seconds << " s");

  // Back in hardpack's unit, with the exact box (the dump writes its bounds at 6 digits) and the can.
  const std::string box = hardpack::format_double(deposit.box[0] * scale) + "," + hardpack::format_double(deposit.box[1] * scale) +
                          "," + hardpack::format_double(deposit.box[2] * scale);
  const auto back = run_cli(dir, {"convert", (dir / "out.dump").string(), (dir / "back.json").string(), "--box", box,
                                  "--container", "cylinder,z," + hardpack::format_double(can_radius * scale), "--scale", "1024",
                                  "--overlap-tolerance", "0.1"}, 60);
  CAPTURE(back.errors);
  REQUIRE(back.status == 0);
  const Packing relaxed = hardpack::load_packing((dir / "back.json").string());
  REQUIRE(relaxed.size() == deposit.size());
  CHECK(relaxed.radii == deposit.radii);
  CHECK(relaxed.box == deposit.box);
  CHECK(relaxed.boundary == deposit.boundary);

  // No contact can carry more than the deposit's weight W, so no overlap with a wall exceeds the
  // Hertz overlap under W: F = (4/3) E* sqrt(r) delta^(3/2), E* = E / (2 (1 - nu^2)) for a wall of
  // the same material (LIGGGHTS's Hertz law, in the dump's SI units).
  double weight = 0;
  for (double r : relaxed.radii) weight += density * 4.0 / 3 * std::numbers::pi * std::pow(r * scale, 3) * gravity;
  const double effective_modulus = young / (2 * (1 - poisson * poisson));
  const double radius = relaxed.radii[0] * scale;  // monodisperse
  const double largest_overlap = std::pow(weight / (4.0 / 3 * effective_modulus * std::sqrt(radius)), 2.0 / 3) / radius;
  double deepest_floor = -INFINITY, deepest_side = -INFINITY, deepest_lid = -INFINITY;  // 1 - clearance / r
  std::size_t wall_overlaps = 0;
  for (std::size_t i = 0; i < relaxed.size(); ++i) {
    const WallClearances c = clearances(relaxed, i, can_radius);
    const double r = relaxed.radii[i];
    deepest_floor = std::max(deepest_floor, 1 - c.floor / r);
    deepest_side = std::max(deepest_side, 1 - c.side / r);
    deepest_lid = std::max(deepest_lid, 1 - c.lid / r);
    wall_overlaps += (c.floor < r) + (c.side < r) + (c.lid < r);
  }
  MESSAGE("deepest wall overlaps / r: floor " << deepest_floor << ", side " << deepest_side << ", lid " << deepest_lid
                                              << "; the Hertz bound under the whole weight " << largest_overlap);
  CHECK(deepest_floor > 0);  // the floor carries the deposit
  CHECK(deepest_floor < largest_overlap);
  CHECK(deepest_side < largest_overlap);
  CHECK(deepest_lid < 0);  // nothing reaches the lid

  // Settled: the centre of mass sinks by the contacts' compression only.
  const double sink = centre_of_mass_height(deposit) - centre_of_mass_height(relaxed);
  MESSAGE("centre of mass sank by " << sink << " mean diameters");
  CHECK(std::abs(sink) < 0.02);

  // analyze at a contact tolerance far below the overlaps: its contacts are the overlapping pairs.
  const nlohmann::json analysis = hardpack::testing::analysis_document(dir, dir / "back.json", {"--gap-tolerance", "1e-12"});
  const std::size_t pairs = overlapping_pairs(relaxed);
  MESSAGE("analyze: " << analysis.at("contacts").at("contacts") << " contacts (brute force " << pairs << "), "
                      << analysis.at("walls").at("wall_contacts").at("total") << " wall contacts (brute force " << wall_overlaps
                      << "), C = " << analysis.at("contacts").at("C"));
  CHECK(analysis.at("contacts").at("contacts") == pairs);
  CHECK(analysis.at("walls").at("wall_contacts").at("total") == wall_overlaps);
  CHECK(pairs > relaxed.size());  // a resting deposit: on average more than 2 contacts a particle
}

TEST_CASE("LAMMPS runs hardpack's wall snippet: fix wall/gran planes and the cylinder as wall/gran/region keep a deposit") {
  const auto program = find_program("lmp");
  if (!program) {
    MESSAGE("skipped: lmp is not installed (Debian package lammps)");
    return;
  }
  const TemporaryDirectory dir("hardpack-interop-lammps-walls");
  const fs::path packing_path = hardpack::testing::generated_packing(dir, scene);
  const Packing deposit = hardpack::load_packing(packing_path.string());
  const auto converted = run_cli(dir, {"convert", packing_path.string(), (dir / "packing.data").string(), "--lammps-input",
                                       (dir / "walls.in").string()}, 60);
  CAPTURE(converted.errors);
  REQUIRE(converted.status == 0);
  // LJ units, a damped Hooke contact with friction, gravity 1 along -z, 2000 steps.
  std::ofstream(dir / "in.run")
      << "units lj\natom_style sphere\ncomm_modify vel yes\n"
         "variable hardpack_wall_model string \"hooke/history 20000 NULL 50 NULL 0.5 1\"\n"
         "include walls.in\n"
         "pair_style gran/hooke/history 20000 NULL 50 NULL 0.5 1\npair_coeff * *\nneighbor 0.2 bin\n"
         "timestep 0.0005\nfix g all gravity 1 vector 0 0 -1\nfix integrate all nve/sphere\n"
         "dump out all custom 2000 out.dump id x y z radius\ndump_modify out format float %.17g sort id\nrun 2000\n";
  REQUIRE_MESSAGE(run_in(dir.path(), "timeout -s KILL 60 '" + program->string() + "' -in in.run -log log.txt -screen none") == 0,
                  read_text(dir / "log.txt"));
  const auto back = run_cli(dir, {"convert", (dir / "out.dump").string(), (dir / "back.json").string(), "--container",
                                  "cylinder,z,4", "--overlap-tolerance", "0.1"}, 60);
  CAPTURE(back.errors);
  REQUIRE(back.status == 0);
  const Packing relaxed = hardpack::load_packing((dir / "back.json").string());
  REQUIRE(relaxed.size() == deposit.size());
  CHECK(relaxed.radii == deposit.radii);
  double deepest_side = -INFINITY;
  for (std::size_t i = 0; i < relaxed.size(); ++i)
    deepest_side = std::max(deepest_side, 1 - clearances(relaxed, i, can_radius).side / relaxed.radii[i]);
  MESSAGE("LAMMPS: deepest overlap with the cylinder / r " << deepest_side);
  // Hooke: no contact carries more than the weight W = sum m g (m = (4/3) pi r^3 at density 1), so
  // no overlap exceeds W / k_n.
  double weight = 0;
  for (double r : relaxed.radii) weight += 4.0 / 3 * std::numbers::pi * r * r * r;
  CHECK(deepest_side < weight / 20000 / relaxed.radii[0]);
  CHECK(std::abs(centre_of_mass_height(deposit) - centre_of_mass_height(relaxed)) < 0.05);
}

TEST_CASE("convert: a sphere container has no LIGGGHTS wall and nothing is written; snippets need a data file") {
  const TemporaryDirectory dir("hardpack-interop-snippet-refusals");
  Packing ball;
  ball.dimension = 3;
  ball.box = {6, 6, 6};
  ball.boundary.periodic = {false, false, false};
  ball.boundary.container = hardpack::Container{hardpack::Container::Shape::sphere, 2, 3};
  ball.positions = {3, 3, 3, 3, 3, 4.5, 3, 3, 1.5};
  ball.radii = {0.5, 0.5, 0.5};
  hardpack::export_packing((dir / "ball.json").string(), hardpack::PackingFormat::json, ball, {});
  const auto refused = run_cli(dir, {"convert", (dir / "ball.json").string(), (dir / "ball.data").string(), "--liggghts-input",
                                     (dir / "walls.in").string()}, 60);
  CHECK(refused.status == 2);
  CHECK(refused.errors.find("--liggghts-input: LIGGGHTS's wall/gran primitives are planes and cylinders") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "ball.data"));
  CHECK_FALSE(fs::exists(dir / "walls.in"));
  // LAMMPS's region sphere serves.
  const auto lammps = run_cli(dir, {"convert", (dir / "ball.json").string(), (dir / "ball.data").string(), "--lammps-input",
                                    (dir / "walls.in").string()}, 60);
  CHECK(lammps.status == 0);
  CHECK(read_text(dir / "walls.in").find("region hardpack_container sphere 3 3 3 3 side in units box\n") != std::string::npos);
  const auto not_data = run_cli(dir, {"convert", (dir / "ball.json").string(), (dir / "ball.dump").string(), "--lammps-input",
                                      (dir / "other.in").string()}, 60);
  CHECK(not_data.status == 2);
  CHECK(not_data.errors.find("--liggghts-input, --lammps-input: do not apply to lammps-dump output") != std::string::npos);
}
