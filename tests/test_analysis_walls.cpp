// Walls in the analyses, against exact cases: a simple cubic crystal walled along z (its contacts,
// wall contacts with their normals, isostatic count, exact height profile, inner region), a column
// of spheres in a tube at known positions (wall contacts, radial and height profiles through the
// periodic images), no pair met through a wall, slab volumes of balls, and the bond order of an fcc
// crystal's inner region.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "analysis/bond_order.hpp"
#include "analysis/contact_network.hpp"
#include "analysis/pair_search.hpp"
#include "analysis/wall_profiles.hpp"

using hardpack::Packing;

namespace {

// n^3 spheres of radius 1/2 at (i + 1/2, j + 1/2, k + 1/2) in the cube of side n: every neighbour
// touching, the bottom and top layers touching z = 0 and z = n.
Packing simple_cubic(int n, bool walled_z) {
  Packing p;
  p.dimension = 3;
  p.box = {double(n), double(n), double(n)};
  p.boundary.periodic = {true, true, !walled_z};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        p.positions.insert(p.positions.end(), {i + 0.5, j + 0.5, k + 0.5});
        p.radii.push_back(0.5);
      }
  return p;
}

// pi (r^2 t - t^3 / 3) from t1 to t2: the slab of a sphere of radius r between heights t1 and t2 from its centre.
double cap(double r, double t1, double t2) {
  const auto f = [r](double t) { return std::numbers::pi * (r * r * t - t * t * t / 3); };
  return f(t2) - f(t1);
}

// The columns of spheres in a tube along z of radius 3/2, periodic along z, length 3: in each of
// three layers (z = shift + 0, 1, 2) one sphere on the axis and four at distance 1 from it (at 0,
// 90, 180, 270 degrees), all of radius 1/2: the four touch the tube and the axial one.
Packing tube_column(double shift) {
  Packing p;
  p.dimension = 3;
  p.box = {3, 3, 3};
  p.boundary.periodic = {false, false, true};
  p.boundary.container = hardpack::Container{hardpack::Container::Shape::cylinder, 2, 1.5};
  for (int layer = 0; layer < 3; ++layer) {
    const double z = shift + layer;
    p.positions.insert(p.positions.end(), {1.5, 1.5, z});
    for (const auto& [dx, dy] : {std::pair{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}, {0.0, -1.0}})
      p.positions.insert(p.positions.end(), {1.5 + dx, 1.5 + dy, z});
    for (int k = 0; k < 5; ++k) p.radii.push_back(0.5);
  }
  return p;
}

}  // namespace

TEST_CASE("simple cubic crystal walled along z: contacts, wall contacts, isostatic count") {
  const int n = 4;
  const Packing periodic = simple_cubic(n, false);
  const auto all = hardpack::compute_contact_network(periodic, {1e-9});
  CHECK(all.contacts.size() == 3 * n * n * n);
  CHECK(all.wall_contacts.empty());
  CHECK(all.isostatic_contacts == 3 * (n * n * n - 1) + 1);

  const Packing slab = simple_cubic(n, true);
  const auto network = hardpack::compute_contact_network(slab, {1e-9});
  // The n^2 bonds between the top and bottom layers went through the periodic image along z.
  CHECK(network.contacts.size() == 3 * n * n * n - n * n);
  REQUIRE(network.wall_contacts.size() == 2 * n * n);
  for (const auto& c : network.wall_contacts) {
    const double z = slab.position(c.particle)[2];
    CHECK(c.wall == (z < 1 ? 4 : 5));
    CHECK(std::abs(c.gap) < 1e-15);
  }
  // The walls fix translations along z: free are x and y only.
  CHECK(network.isostatic_contacts == 3 * n * n * n - 2 + 1);
  CHECK(network.rattlers == 0);
  CHECK(network.backbone_wall_contacts == 2 * n * n);
  // A wall contact's normal points into the packing.
  const auto floor = slab.boundary.wall_contacts(slab.box, slab.position(0), 0.5, 1e-9);
  REQUIRE(floor.size() == 1);
  CHECK(floor[0].normal == std::array<double, 3>{0, 0, 1});
}

