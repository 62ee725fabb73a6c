// Soft spheres against walls and under gravity (soft/soft_system.hpp): a sphere resting on the floor
// at the overlap where the wall's push equals its weight (solved by hand), the floor carrying the
// weight of a pile of disks (momentum balance), and jamming onsets in a walled box and in a spherical
// container: no centre past a wall by more than its overlap, the walls' pushes summing to zero, and the
// virial pressure (with the wall term) equal to the wall pressure (the virial theorem of a static
// packing, derived in docs/soft.md).
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "soft/jamming_onset.hpp"
#include "soft/soft_minimisation.hpp"
#include "soft/soft_system.hpp"
#include "support/lattices.hpp"

using namespace hardpack;
using namespace hardpack::soft;

namespace {

// Sum over every particle's wall contacts of the wall's push, (epsilon / r) (1 - h / r)^(alpha - 1)
// along the inward normal, from the boundary's geometry alone.
std::array<double, 3> total_wall_force(const Packing& packing, const SoftPotential& potential) {
  std::array<double, 3> total{};
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const double r = packing.radii[i];
    for (const WallContact& contact : packing.boundary.wall_contacts(packing.box, packing.position(i), r, 0)) {
      const double push = potential.epsilon / r * std::pow(-contact.relative_gap, potential.alpha - 1);
      for (int a = 0; a < packing.dimension; ++a) total[a] += push * contact.normal[a];
    }
  }
  return total;
}

// The deepest centre-to-wall penetration relative to the radius, 1 - clearance / r, over the particles.
double deepest_wall_overlap(const Packing& packing) {
  double deepest = -1;
  for (std::size_t i = 0; i < packing.size(); ++i)
    deepest = std::max(deepest, 1 - packing.boundary.clearance(packing.box, packing.position(i)) / packing.radii[i]);
  return deepest;
}

// N times the minimisation's force tolerance, 1e-14 epsilon / <sigma>: a bound on |sum_i F_i|.
double net_force_bound(const Packing& packing) {
  return static_cast<double>(packing.size()) * SoftMinimisationOptions{}.force_tolerance / packing.mean_diameter();
}

}  // namespace

TEST_CASE("a sphere on the floor rests where the wall's push equals its weight") {
  for (const double alpha : {2.0, 2.5}) {
    const double r = 0.5, g = 1e-2, epsilon = 1.5;
    // m g = (epsilon / r) u^(alpha - 1), m = 1: u = (g r / epsilon)^(1 / (alpha - 1)), h = r (1 - u).
    const double u = std::pow(g * r / epsilon, 1 / (alpha - 1));
    Packing packing;
    packing.dimension = 3;
    packing.box = {3, 3, 3};
    packing.boundary.periodic = {true, true, false};
    packing.radii = {r};
    packing.positions = {1.2, 0.7, r * (1 - 2 * u)};  // deeper than at rest: the start's stiffness bounds the rest's
    SoftMinimisationOptions options;
    options.gravity = g;
    const SoftMinimisation result = minimise_soft(packing, {epsilon, alpha}, options);
    REQUIRE(result.converged());
    CHECK(packing.positions[2] == doctest::Approx(r * (1 - u)).epsilon(1e-12));
    CHECK(packing.positions[0] == 1.2);  // no force across the floor's normal
    CHECK(result.wall_forces[4] == doctest::Approx(g).epsilon(1e-12));  // z_low carries the weight
    CHECK(result.wall_pressures[4] == doctest::Approx(g / 9).epsilon(1e-12));
    CHECK(result.gravitational_energy_per_particle == doctest::Approx(g * r * (1 - u)).epsilon(1e-12));
    CHECK(result.energy_per_particle == doctest::Approx(epsilon / alpha * std::pow(u, alpha)).epsilon(1e-9));
    CHECK(result.wall_contacts == 1);
  }
}

TEST_CASE("the floor of a walled 2D box carries the weight of a pile of disks") {
  Packing packing = testing::random_packing(2, 40, 6.0, 0.5, 0.5, 3);
  for (std::size_t i = 20; i < packing.size(); ++i) packing.radii[i] = 0.7;
  packing.box = {6, 30};
  for (std::size_t i = 0; i < packing.size(); ++i) packing.positions[2 * i + 1] *= 5;  // in [0, 30)
  packing.boundary.periodic = {false, false, true};
  const double g = 1e-2;
  SoftMinimisationOptions options;
  options.gravity = g;
  const SoftMinimisation result = minimise_soft(packing, {1.0, 2.0}, options);
  MESSAGE("pile of 40 disks: " << result.iterations << " FIRE iterations, " << result.wall_contacts << " wall contacts, floor "
                               << result.wall_forces[2] << ", sides " << result.wall_forces[0] << " " << result.wall_forces[1]);
  REQUIRE(result.converged());
  const double weight = g * static_cast<double>(packing.size());
  CHECK(std::abs(result.wall_forces[2] - weight) < 1e-10 * weight);
  CHECK(result.wall_forces[3] == 0);  // nothing reaches the ceiling
  CHECK(std::abs(result.wall_forces[0] - result.wall_forces[1]) < 1e-10 * weight);
  const std::array<double, 3> walls = total_wall_force(packing, {1.0, 2.0});
  CHECK(std::abs(walls[1] - weight) < 1e-10 * weight);
  CHECK(std::abs(walls[0]) < 1e-10 * weight);
}

