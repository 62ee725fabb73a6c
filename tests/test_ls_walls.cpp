// The LS and NVE protocols in walls and containers: a cylinder periodic along its axis jammed by LS
// to p = 1e12 and the exact finish, certified jammed with the wall as a fixed body, with no overlap
// and no particle through the wall by an independent O(N^2) check, the packing fraction of its inner
// region (4 diameters from the wall) that of the periodic packing of the same compression, and a
// lower one at the wall; a 2D box walled along y and a sphere jammed too; the
// wall pressure of an elastic gas: N kT / V when dilute, the virial pressure when dense; walled runs
// interrupted and resumed bit for bit; bad scenes refused through the CLI with exit 2, naming the key.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/wall_profiles.hpp"
#include "certify/jamming_certificate.hpp"
#include "core/interrupt.hpp"
#include "ls/ls_protocol.hpp"
#include "scene/scene.hpp"
#include "support/bit_identical.hpp"
#include "support/cli_process.hpp"
#include "support/temporary_directory.hpp"
#include "support/walled_systems.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace hardpack;

namespace {

// The smallest pair gap (walled_systems.hpp's brute force), nearest images along the periodic axes only.
template <int Dim>
double smallest_gap(const Packing& p) {
  std::vector<Vec<Dim>> x(p.size());
  Vec<Dim> box;
  unsigned periodic = 0;
  for (int a = 0; a < Dim; ++a) {
    box[a] = p.box[a];
    if (p.boundary.periodic[a]) periodic |= 1u << a;
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int a = 0; a < Dim; ++a) x[i][a] = p.position(i)[a];
  return testing::smallest_pair_gap<Dim>(x, p.radii, box, periodic);
}

// A particle's distance to the nearest wall, own arithmetic: planes of walled axes the container does
// not bound; the container (centred in the box) across its bounded axes.
double own_clearance(const Packing& p, std::size_t i) {
  const double* x = p.position(i);
  double clearance = 1e300;
  const auto& c = p.boundary.container;
  double squared = 0;
  for (int a = 0; a < p.dimension; ++a) {
    const bool bounded = c && (c->shape == Container::Shape::sphere || a != c->axis);
    if (bounded) squared += (x[a] - p.box[a] / 2) * (x[a] - p.box[a] / 2);
    else if (!p.boundary.periodic[a]) clearance = std::min({clearance, x[a], p.box[a] - x[a]});
  }
  if (c) clearance = std::min(clearance, c->radius - std::sqrt(squared));
  return clearance;
}

// The largest penetration of a wall relative to the radius (positive: through it).
double deepest_penetration(const Packing& p) {
  double deepest = -1e300;
  for (std::size_t i = 0; i < p.size(); ++i) deepest = std::max(deepest, 1 - own_clearance(p, i) / p.radii[i]);
  return deepest;
}

double mean_diameter(const Packing& p) {
  double sum = 0;
  for (double r : p.radii) sum += 2 * r;
  return sum / static_cast<double>(p.size());
}

double sphere_volume(double r) { return 4.0 / 3 * std::numbers::pi * r * r * r; }

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

LsResult run(const std::string& text) { return run_event_driven(parse_scene(json::parse(text))); }

void check_same_run(const LsResult& a, const LsResult& b) {
  CHECK(testing::bit_identical(a.packing.positions, b.packing.positions));
  CHECK(testing::bit_identical(a.packing.radii, b.packing.radii));
  CHECK(a.collisions == b.collisions);
  CHECK(a.events == b.events);
  CHECK(std::bit_cast<std::uint64_t>(a.reduced_pressure) == std::bit_cast<std::uint64_t>(b.reduced_pressure));
  REQUIRE(a.wall_pressure);
  REQUIRE(b.wall_pressure);
  CHECK(std::bit_cast<std::uint64_t>(*a.wall_pressure) == std::bit_cast<std::uint64_t>(*b.wall_pressure));
}

// The run interrupted after `windows` windows and resumed from its checkpoint's JSON text.
LsResult interrupted_and_resumed(const Scene& scene, std::uint64_t windows) {
  std::uint64_t seen = 0;
  LsControl control;
  control.progress = [&](const LsProgress&) {
    if (++seen == windows) request_interrupt();
  };
  const LsResult stopped = run_event_driven(scene, control);
  clear_interrupt();
  REQUIRE(stopped.interrupted);
  const LsCheckpoint checkpoint = checkpoint_from_json(json::parse(checkpoint_to_json(stopped.checkpoint).dump()), scene);
  LsControl resume;
  resume.resume = &checkpoint;
  return run_event_driven(scene, resume);
}

// Interrupts after the first window, the middle one and the last but one that an interrupt can
// still stop at (the next checkpoint window), and checks each resumed run against the whole run.
void check_resume(const Scene& scene) {
  std::uint64_t windows = 0;
  LsControl control;
  control.progress = [&](const LsProgress&) { ++windows; };
  const LsResult whole = run_event_driven(scene, control);
  const std::uint64_t every = ls_windows_per_checkpoint;
  for (const std::uint64_t after : {std::uint64_t{1}, windows / 2, windows > every + 1 ? windows - every - 1 : 1}) {
    if ((after + every - 1) / every * every >= windows) continue;
    CAPTURE(after);
    check_same_run(whole, interrupted_and_resumed(scene, after));
  }
  MESSAGE(windows << " windows");
}

}  // namespace