TEST_CASE("simple cubic crystal walled along z: the exact height profile and the inner region") {
  const int n = 4;
  const Packing slab = simple_cubic(n, true);
  const auto network = hardpack::compute_contact_network(slab, {1e-9});
  const hardpack::Profile profile = hardpack::height_profile(slab, network, 2, 0.25);
  REQUIRE(profile.lower.size() == 16);
  // Each layer's spheres fill the quarter-slabs of their layer with caps of heights 1/4 and the
  // zones between 1/4 and 1/2 from their centre, over n^2 / 4 of volume.
  const double outer = n * n * cap(0.5, -0.5, -0.25) / (n * n * 0.25);
  const double inner = n * n * cap(0.5, -0.25, 0.0) / (n * n * 0.25);
  CHECK(outer == doctest::Approx(5 * std::numbers::pi / 48).epsilon(1e-14));
  CHECK(inner == doctest::Approx(11 * std::numbers::pi / 48).epsilon(1e-14));
  for (std::size_t k = 0; k < 16; ++k) {
    CAPTURE(k);
    const bool at_layer_edge = k % 4 == 0 || k % 4 == 3;
    CHECK(profile.packing_fraction[k] == doctest::Approx(at_layer_edge ? outer : inner).epsilon(1e-13));
    // Centres at k + 1/2 fall in the bins [k + 1/2, k + 3/4).
    CHECK(profile.particles[k] == (k % 4 == 2 ? n * n : 0u));
  }
  // The bottom and top layers: 4 neighbours in the plane, 1 across, 1 wall each.
  CHECK(profile.mean_coordination[2] == 5);
  CHECK(profile.wall_contacts[2] == 1);
  CHECK(profile.mean_coordination[6] == 6);
  CHECK(profile.wall_contacts[6] == 0);
  CHECK(profile.mean_coordination[14] == 5);

  // At least one diameter from the floor and the ceiling: the two middle layers, phi = pi / 6 exactly.
  const hardpack::InnerRegion region = hardpack::measure_inner_region(slab, network, 1.0);
  CHECK(region.particles == 2 * n * n);
  CHECK(region.volume == n * n * (n - 2));
  CHECK(region.packing_fraction == doctest::Approx(std::numbers::pi / 6).epsilon(1e-14));
  CHECK(region.mean_coordination == 6);
}

TEST_CASE("a column in a tube: wall contacts and normals, the isostatic count, radial and periodic height profiles") {
  for (const double shift : {0.5, 0.25}) {
    CAPTURE(shift);
    const Packing tube = tube_column(shift);
    const auto network = hardpack::compute_contact_network(tube, {1e-9});
    // In each layer 4 spokes; between consecutive layers (and from the last to the first through the
    // periodic image) 5 vertical contacts.
    CHECK(network.contacts.size() == 3 * 4 + 3 * 5);
    CHECK(network.wall_contacts.size() == 12);
    for (const auto& c : network.wall_contacts) {
      CHECK(c.wall == hardpack::container_wall);
      const double* x = tube.position(c.particle);
      const auto walls = tube.boundary.wall_contacts(tube.box, x, 0.5, 1e-9);
      REQUIRE(walls.size() == 1);
      CHECK(walls[0].normal[0] == doctest::Approx(-(x[0] - 1.5)).epsilon(1e-15));
      CHECK(walls[0].normal[1] == doctest::Approx(-(x[1] - 1.5)).epsilon(1e-15));
    }
    // Free: the translation along the tube and the rotation about it.
    CHECK(network.isostatic_contacts == 3 * 15 - 2 + 1);

    const hardpack::Profile radial = hardpack::radial_profile(tube, network, 0.5);
    REQUIRE(radial.lower.size() == 3);
    const double ball = 4.0 / 3 * std::numbers::pi * 0.125;
    CHECK(radial.packing_fraction[0] == doctest::Approx(3 * ball / (std::numbers::pi * 0.25 * 3)).epsilon(1e-14));
    CHECK(radial.packing_fraction[1] == 0);
    CHECK(radial.packing_fraction[2] == doctest::Approx(12 * ball / (std::numbers::pi * (2.25 - 1) * 3)).epsilon(1e-14));
    CHECK(radial.mean_coordination[0] == 6);  // 4 spokes, 2 vertical
    CHECK(radial.mean_coordination[2] == 3);  // 1 spoke, 2 vertical
    CHECK(radial.wall_contacts[2] == 1);

    // Along the tube, bins of 1/2 over pi R^2 / 2: halves of five spheres per bin, cut where the
    // shift puts them, the sphere at the bottom wrapping round to the top.
    const hardpack::Profile height = hardpack::height_profile(tube, network, 2, 0.5);
    REQUIRE(height.lower.size() == 6);
    const double slab = std::numbers::pi * 2.25 * 0.5;
    double total = 0;
    for (std::size_t k = 0; k < 6; ++k) {
      CAPTURE(k);
      const double a = 0.5 * k;
      double expected = 0;
      for (int layer = -1; layer <= 3; ++layer) {  // the images below and above included
        const double c = shift + layer;
        expected += 5 * cap(0.5, std::clamp(a - c, -0.5, 0.5), std::clamp(a + 0.5 - c, -0.5, 0.5));
      }
      CHECK(height.packing_fraction[k] == doctest::Approx(expected / slab).epsilon(1e-13));
      total += height.packing_fraction[k] * slab;
    }
    // The profile holds every particle's volume exactly once.
    CHECK(total == doctest::Approx(15 * ball).epsilon(1e-13));
  }
}