TEST_CASE("jamming onsets inside walls: centres within the walls, wall forces balanced, P equal to the wall pressure") {
  SUBCASE("2D box walled along both axes, bidisperse") {
    Packing start = testing::random_packing(2, 64, 10.0, 0.5, 0.5, 11);
    for (std::size_t i = 32; i < start.size(); ++i) start.radii[i] = 0.7;
    start.boundary.periodic = {false, false, true};
    set_packing_fraction(start, 0.86);
    const JammingOnset onset = find_jamming_onset(start, {1.0, 2.0});
    const Packing& p = onset.packing;
    CHECK(p.box == start.box);  // compressed by the radii alone
    CHECK(p.boundary == start.boundary);
    CHECK(onset.energy_per_particle > 1e-16);
    const double deepest = deepest_wall_overlap(p);
    MESSAGE("2D walled N = 64: phi_J in [" << onset.unjammed_packing_fraction << ", " << onset.jammed_packing_fraction
                                            << "], deepest wall overlap " << deepest << ", P " << onset.pressure << ", walls "
                                            << onset.wall_pressures[0] << " " << onset.wall_pressures[2] << ", "
                                            << onset.seconds << " s");
    CHECK(deepest > 0);        // it presses on a wall
    CHECK(deepest < 1e-6);     // by an onset overlap, ~1e-8
    // Pair forces cancel, so the walls' pushes sum to the net forces, each below the tolerance.
    const std::array<double, 3> walls = total_wall_force(p, {1.0, 2.0});
    const double residual = net_force_bound(p);
    CHECK(std::abs(walls[0]) < residual);
    CHECK(std::abs(walls[1]) < residual);
    // The opposite walls push alike; P d V = sum_a L_a F_a (docs/soft.md): P is the mean wall pressure.
    CHECK(onset.wall_pressures[0] == doctest::Approx(onset.wall_pressures[1]).epsilon(1e-8));
    CHECK(onset.pressure == doctest::Approx((onset.wall_pressures[0] + onset.wall_pressures[2]) / 2).epsilon(1e-8));
  }
  SUBCASE("3D spherical container") {
    Packing start = testing::random_packing(3, 80, 8.0, 0.5, 0.5, 5);
    start.boundary.periodic = {false, false, false};
    start.boundary.container = Container{Container::Shape::sphere, 2, 4.0};
    // A centre outside the sphere is pulled halfway to its centre until inside.
    for (std::size_t i = 0; i < start.size(); ++i)
      while (!(start.boundary.clearance(start.box, start.position(i)) > 0))
        for (int a = 0; a < 3; ++a) start.positions[3 * i + a] = 4 + 0.5 * (start.positions[3 * i + a] - 4);
    set_packing_fraction(start, 0.66);
    const JammingOnset onset = find_jamming_onset(start, {1.0, 2.0});
    const Packing& p = onset.packing;
    const double deepest = deepest_wall_overlap(p);
    MESSAGE("3D sphere N = 80: phi_J in [" << onset.unjammed_packing_fraction << ", " << onset.jammed_packing_fraction
                                           << "], deepest wall overlap " << deepest << ", P " << onset.pressure
                                           << ", container " << onset.wall_pressures[container_wall] << ", " << onset.seconds
                                           << " s");
    CHECK(deepest > 0);
    CHECK(deepest < 1e-6);
    const std::array<double, 3> walls = total_wall_force(p, {1.0, 2.0});
    for (int a = 0; a < 3; ++a) CHECK(std::abs(walls[a]) < net_force_bound(p));
    // In a sphere P d V = R F_wall = d V p_wall: the virial pressure is the container's pressure.
    CHECK(onset.pressure == doctest::Approx(onset.wall_pressures[container_wall]).epsilon(1e-8));
  }
}

TEST_CASE("bad boundaries for soft spheres are refused, naming what is wrong") {
  Packing packing = testing::random_packing(2, 4, 5.0, 0.5, 0.5, 1);
  CHECK_THROWS_WITH_AS(SoftSystem(packing, {}, 0.1, 1e-3), doctest::Contains("gravity acts along -y, which must be walled"),
                       std::invalid_argument);
  packing.boundary.periodic = {false, false, true};
  packing.boundary.container = Container{Container::Shape::sphere, 2, 2.5};
  packing.positions[0] = packing.positions[1] = 0.1;  // outside the disk of radius 2.5 about (2.5, 2.5)
  CHECK_THROWS_WITH_AS(SoftSystem(packing, {}, 0.1), doctest::Contains("particle 0's centre is not inside"), std::invalid_argument);
  JammingOnsetOptions onset;
  onset.minimisation.gravity = 1e-3;
  CHECK_THROWS_WITH_AS(find_jamming_onset(packing, {}, onset), doctest::Contains("not defined under gravity"), std::invalid_argument);
}
