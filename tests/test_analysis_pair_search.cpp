// The pair search within a distance against a brute-force enumeration of every periodic image, in
// boxes with many cells, fewer than three cells per axis, narrower than twice the cutoff along some
// axes or along all. (Searches by relative gap are checked the same way through the contact network's
// tests.) With sizes 1000 apart, searches by relative and by surface gap against the same brute force,
// in boxes where every size class has its grid, where the largest class is narrower than its range,
// and in slabs and tubes thin for the coarse classes only.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "analysis/pair_search.hpp"
#include "support/brute_force_overlap.hpp"
#include "support/lattices.hpp"

using namespace hardpack;

namespace {

// With every radius r, |s| < cutoff is a relative gap below cutoff / (2 r) - 1: the brute-force pairs
// below that gap are the pairs within the cutoff.
void check_against_brute_force(const Packing& packing, double cutoff) {
  std::vector<testing::PairGap> found;
  for_each_pair_within(packing, cutoff, [&](std::uint32_t i, std::uint32_t j, const double* separation) {
    CHECK(i <= j);
    found.push_back({i, j, relative_gap(packing, i, j, separation)});
  });
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return std::tie(a.i, a.j, a.gap) < std::tie(b.i, b.j, b.gap); });
  const auto expected = testing::pairs_below(packing, cutoff / (2 * packing.radii[0]) - 1);
  REQUIRE(found.size() == expected.size());
  for (std::size_t k = 0; k < found.size(); ++k) {
    CHECK(found[k].i == expected[k].i);
    CHECK(found[k].j == expected[k].j);
    CHECK(found[k].gap == doctest::Approx(expected[k].gap).epsilon(1e-12));
  }
}

// The packing's coordinates squeezed into `box` (a slab, a tube out of a cube).
Packing squeezed(Packing packing, const std::vector<double>& box) {
  for (std::size_t k = 0; k < packing.positions.size(); ++k)
    packing.positions[k] *= box[k % box.size()] / packing.box[k % box.size()];
  packing.box = box;
  return packing;
}

// Radii cycling through `radii`, on the positions of a random packing.
Packing with_radii(Packing packing, const std::vector<double>& radii) {
  for (std::size_t i = 0; i < packing.size(); ++i) packing.radii[i] = radii[i % radii.size()];
  return packing;
}

// The brute-force pairs with surface gap below absolute + relative (r_i + r_j): every pair image with
// a relative gap below absolute / (2 r_min) + relative qualifies for the exact test.
std::vector<testing::PairGap> brute_force_below_surface_gap(const Packing& packing, const SurfaceGapBound& bound) {
  const double r_min = *std::min_element(packing.radii.begin(), packing.radii.end());
  std::vector<testing::PairGap> pairs = testing::pairs_below(packing, bound.absolute / (2 * r_min) + bound.relative);
  std::erase_if(pairs, [&](const testing::PairGap& pair) {
    const double contact = packing.radii[pair.i] + packing.radii[pair.j];
    return pair.gap * contact >= bound.absolute + bound.relative * contact;
  });
  return pairs;
}

template <class Search>
void check_search(const Packing& packing, const std::vector<testing::PairGap>& expected, Search search) {
  std::vector<testing::PairGap> found;
  search([&](std::uint32_t i, std::uint32_t j, const double* separation) {
    CHECK(i <= j);
    found.push_back({i, j, relative_gap(packing, i, j, separation)});
  });
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return std::tie(a.i, a.j, a.gap) < std::tie(b.i, b.j, b.gap); });
  REQUIRE(found.size() == expected.size());
  for (std::size_t k = 0; k < found.size(); ++k) {
    CHECK(found[k].i == expected[k].i);
    CHECK(found[k].j == expected[k].j);
    CHECK(found[k].gap == doctest::Approx(expected[k].gap).epsilon(1e-12));
  }
}

void check_wide_ratio(const Packing& packing, double max_gap, const SurfaceGapBound& bound) {
  check_search(packing, testing::pairs_below(packing, max_gap),
               [&](const PairVisitor& visit) { for_each_pair_below_gap(packing, max_gap, visit); });
  check_search(packing, brute_force_below_surface_gap(packing, bound),
               [&](const PairVisitor& visit) { for_each_pair_below_surface_gap(packing, bound, visit); });
}

}  // namespace

