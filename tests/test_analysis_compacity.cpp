// Compacity and C(r) of Göncü, Durán and Luding (2010, Eqs. 5-6): c_s(C) in the moments of uniform
// radii of width w = 3 (r^_2 = 13/12), the self-consistency of Eqs. 5-6 (the predicted C(r) averages
// back to C up to the quadratic approximation's error), and touching FCC spheres, where every
// particle has C = 12 and shields 12 a_2 of its surface.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "analysis/compacity.hpp"
#include "analysis/contact_network.hpp"
#include "analysis/coordination_statistics.hpp"
#include "support/lattices.hpp"

using namespace hardpack;

TEST_CASE("c_s(C) for uniform radii of width 3, and C(r) = 4 pi c_s / Omega(r) averaging back to C") {
  const std::size_t n = 100000;
  std::vector<double> radii(n);  // at the quantiles of the uniform distribution on [1/2, 3/2] <r>
  for (std::size_t k = 0; k < n; ++k) radii[k] = 0.5 + (k + 0.5) / n;
  const ShieldingConstants k = shielding_constants();
  const double c = 6;
  // r^_2 = 4/3 (1 + w + w^2) / (w + 1)^2 = 13/12 (Eq. 2), up to the quadrature's 1/(12 n^2).
  CHECK(compacity(c, radii) == doctest::Approx(k.a_2 * c / (1 + k.c_2 / 12)).epsilon(1e-10));
  double mean_predicted = 0;
  for (double r : radii) mean_predicted += predicted_coordination(compacity(c, radii), r) / n;
  // The quadratic approximation of 4 pi / Omega leaves 5e-5 at w = 3 (integrated independently).
  CHECK(mean_predicted == doctest::Approx(c).epsilon(1e-4));
  CHECK(std::abs(mean_predicted / c - 1) > 1e-5);  // an approximation, not an identity
  // Monodisperse: c_s = a_2 C, and C(<r>) = C.
  CHECK(compacity(c, std::vector<double>(5, 0.2)) == doctest::Approx(k.a_2 * c).epsilon(1e-14));
  CHECK(predicted_coordination(k.a_2 * c, 1) == doctest::Approx(c).epsilon(1e-14));
  CHECK(particle_compacity(12, 1) == doctest::Approx(12 * k.a_2).epsilon(1e-14));
  CHECK_THROWS_AS(compacity(c, {}), std::invalid_argument);
}

TEST_CASE("touching fcc spheres: c_s = 12 a_2, predicted and measured C(r) = 12") {
  const Packing fcc = testing::face_centred_cubic(3);
  const CoordinationStatistics s = compute_coordination_statistics(fcc, compute_contact_network(fcc, {}));
  const double a_2 = (1 - std::sqrt(3.0) / 2) / 2;
  CHECK(s.compacity == doctest::Approx(12 * a_2).epsilon(1e-12));
  CHECK(s.backbone_compacity == doctest::Approx(12 * a_2).epsilon(1e-12));
  REQUIRE(s.class_count.size() == 1);
  CHECK(s.class_mean_relative_radius[0] == doctest::Approx(1).epsilon(1e-14));
  CHECK(s.class_predicted_coordination[0] == doctest::Approx(12).epsilon(1e-12));
  CHECK(s.class_predicted_backbone_coordination[0] == doctest::Approx(12).epsilon(1e-12));
  CHECK(s.class_compacity[0] == doctest::Approx(12 * a_2).epsilon(1e-12));
  CHECK(s.class_backbone_compacity[0] == doctest::Approx(12 * a_2).epsilon(1e-12));
}

TEST_CASE("2D: no compacity (the shielding geometry is that of spheres)") {
  const Packing triangular = testing::triangular(4, 4);
  const CoordinationStatistics s = compute_coordination_statistics(triangular, compute_contact_network(triangular, {}));
  CHECK(std::isnan(s.compacity));
  CHECK(s.class_predicted_coordination.empty());
}
