// Fabric tensor: the trace identities, the exact fcc tensor, and isotropy of random contact sets
// within their statistical error. Göncü et al.'s g_3 (Eqs. 8-9) against values integrated from their
// definitions, and the shielding constants against Taylor coefficients of the solid angle.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "analysis/contact_network.hpp"
#include "analysis/fabric.hpp"
#include "analysis/compacity.hpp"
#include "analysis/fabric_size_factor.hpp"
#include "core/geometry.hpp"
#include "support/lattices.hpp"

using namespace hardpack;
using testing::face_centred_cubic;
using testing::random_packing;

namespace {

double entry(const Fabric& f, int a, int b) { return f.number_tensor[a * f.dimension + b]; }

}  // namespace

TEST_CASE("monodisperse: tr F = C and tr F_V = nu C to round-off") {
  for (int dimension : {2, 3}) {
    const double radius = dimension == 3 ? 0.03 : 0.015;
    const Packing p = random_packing(dimension, 3000, 1.0, radius, radius, 11);
    const ContactNetwork network = compute_contact_network(p, {.gap_tolerance = 0.5});
    const Fabric fabric = compute_fabric(p, network);
    REQUIRE(network.mean_coordination > 5);
    CHECK(std::abs(fabric.number_trace - network.mean_coordination) < 1e-12);
    CHECK(std::abs(fabric.mean_coordination - network.mean_coordination) < 1e-12);
    CHECK(fabric.volume_trace == doctest::Approx(p.packing_fraction() * network.mean_coordination).epsilon(1e-12));
    CHECK(std::abs(fabric.size_factor - 1) < 1e-12);

    const RattlerClassification iterative = classify_rattlers(p, network, RattlerRule::iterative);
    const Fabric backbone = compute_fabric(p, network, {.rattlers = &iterative});
    CHECK(std::abs(backbone.number_trace - network.backbone_coordination) < 1e-12);
  }
}

TEST_CASE("polydisperse: tr F_V = (1/V) sum_p V_p C_p") {
  const Packing p = random_packing(3, 3000, 1.0, 0.015, 0.045, 12);
  const ContactNetwork network = compute_contact_network(p, {.gap_tolerance = 0.3});
  const Fabric fabric = compute_fabric(p, network);
  double weighted = 0;
  for (std::size_t i = 0; i < p.size(); ++i) weighted += ball_volume(3, p.radii[i]) * network.coordination[i];
  CHECK(fabric.volume_trace == doctest::Approx(weighted / p.box_volume()).epsilon(1e-12));
  CHECK(fabric.number_trace == doctest::Approx(network.mean_coordination).epsilon(1e-12));
  CHECK(fabric.size_factor > 1);  // big particles have more contacts
}

TEST_CASE("touching fcc spheres: F = 4 I exactly") {
  const Packing p = face_centred_cubic(3);
  const Fabric fabric = compute_fabric(p, compute_contact_network(p, {}));
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) CHECK(std::abs(entry(fabric, a, b) - (a == b ? 4.0 : 0.0)) < 1e-12);
}

TEST_CASE("isotropic random contacts: F = (C/d) I within the statistical error") {
  for (int dimension : {2, 3}) {
    const double radius = dimension == 3 ? 0.03 : 0.015;
    const Packing p = random_packing(dimension, 4000, 1.0, radius, radius, 13);
    const ContactNetwork network = compute_contact_network(p, {.gap_tolerance = 0.5});
    const Fabric fabric = compute_fabric(p, network);
    const double c = fabric.mean_coordination, contacts = network.contacts.size();
    // Over uniform directions <n_a^4> = 3 / (d (d + 2)) and <n_a^2 n_b^2> = 1 / (d (d + 2)). F is C
    // times a mean over M contacts, so its standard error is C sqrt(variance / M).
    const double d = dimension, fourth = 1 / (d * (d + 2));
    const double diagonal_sigma = c * std::sqrt((3 * fourth - 1 / (d * d)) / contacts);
    const double off_diagonal_sigma = c * std::sqrt(fourth / contacts);
    for (int a = 0; a < dimension; ++a) {
      for (int b = 0; b < dimension; ++b) {
        if (a == b) {
          CHECK(std::abs(entry(fabric, a, b) - c / dimension) < 5 * diagonal_sigma);
        } else {
          CHECK(std::abs(entry(fabric, a, b)) < 5 * off_diagonal_sigma);
        }
      }
    }
  }
}