TEST_CASE("no pair is met through a wall, and a short walled axis is never searched through images") {
  Packing p;
  p.dimension = 3;
  p.box = {5, 5, 1.2};
  p.positions = {1, 1, 0.3, 1, 1, 0.9};
  p.radii = {0.3, 0.3};
  std::size_t periodic_pairs = 0, walled_pairs = 0;
  // Periodic along z: the pair at |dz| = 0.6 and its image at 0.6 the other way, 1.2 = the box.
  hardpack::for_each_pair_within(p, 1.0, [&](std::uint32_t, std::uint32_t, const double*) { ++periodic_pairs; });
  p.boundary.periodic[2] = false;
  std::vector<double> separations;
  hardpack::for_each_pair_within(p, 1.0, [&](std::uint32_t i, std::uint32_t j, const double* s) {
    ++walled_pairs;
    CHECK(i != j);
    separations.push_back(s[2]);
  });
  CHECK(periodic_pairs == 2);
  CHECK(walled_pairs == 1);
  CHECK(separations == std::vector<double>{0.9 - 0.3});
}

TEST_CASE("ball slab volumes: whole balls, halves, caps") {
  CHECK(hardpack::ball_slab_volume(3, 2, 5, -10, 10) == doctest::Approx(32 * std::numbers::pi / 3).epsilon(1e-15));
  CHECK(hardpack::ball_slab_volume(2, 2, 5, -10, 10) == doctest::Approx(4 * std::numbers::pi).epsilon(1e-15));
  CHECK(hardpack::ball_slab_volume(2, 2, 5, 5, 10) == doctest::Approx(2 * std::numbers::pi).epsilon(1e-15));
  // A cap of height h: pi h^2 (3 r - h) / 3.
  CHECK(hardpack::ball_slab_volume(3, 2, 5, 6.5, 9) == doctest::Approx(std::numbers::pi * 0.25 * 5.5 / 3).epsilon(1e-14));
  CHECK(hardpack::ball_slab_volume(3, 2, 5, 7, 9) == 0);
}

TEST_CASE("fcc crystal walled along z: on its inner region every particle is fcc-like; on all of it not") {
  // 4 x 4 x 4 conventional cells of side sqrt(2) (touching spheres of radius 1/2), walled along z with
  // the walls at half a spacing beyond the outer layers.
  const double a = std::sqrt(2.0);
  Packing p;
  p.dimension = 3;
  p.box = {4 * a, 4 * a, 4 * a};
  p.boundary.periodic = {true, true, false};
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
        for (const auto& b : basis) {
          p.positions.insert(p.positions.end(), {(i + b[0] + 0.25) * a, (j + b[1] + 0.25) * a, (k + b[2] + 0.25) * a});
          p.radii.push_back(0.5);
        }
  const auto list = hardpack::nearest_neighbours(p, 12);
  const auto whole = hardpack::compute_bond_order(p, list);
  hardpack::BondOrderOptions options;
  options.region = hardpack::inner_region(p, 1.5);
  const std::size_t inside = std::count(options.region.begin(), options.region.end(), 1);
  CHECK(inside > 0);
  CHECK(inside < p.size());
  const auto inner = hardpack::compute_bond_order(p, list, options);
  CHECK(inner.fcc_fraction == 1);
  CHECK(whole.fcc_fraction < 1);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (options.region[i]) CHECK(inner.local_q(6)[i] == doctest::Approx(0.57452425971).epsilon(1e-9));
    else CHECK(std::isnan(inner.local_q(6)[i]));
}