TEST_CASE("LS in a cylinder of radius 8 diameters periodic along z: certified jammed, no overlap or penetration, the bulk phi inside") {
  // N = 2000 monodisperse at growth rate 0.03 to p = 1e12, finish linear_programming (the default):
  // in a container the compression slows down past p = 100 as slow_compression's does, then the
  // programs close the last contacts. Beside it the periodic run of the same compression
  // (slow_compression; the programs after it change phi by ~1e-6). The container's radius is set in
  // initial diameters so that it is ~8 final ones (the diameters grow by (0.64 / 0.3)^(1/3) = 1.29).
  const auto start = std::chrono::steady_clock::now();
  const LsResult walled = run(R"({"dimension": 3, "seed": 1, "particles": {"count": 2000},
    "container": {"type": "cylinder", "axis": "z", "radius": 10.3},
    "protocol": {"type": "ls", "growth_rate": 0.03, "stop": {"reduced_pressure": 1e12}}})");
  const double walled_seconds = seconds_since(start);
  const LsResult periodic = run(R"({"dimension": 3, "seed": 1, "particles": {"count": 2000},
    "protocol": {"type": "ls", "growth_rate": 0.03, "stop": {"reduced_pressure": 1e12}, "finish": "slow_compression"}})");
  const Packing& p = walled.packing;
  REQUIRE(p.boundary.container);
  const double d = mean_diameter(p);
  const double radius_in_diameters = p.boundary.container->radius / d;
  const double margin = 4 * d;
  double inner_volume = 0, wall_volume = 0;
  std::size_t inner_particles = 0, wall_particles = 0;
  // The inner region by wall_profiles.hpp's rule, its membership checked against this test's own clearance.
  const std::vector<std::uint8_t> inside = inner_region(p, margin);
  std::size_t disagreements = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double clearance = own_clearance(p, i);
    disagreements += (clearance >= margin) != (inside[i] != 0);
    if (inside[i]) {
      inner_volume += sphere_volume(p.radii[i]);
      ++inner_particles;
    } else if (clearance < d) {
      wall_volume += sphere_volume(p.radii[i]);
      ++wall_particles;
    }
  }
  const double R = p.boundary.container->radius, L = p.box[2];
  const double phi_inner = inner_volume / (std::numbers::pi * std::pow(R - margin, 2) * L);
  const double phi_wall = wall_volume / (std::numbers::pi * (R * R - std::pow(R - d, 2)) * L);
  CHECK(disagreements == 0);
  CHECK(inner_region_volume(p, margin) == doctest::Approx(std::numbers::pi * std::pow(R - margin, 2) * L));
  MESSAGE("cylinder R = " << radius_in_diameters << " d, L = " << L / d << " d: phi " << walled.packing_fraction << " (container), inner "
          << phi_inner << " (" << inner_particles << " particles), within 1 d of the wall " << phi_wall << " ("
          << wall_particles << "); periodic phi " << periodic.packing_fraction << "; p " << walled.reduced_pressure
          << ", wall p " << *walled.wall_pressure << "; " << walled.collisions << " collisions, " << walled_seconds
          << " s walled, " << seconds_since(start) << " s both");
  CHECK(walled.stop_reason == "reduced_pressure");
  CHECK(walled.finish == "linear_programming");
  CHECK(walled.finish_converged);
  // Certified with the wall as a fixed body: balanced and rigid, with at least the isostatic count
  // less one (the free rigid motions, translation along z and rotation about it, removed); a few
  // more contacts may close carrying no force (a program's optimum is a vertex; measured: 2 more).
  JammingCertificateOptions certificate;
  certificate.contact_tolerance = sequential_lp_contact_tolerance;
  const JammingCertificate c = certify_jamming(p, certificate);
  const std::size_t contacts = c.network.backbone_contacts + c.network.backbone_wall_contacts;
  MESSAGE("finish: " << walled.finish_programs << " programs, " << walled.finish_seconds << " s, growth " << walled.finish_growth
          << "; certificate " << c.verdict_text << " (" << c.collective_method << "), " << c.network.backbone_contacts
          << " pairs + " << c.network.backbone_wall_contacts << " wall contacts, isostatic " << c.network.isostatic_contacts
          << ", " << c.network.rattlers << " rattlers");
  CHECK(c.verdict == JammingVerdict::jammed);
  CHECK(c.network.isostatic_contacts == 3 * c.network.backbone_particles - 2 + 1);
  CHECK(contacts + 1 >= c.network.isostatic_contacts);
  CHECK(contacts <= c.network.isostatic_contacts + 5);
  CHECK(radius_in_diameters == doctest::Approx(8).epsilon(0.02));
  CHECK(smallest_gap<3>(p) >= -1e-10);
  CHECK(deepest_penetration(p) <= 1e-9);
  CHECK(std::abs(phi_inner - periodic.packing_fraction) < 0.015);
  CHECK(phi_wall < phi_inner - 0.03);
  REQUIRE(walled.wall_pressure);
  CHECK(*walled.wall_pressure > 1e8);  // the walls carry the jammed packing's load
}