TEST_CASE("g_3 of uniform radii of width w: Eq. 8 and Eq. 9 against the values integrated from the definitions") {
  // Radii at the quantiles of the uniform distribution on [2<r>/(w+1), 2w<r>/(w+1)], r_k = F^-1((k + 1/2)/n):
  // the sums over particles are then a midpoint quadrature of the paper's integrals (error O(1/n^2)).
  // The reference values were integrated independently of hardpack (REFERENCES.md, Göncü et al. section).
  struct Row {
    double w, definition, moments;
  };
  const std::size_t n = 100000;
  for (const Row& row : {Row{1.5, 1.041734, 1.041730}, Row{2, 1.109869, 1.109839}, Row{3, 1.224976, 1.224823},
                         Row{8, 1.448407, 1.447473}, Row{1000, 1.628507, 1.624982}}) {
    CAPTURE(row.w);
    const double lowest = 2 / (row.w + 1), highest = 2 * row.w / (row.w + 1);
    std::vector<double> radii(n);
    for (std::size_t k = 0; k < n; ++k) radii[k] = 0.01 * (lowest + (highest - lowest) * (k + 0.5) / n);  // any scale
    CHECK(std::abs(g3_definition(radii) - row.definition) < 1e-5);
    CHECK(std::abs(g3_moments(radii) - row.moments) < 1e-5);
  }
  CHECK(g3_definition(std::vector<double>(10, 0.3)) == 1.0);
  CHECK(g3_moments(std::vector<double>(10, 0.3)) == 1.0);
  CHECK_THROWS_AS(g3_definition({}), std::invalid_argument);
  CHECK_THROWS_AS(g3_moments({}), std::invalid_argument);
}

TEST_CASE("shielding: Omega(<r>) = 4 pi a_2, and B_2, C_2 are the Taylor coefficients of 4 pi a_2 / Omega") {
  const ShieldingConstants k = shielding_constants();
  CHECK(k.a_2 == doctest::Approx(0.0669873).epsilon(1e-6));
  CHECK(k.b_2 == doctest::Approx(1.0773503).epsilon(1e-7));
  CHECK(k.c_2 == doctest::Approx(0.2628917).epsilon(1e-7));
  CHECK(shielded_solid_angle(1) == doctest::Approx(4 * std::numbers::pi * k.a_2).epsilon(1e-15));
  // Central differences of f(x) = 4 pi a_2 / Omega(x) at x = 1 (step h: errors O(h^2)).
  const auto f = [&](double x) { return 4 * std::numbers::pi * k.a_2 / shielded_solid_angle(x); };
  const double h = 1e-3;
  CHECK((f(1 + h) - f(1 - h)) / (2 * h) == doctest::Approx(k.b_2).epsilon(1e-6));
  CHECK((f(1 + h) - 2 * f(1) + f(1 - h)) / (2 * h * h) == doctest::Approx(k.c_2).epsilon(1e-5));
  // A point neighbour of a large sphere shields nothing; a small sphere is half hidden (alpha -> pi/2).
  CHECK(shielded_solid_angle(1e9) == doctest::Approx(std::numbers::pi * 1e-18).epsilon(1e-8));  // pi (<r>/r)^2
  CHECK(shielded_solid_angle(0) == doctest::Approx(2 * std::numbers::pi).epsilon(1e-15));
}
