// Settling under gravity (jamming/gravity_settling.hpp) against statics worked by hand: three equal
// disks in a box of width 1 + sqrt(2), two on the floor and one above, must end with the lower two
// against the side walls (centres sqrt(2) apart, the widest the box allows, which lowers the upper
// one most) and the upper one centred at height 1/2 + 1/sqrt(2), resting on both at 45 degrees. In
// units of one weight: each upper contact carries 1/sqrt(2) (2 f cos 45 = 1), each side wall 1/2
// (f sin 45), the floor 3/2 under each lower disk (1 + f cos 45). The potential energy falls by
// exactly the heights lost. Both mass rules (equal, and proportional to the volume: the same for equal
// disks). Without the lateral cost the falling disk slid with the solver's vertex onto one lower disk
// and stopped there, stacked: this case tests that cost too.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "jamming/gravity_settling.hpp"

using namespace hardpack;

namespace {

Packing three_disks_start() {
  Packing p;
  p.dimension = 2;
  p.box = {1 + std::numbers::sqrt2, 6};
  p.boundary.periodic = {false, false, true};
  p.radii = {0.5, 0.5, 0.5};
  // Off the walls and the floor, the upper disk off-centre: everything has to move.
  p.positions = {0.7, 0.9, p.box[0] - 0.8, 1.6, p.box[0] / 2 + 0.15, 3.2};
  return p;
}

// The contact force of row (i, j) or (i, wall), 0 when the program had no such row.
double force_of(const GravitySettling& s, std::uint32_t i, std::uint32_t j, int wall) {
  for (std::size_t c = 0; c < s.contacts.size(); ++c) {
    const BackbonePair& row = s.contacts[c];
    if (wall >= 0 ? row.is_wall() && row.i == i && row.wall == wall
                  : !row.is_wall() && ((row.i == i && row.j == j) || (row.i == j && row.j == i)))
      return s.forces[c];
  }
  return 0;
}

}  // namespace

TEST_CASE("a disk resting on two disks between side walls: the hand-worked stable state and its forces") {
  for (const SettlingMasses masses : {SettlingMasses::proportional_to_volume, SettlingMasses::equal}) {
    const Packing start = three_disks_start();
    GravitySettlingOptions options;
    options.masses = masses;
    const GravitySettling s = settle_under_gravity(start, options);
    const Packing& p = s.packing;
    const double width = p.box[0], h = 1 / std::numbers::sqrt2;
    MESSAGE(s.programs << " programs, energy decrease " << s.energy_decrease);
    REQUIRE(s.converged);
    CHECK(p.positions[0] == doctest::Approx(0.5).epsilon(1e-9));
    CHECK(p.positions[1] == doctest::Approx(0.5).epsilon(1e-9));
    CHECK(p.positions[2] == doctest::Approx(width - 0.5).epsilon(1e-9));
    CHECK(p.positions[3] == doctest::Approx(0.5).epsilon(1e-9));
    CHECK(p.positions[4] == doctest::Approx(width / 2).epsilon(1e-9));
    CHECK(p.positions[5] == doctest::Approx(0.5 + h).epsilon(1e-9));
    // Heights lost, in weights times mean diameters (each disk one weight).
    const double lost = (0.9 - 0.5) + (1.6 - 0.5) + (3.2 - 0.5 - h);
    CHECK(s.energy_decrease == doctest::Approx(lost).epsilon(1e-9));
    CHECK(force_of(s, 0, 2, -1) == doctest::Approx(h).epsilon(1e-8));
    CHECK(force_of(s, 1, 2, -1) == doctest::Approx(h).epsilon(1e-8));
    CHECK(force_of(s, 0, 0, 2) == doctest::Approx(1.5).epsilon(1e-8));  // y_low, the floor
    CHECK(force_of(s, 1, 0, 2) == doctest::Approx(1.5).epsilon(1e-8));
    // Across gravity the lateral cost may take up to gravity_settling_lateral_cost of the balance.
    CHECK(std::abs(force_of(s, 0, 0, 0) - 0.5) <= 2 * gravity_settling_lateral_cost);  // x_low
    CHECK(std::abs(force_of(s, 1, 0, 1) - 0.5) <= 2 * gravity_settling_lateral_cost);  // x_high
    CHECK(force_of(s, 0, 1, -1) == doctest::Approx(0).scale(1));        // the lower disks sqrt(2) apart do not touch
    for (const double f : s.forces) CHECK(f >= -1e-12);
  }
}

TEST_CASE("an overlapping start has no overlap-free step: not converged, not moved") {
  Packing p = three_disks_start();
  p.positions[3] = 1.3;  // the lower disks 0.998 apart: overlapping
  const GravitySettling s = settle_under_gravity(p);
  CHECK_FALSE(s.converged);
  CHECK(s.packing.positions == p.positions);
  CHECK(s.energy_decrease == 0);
}

TEST_CASE("bad settling options and a packing without a floor are refused") {
  GravitySettlingOptions options;
  options.max_programs = 0;
  CHECK_THROWS_AS(settle_under_gravity(three_disks_start(), options), std::invalid_argument);
  Packing periodic = three_disks_start();
  periodic.boundary.periodic = {false, true, true};
  CHECK_THROWS_AS(settle_under_gravity(periodic), std::invalid_argument);
}