TEST_CASE("sizes 1000 apart: pairs below a relative or surface gap are the brute-force pairs, through every image") {
  SUBCASE("3D, four size classes, each with its grid") {
    check_wide_ratio(with_radii(testing::random_packing(3, 400, 12.0, 1, 1, 46), {1.0, 0.001, 0.03, 0.002, 0.4}), 0.5,
                     {.absolute = 0.01, .relative = 0.02});
  }
  SUBCASE("2D, the largest class narrower than its range: all images for it, grids for the rest") {
    check_wide_ratio(with_radii(testing::random_packing(2, 400, 5.0, 1, 1, 47), {2.0, 0.002, 0.01, 0.003}), 0.3,
                     {.absolute = 0.02, .relative = 0.3});
  }
  SUBCASE("slab and tube: the coarse classes thin along the short axes, the fine ones with cells there") {
    // Relative gap 0.5: reach 3 for radius 1, 1.2 for 0.4, 0.09 for 0.03. Slab 2 thick: radii 1 and 0.4
    // thin along z (several images, particles with their own), the finer classes wide along every
    // axis. Tube 2.5 x 1.6: radius 1 thin along y and z, radius 0.4 along z only. The surface-gap
    // bound's reaches, 2.601 and 1.041, make the same classes thin.
    const std::vector<double> radii{1.0, 0.001, 0.03, 0.002, 0.4};
    check_wide_ratio(with_radii(squeezed(testing::random_packing(3, 400, 12.0, 1, 1, 50), {12.0, 12.0, 2.0}), radii), 0.5,
                     {.absolute = 0.001, .relative = 0.3});
    check_wide_ratio(with_radii(squeezed(testing::random_packing(3, 300, 12.0, 1, 1, 51), {12.0, 2.5, 1.6}), radii), 0.5,
                     {.absolute = 0.001, .relative = 0.3});
  }
  SUBCASE("no pair in range") {
    const Packing sparse = with_radii(testing::random_packing(3, 50, 40.0, 1, 1, 48), {1e-3, 1.0});
    check_wide_ratio(sparse, 1e-6, {.absolute = 1e-6, .relative = 0});
  }
}

TEST_CASE("a surface-gap bound must be finite, its absolute part >= 0 and its relative part > -1") {
  const Packing packing = testing::random_packing(3, 10, 4.0, 0.5, 0.5, 49);
  const PairVisitor ignore = [](std::uint32_t, std::uint32_t, const double*) {};
  CHECK_THROWS_AS(for_each_pair_below_surface_gap(packing, {.absolute = -1e-3}, ignore), std::invalid_argument);
  CHECK_THROWS_AS(for_each_pair_below_surface_gap(packing, {.relative = -1}, ignore), std::invalid_argument);
  CHECK_THROWS_AS(for_each_pair_below_surface_gap(packing, {.absolute = std::nan("")}, ignore), std::invalid_argument);
}

TEST_CASE("pairs within a distance are the brute-force pairs, through every image") {
  SUBCASE("3D, cell list") {
    check_against_brute_force(testing::random_packing(3, 400, 6.0, 0.5, 0.5, 41), 1.3);
  }
  SUBCASE("2D, two cells per axis") {
    check_against_brute_force(testing::random_packing(2, 200, 3.0, 0.5, 0.5, 42), 1.4);
  }
  SUBCASE("cutoff of exactly half the box: only minimum images") {
    check_against_brute_force(testing::random_packing(3, 200, 2.0, 0.5, 0.5, 43), 1.0);
  }
  SUBCASE("boxes narrower than twice the cutoff: several images, particles with their own images") {
    check_against_brute_force(testing::random_packing(3, 20, 1.5, 0.5, 0.5, 44), 1.2);
    check_against_brute_force(testing::random_packing(2, 5, 0.7, 0.5, 0.5, 45), 1.6);
  }
  SUBCASE("thin along some axes only (a slab, a tube): cells along the others, every image along them") {
    check_against_brute_force(squeezed(testing::random_packing(3, 300, 6.0, 0.5, 0.5, 46), {6.0, 6.0, 1.5}), 1.2);
    check_against_brute_force(squeezed(testing::random_packing(3, 200, 6.0, 0.5, 0.5, 47), {6.0, 1.1, 0.9}), 1.2);
    check_against_brute_force(squeezed(testing::random_packing(2, 100, 8.0, 0.5, 0.5, 48), {8.0, 1.0}), 1.3);
  }
}

TEST_CASE("fcc: 12 neighbours at d, 6 at the lattice constant, counted through images of a one-cell box") {
  // One cubic cell of four sites: each site meets its 12 nearest and 6 second neighbours only through
  // periodic images, its own included.
  const Packing p = testing::face_centred_cubic(1);
  std::vector<int> near(p.size(), 0), second(p.size(), 0);
  for_each_pair_within(p, 1.01, [&](std::uint32_t i, std::uint32_t j, const double* s) {
    const double r = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    auto& count = std::abs(r - 1 / std::sqrt(2.0)) < 1e-12 ? near : second;
    ++count[i];
    ++count[j];
  });
  for (std::size_t i = 0; i < p.size(); ++i) {
    CHECK(near[i] == 12);
    CHECK(second[i] == 6);
  }
}