TEST_CASE("a 2D box walled along y and a sphere container jam without a particle through a wall") {
  SUBCASE("2D bidisperse, walls at y = 0 and L, periodic along x") {
    const LsResult r = run(R"({"dimension": 2, "seed": 2, "box": {"periodic": [true, false], "aspect": [1, 1]},
      "particles": {"count": 400, "distribution": {"type": "bidisperse"}},
      "protocol": {"type": "ls", "growth_rate": 0.03, "stop": {"reduced_pressure": 1e10}}})");
    MESSAGE("2D slab: phi " << r.packing_fraction << ", p " << r.reduced_pressure << ", wall p " << *r.wall_pressure);
    CHECK(r.stop_reason == "reduced_pressure");
    CHECK(smallest_gap<2>(r.packing) >= -1e-10);
    CHECK(deepest_penetration(r.packing) <= 1e-9);
    CHECK(r.packing_fraction > 0.78);  // jammed bidisperse disks, lowered by the walls
    CHECK(r.packing_fraction < 0.86);
  }
  SUBCASE("3D monodisperse in a sphere") {
    const LsResult r = run(R"({"dimension": 3, "seed": 3, "particles": {"count": 400},
      "container": {"type": "sphere", "radius": 6.9},
      "protocol": {"type": "ls", "growth_rate": 0.03, "stop": {"reduced_pressure": 1e10}}})");
    MESSAGE("sphere: phi " << r.packing_fraction << ", p " << r.reduced_pressure << ", wall p " << *r.wall_pressure);
    CHECK(r.stop_reason == "reduced_pressure");
    CHECK(smallest_gap<3>(r.packing) >= -1e-10);
    CHECK(deepest_penetration(r.packing) <= 1e-9);
    CHECK(r.packing_fraction > 0.55);
    CHECK(r.packing_fraction < 0.65);
  }
}

TEST_CASE("the wall pressure of an elastic gas: N kT / V when dilute, the virial pressure when dense") {
  SUBCASE("dilute: 2D, 400 disks at phi 0.002 in a box walled along x and y") {
    // Expected P V / (N kT) = 1 + 2 phi (second virial) + O(d / L): 1.004 and 0.003.
    const LsResult r = run(R"({"dimension": 2, "seed": 5, "particles": {"count": 400}, "box": {"periodic": false},
      "protocol": {"type": "nve", "packing_fraction": 0.002, "equilibration_time": 100, "time": 6000},
      "engine": {"shell": 2}})");
    MESSAGE("dilute: wall p " << *r.wall_pressure << ", virial p " << r.reduced_pressure << ", kT " << r.kinetic_temperature);
    CHECK(*r.wall_pressure == doctest::Approx(1).epsilon(0.03));
  }
  SUBCASE("dense: 3D, 500 spheres at phi 0.3 in a box walled along every axis") {
    const LsResult r = run(R"({"dimension": 3, "seed": 6, "particles": {"count": 500}, "box": {"periodic": false},
      "protocol": {"type": "nve", "packing_fraction": 0.3, "equilibration_time": 20, "time": 300}})");
    MESSAGE("dense: wall p " << *r.wall_pressure << ", virial p " << r.reduced_pressure);
    CHECK(r.reduced_pressure > 3);  // well away from the ideal gas
    CHECK(*r.wall_pressure == doctest::Approx(r.reduced_pressure).epsilon(0.03));
  }
}

