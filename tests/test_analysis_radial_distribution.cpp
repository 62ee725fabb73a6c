// g(r), Z(r) and the power-law fit against the ideal gas (g = 1 within Poisson error), the exact fcc
// shells, exact synthetic data, and a jammed packing made by another code.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "analysis/radial_distribution.hpp"
#include "core/geometry.hpp"
#include "support/lattices.hpp"
#include "support/packing_generation_example.hpp"

using namespace hardpack;
using testing::face_centred_cubic;
using testing::random_packing;

namespace {

// Fraction of bins whose count lies within 3 Poisson standard deviations of the ideal-gas count,
// the ideal count being pair_weight * (shell volume) / V with pair_weight computed by the caller.
double fraction_within_three_sigma(const Packing& p, const RadialDistribution& rdf, double pair_weight) {
  int inside = 0;
  for (std::size_t k = 0; k < rdf.counts.size(); ++k) {
    const double ideal = pair_weight *
                         (ball_volume(p.dimension, rdf.edges[k + 1]) - ball_volume(p.dimension, rdf.edges[k])) /
                         p.box_volume();
    if (std::abs(rdf.counts[k] - ideal) <= 3 * std::sqrt(ideal)) ++inside;
    CHECK(rdf.g[k] == doctest::Approx(rdf.counts[k] / ideal).epsilon(1e-12));
  }
  return static_cast<double>(inside) / rdf.counts.size();
}

}  // namespace

TEST_CASE("the ideal gas has g(r) = 1 within its Poisson error") {
  for (int dimension : {2, 3}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Packing p = random_packing(dimension, 5000, 1.0, 0.001, 0.001, seed);
      RadialDistributionOptions options;
      options.bins = 60;
      const RadialDistribution rdf = compute_radial_distribution(p, options);
      CHECK(rdf.edges.back() == doctest::Approx(0.5));
      const double n = p.size();
      CHECK(fraction_within_three_sigma(p, rdf, n * (n - 1) / 2) > 0.95);
    }
  }
}

TEST_CASE("the polydisperse ideal gas in units of sigma_ij has g = 1 within its Poisson error") {
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const Packing p = random_packing(3, 4000, 1.0, 0.005, 0.02, seed);
    RadialDistributionOptions options;
    options.distance = PairDistance::contact;
    options.bins = 50;
    const RadialDistribution rdf = compute_radial_distribution(p, options);
    const double largest = *std::max_element(p.radii.begin(), p.radii.end());
    CHECK(rdf.edges.back() == doctest::Approx(0.5 / (2 * largest)));
    double pair_weight = 0;  // sum over pairs of sigma_ij^3, by brute force
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) pair_weight += std::pow(p.radii[i] + p.radii[j], 3);
    CHECK(fraction_within_three_sigma(p, rdf, pair_weight) > 0.95);
  }
}

TEST_CASE("fcc: the first peak sits at the contact distance with Z(d) = 12") {
  // Lattice constant 1, touching spheres: d = 1/sqrt(2). Shells of 12, 6, 24 at d, 1, sqrt(3/2).
  const Packing p = face_centred_cubic(6);
  const double d = 1 / std::sqrt(2.0);
  for (PairDistance unit : {PairDistance::absolute, PairDistance::contact}) {
    RadialDistributionOptions options;
    options.distance = unit;
    options.bins = 600;  // no shell on a bin edge
    const RadialDistribution rdf = compute_radial_distribution(p, options);
    const double scale = unit == PairDistance::absolute ? 1.0 : 1 / d;
    CHECK(rdf.contact_distance == doctest::Approx(d * scale).epsilon(1e-14));
    const auto peak = std::max_element(rdf.g.begin(), rdf.g.end()) - rdf.g.begin();
    CHECK(rdf.edges[peak] < d * scale);
    CHECK(rdf.edges[peak + 1] > d * scale);
    CHECK(rdf.coordination[peak] == 12);
    CHECK(rdf.coordination[peak - 1] == 0);
    const auto bin_of = [&](double r) { return static_cast<std::size_t>(r * scale / (rdf.edges[1] - rdf.edges[0])); };
    CHECK(rdf.coordination[bin_of(1.001)] == 18);  // just past the shells, clear of bin edges
    CHECK(rdf.coordination[bin_of(std::sqrt(1.5) + 0.001)] == 42);
    // dZ/dx in units of d: the jump of 12 over one bin.
    CHECK(rdf.coordination_density[peak] ==
          doctest::Approx(12 / ((rdf.edges[1] - rdf.edges[0]) / rdf.contact_distance)).epsilon(1e-12));
    // Z is 12 throughout (d, 1.3 d).
    CHECK(rdf.fit.z_m == doctest::Approx(12).epsilon(1e-9));
    CHECK(rdf.fit.rms_residual < 1e-9);
  }
}

TEST_CASE("the power-law fit recovers exact synthetic data") {
  std::vector<double> x, z;
  for (int k = 1; k <= 200; ++k) {
    x.push_back(1 + 0.3 * k / 200);
    z.push_back(5.8 + 9.3 * std::pow(x.back() - 1, 0.47));
  }
  const PowerLawFit fit = fit_coordination_power_law(x, z);
  CHECK(fit.alpha == doctest::Approx(0.47).epsilon(1e-6));
  CHECK(fit.z_m == doctest::Approx(5.8).epsilon(1e-6));
  CHECK(fit.gamma == doctest::Approx(9.3).epsilon(1e-6));
  CHECK(fit.rms_residual < 1e-6);
}

TEST_CASE("a jammed packing made elsewhere: Z(r) rises from about 6 as (r - d)^(1/2)") {
  const auto example = testing::packing_generation_example();
  if (!example) {
    MESSAGE("skipped: the PackingGeneration example is absent");
    return;
  }
  const Packing& p = *example;
  const double closest = 2 * p.radii[0];
  REQUIRE(p.packing_fraction() == doctest::Approx(1 - 0.353520964812133).epsilon(1e-3));

  RadialDistributionOptions options;
  options.range = 3 * closest;
  const RadialDistribution rdf = compute_radial_distribution(p, options);
  MESSAGE("Z_m " << rdf.fit.z_m << ", gamma " << rdf.fit.gamma << ", alpha " << rdf.fit.alpha << ", rms "
                 << rdf.fit.rms_residual);
  // Donev, Torquato & Stillinger (2005): Z(x) - Z_m ~ (x - 1)^alpha with alpha near 1/2 and Z_m near
  // the isostatic 6 (slightly below it with rattlers counted).
  CHECK(rdf.fit.z_m > 5.5);
  CHECK(rdf.fit.z_m < 6.5);
  CHECK(rdf.fit.alpha > 0.3);
  CHECK(rdf.fit.alpha < 0.7);
  const auto peak = std::max_element(rdf.g.begin(), rdf.g.end()) - rdf.g.begin();
  CHECK(rdf.edges[peak] <= closest);
  CHECK(rdf.edges[peak + 1] > closest);
}
