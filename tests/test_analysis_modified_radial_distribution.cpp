// Hanifpour et al.'s modified radial distribution g_z and Z_g = max g_z (Eq. 7): touching fcc spheres
// (Z_g = 12 at Delta = 0, the shells' counts weighted by R^2/r^2 by hand), an O(N^2) count of the
// window r - R <= r_ij <= r + R on a random polydisperse packing, and a jammed Lubachevsky-Stillinger
// packing made by another code against the paper's fit Z_g = 1.1 * 2 sqrt(3) phi / (1 - phi).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "analysis/modified_radial_distribution.hpp"
#include "core/geometry.hpp"
#include "support/lattices.hpp"
#include "support/packing_generation_example.hpp"

using namespace hardpack;

TEST_CASE("touching fcc spheres: Z_g = 12 at Delta = 0; shells of 12 at 2R and 6 at 2 sqrt(2) R") {
  const Packing fcc = testing::face_centred_cubic(4);
  const ModifiedRadialDistribution m = compute_modified_radial_distribution(fcc);
  CHECK(m.radius == doctest::Approx(std::sqrt(2.0) / 4).epsilon(1e-14));
  CHECK(m.z_g == doctest::Approx(12).epsilon(1e-12));
  CHECK(m.delta_g < 1e-12);
  REQUIRE(m.delta.size() == 501);
  const auto at = [&](double delta) {
    const std::size_t k = static_cast<std::size_t>(std::lround(delta * 500));
    REQUIRE(m.delta[k] == doctest::Approx(delta).epsilon(1e-14));
    return m.g_z[k];
  };
  // r = R (1 + 2 Delta); the window [r - R, r + R] = [2 R Delta, 2 R (1 + Delta)].
  CHECK(at(0.3) == doctest::Approx(12 / (1.6 * 1.6)).epsilon(1e-12));    // first shell only
  CHECK(at(0.45) == doctest::Approx(18 / (1.9 * 1.9)).epsilon(1e-12));   // the second enters at 0.414
  CHECK(at(0.5) == doctest::Approx(18 / 4.0).epsilon(1e-12));
  CHECK(at(0.8) == doctest::Approx(42 / (2.6 * 2.6)).epsilon(1e-12));    // third, 24 at 2 sqrt(3) R
}

TEST_CASE("random polydisperse spheres: g_z against an O(N^2) count of the window") {
  const Packing p = testing::random_packing(3, 300, 6.0, 0.2, 0.4, 5);
  const ModifiedRadialDistribution m = compute_modified_radial_distribution(p, {.delta_max = 1, .intervals = 40});
  double radius = 0;
  for (double r : p.radii) radius += r / p.size();
  CHECK(m.radius == doctest::Approx(radius).epsilon(1e-14));
  double best = 0;
  for (std::size_t k = 0; k < m.delta.size(); ++k) {
    const double r = radius * (1 + 2 * m.delta[k]);
    double inside = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = 0; j < p.size(); ++j) {
        if (i == j) continue;
        double squared = 0;
        for (int a = 0; a < 3; ++a) {
          const double s = minimum_image(p.positions[3 * j + a] - p.positions[3 * i + a], p.box[a]);
          squared += s * s;
        }
        inside += std::sqrt(squared) >= r - radius && std::sqrt(squared) <= r + radius;
      }
    const double expected = radius * radius / (r * r) * inside / p.size();
    CAPTURE(m.delta[k]);
    CHECK(m.g_z[k] == doctest::Approx(expected).epsilon(1e-12));
    best = std::max(best, expected);
  }
  CHECK(m.z_g >= best * (1 - 1e-12));  // the exact maximum is at least every grid value
  CHECK(m.delta_g >= 0);
  CHECK(m.delta_g <= 1);
}

TEST_CASE("bad input: 2D, a box too small for the range, bad options") {
  CHECK_THROWS_AS(compute_modified_radial_distribution(testing::triangular(6, 6)), std::invalid_argument);
  CHECK_THROWS_AS(compute_modified_radial_distribution(testing::face_centred_cubic(2)), std::invalid_argument);
  CHECK_THROWS_AS(compute_modified_radial_distribution(testing::face_centred_cubic(4), {.delta_max = 0}),
                  std::invalid_argument);
}

TEST_CASE("a jammed LS packing made elsewhere: Z_g within 15 % of 1.1 * 2 sqrt(3) phi / (1 - phi)") {
  const auto example = testing::packing_generation_example();
  if (!example) {
    MESSAGE("skipped: the PackingGeneration example is absent");
    return;
  }
  const Packing& p = *example;
  const double phi = p.packing_fraction();
  const ModifiedRadialDistribution m = compute_modified_radial_distribution(p);
  const double fit = 1.1 * 2 * std::sqrt(3.0) * phi / (1 - phi);
  MESSAGE("phi " << phi << ": Z_g " << m.z_g << " at Delta " << m.delta_g << ", 1.1 * 2 sqrt(3) phi/(1 - phi) = " << fit);
  CHECK(std::abs(m.z_g / fit - 1) < 0.15);
  CHECK(m.delta_g > 0);  // near-contacts raise g_z above the contact count before R^2/r^2 wins
  CHECK(m.delta_g < 0.2);
}