TEST_CASE("walled runs interrupted and resumed from their checkpoints give the uninterrupted result bit for bit") {
  SUBCASE("LS in a cylinder closed at both ends, N = 120") {
    const Scene scene = parse_scene(json::parse(R"({"dimension": 3, "seed": 7, "particles": {"count": 120},
      "container": {"type": "cylinder", "axis": "x", "radius": 3}, "box": {"periodic": false},
      "protocol": {"type": "ls", "growth_rate": 0.1, "stop": {"reduced_pressure": 1e8}}})"));
    check_resume(scene);
  }
  SUBCASE("NVE in a 2D box walled along y, N = 150") {
    const Scene scene = parse_scene(json::parse(R"({"dimension": 2, "seed": 8, "particles": {"count": 150},
      "box": {"periodic": [true, false]},
      "protocol": {"type": "nve", "packing_fraction": 0.4, "equilibration_time": 10, "time": 40}})"));
    check_resume(scene);
  }
}

TEST_CASE("bad walled scenes: exit 2 through the CLI, naming the key") {
  const testing::TemporaryDirectory dir("hardpack-ls-walls-test");
  const auto refused = [&](const json& scene, const std::string& key, const std::vector<std::string>& extra = {}) {
    const fs::path file = dir / "scene.json";
    std::ofstream(file) << scene.dump();
    std::vector<std::string> args{"generate", file.string(), "-o", (dir / "out.json").string(), "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const testing::CliOutcome outcome = testing::run_cli(dir, args, 60);
    INFO(outcome.errors);
    CHECK(outcome.status == 2);
    CHECK(outcome.errors.find(key) != std::string::npos);
    CHECK(!fs::exists(dir / "out.json"));
  };
  const json cylinder = json::parse(R"({"dimension": 3, "seed": 1, "particles": {"count": 100},
    "container": {"type": "cylinder", "axis": "z", "radius": 3}, "protocol": {"type": "ls"}})");
  SUBCASE("a container smaller than a particle") {
    json scene = cylinder;
    scene["container"]["radius"] = 0.4;
    refused(scene, "container.radius");
  }
  SUBCASE("an initial packing fraction random points cannot start from in the container") {
    json scene = cylinder;
    scene["protocol"]["initial_packing_fraction"] = 0.45;
    refused(scene, "protocol.initial_packing_fraction");
    json sphere = json::parse(R"({"dimension": 3, "particles": {"count": 100}, "container": {"type": "sphere", "radius": 2.5},
      "protocol": {"type": "ls"}})");
    refused(sphere, "container.radius");  // 100 spheres in a radius 2.5 ball: phi 0.8
  }
  SUBCASE("a checkpoint with a particle outside the container") {
    const Scene scene = parse_scene(cylinder);
    int windows = 0;
    LsControl control;
    control.progress = [&](const LsProgress&) {
      if (++windows == 8) request_interrupt();
    };
    const LsResult stopped = run_event_driven(scene, control);
    clear_interrupt();
    REQUIRE(stopped.interrupted);
    json checkpoint = {{"format", "hardpack-checkpoint"}, {"version", 1}, {"scene", scene_to_json(scene)},
                       {"state", checkpoint_to_json(stopped.checkpoint)}};
    checkpoint["state"]["positions"][0] = 0.1;  // x of particle 0: outside the radius-3 cylinder centred at 3
    const fs::path file = dir / "outside.checkpoint.json";
    std::ofstream(file) << checkpoint.dump();
    const testing::CliOutcome outcome =
        testing::run_cli(dir, {"generate", "--resume", file.string(), "-o", (dir / "out.json").string(), "--quiet"}, 60);
    INFO(outcome.errors);
    CHECK(outcome.status == 2);
    CHECK(outcome.errors.find("state.positions[0]") != std::string::npos);
  }
}
