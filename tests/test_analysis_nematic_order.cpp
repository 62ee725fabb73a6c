// Nematic order S and director on exact cases: all aligned (S = 1), head-tail symmetry, two-direction
// mixtures with known S, isotropic axes (S ~ 1/sqrt(N)), and a packing of ellipses and of
// spherocylinders read through their orientations.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "analysis/nematic_order.hpp"
#include "test_shapes_support.hpp"

using namespace hardpack;

namespace {

std::vector<double> planar_axes(const std::vector<double>& angles) {
  std::vector<double> axes;
  for (const double t : angles) axes.insert(axes.end(), {std::cos(t), std::sin(t)});
  return axes;
}

}  // namespace

TEST_CASE("nematic order: parallel axes give S = 1 along them, head and tail alike") {
  NematicOrder nematic;
  nematic.compute(2, planar_axes({0.3, 0.3 + std::numbers::pi, 0.3, 0.3 - std::numbers::pi}));
  CHECK(nematic.order() == doctest::Approx(1).epsilon(1e-14));
  CHECK(nematic.director()[0] == doctest::Approx(std::cos(0.3)));
  CHECK(nematic.director()[1] == doctest::Approx(std::sin(0.3)));
  CHECK(nematic.eigenvalues()[0] == doctest::Approx(-1));  // 2D: -S and S
  const Vec<3> u = Vec<3>(2, -3, -6) / 7;
  nematic.compute(3, {u[0], u[1], u[2], -u[0], -u[1], -u[2]});
  CHECK(nematic.order() == doctest::Approx(1).epsilon(1e-14));
  for (int a = 0; a < 3; ++a) CHECK(std::abs(nematic.director()[a]) == doctest::Approx(std::abs(u[a])));
  CHECK(nematic.director()[2] == doctest::Approx(6.0 / 7));  // the largest component is positive
}

TEST_CASE("nematic order: two-direction mixtures") {
  NematicOrder nematic;
  // 2D, a fraction f along x and 1 - f along y: <cos 2t> = 2f - 1, <sin 2t> = 0, S = |2f - 1|.
  nematic.compute(2, planar_axes({0, 0, 0, std::numbers::pi / 2}));
  CHECK(nematic.order() == doctest::Approx(0.5).epsilon(1e-14));
  CHECK(nematic.director()[0] == doctest::Approx(1));
  nematic.compute(2, planar_axes({0, std::numbers::pi / 2, std::numbers::pi / 2, std::numbers::pi / 2, std::numbers::pi / 2}));
  CHECK(nematic.order() == doctest::Approx(0.6).epsilon(1e-14));
  CHECK(nematic.director()[1] == doctest::Approx(1));
  // 3D, 3/4 along x and 1/4 along y: Q = diag(5/8, -1/8, -1/2).
  nematic.compute(3, {1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0});
  CHECK(nematic.order() == doctest::Approx(5.0 / 8).epsilon(1e-14));
  CHECK(nematic.eigenvalues()[0] == doctest::Approx(-0.5));
  CHECK(nematic.eigenvalues()[1] == doctest::Approx(-1.0 / 8));
  CHECK(nematic.director()[0] == doctest::Approx(1));
  // The trace of Q is zero.
  CHECK(nematic.tensor()[0] + nematic.tensor()[4] + nematic.tensor()[8] == doctest::Approx(0).scale(1));
}

TEST_CASE("nematic order: isotropic axes give S within a few 1/sqrt(N)") {
  testing::RandomPairs random(71);
  const int n = 20000;
  std::vector<double> planar, spatial;
  for (int k = 0; k < n; ++k) {
    planar.push_back(random.angle());
    const Vec<3> u = random.direction<3>();
    spatial.insert(spatial.end(), {u[0], u[1], u[2]});
  }
  NematicOrder nematic;
  nematic.compute(2, planar_axes(planar));
  CHECK(nematic.order() < 3 / std::sqrt(n));
  CHECK(nematic.order() > 0);
  nematic.compute(3, spatial);
  CHECK(nematic.order() < 3 / std::sqrt(n));
}

TEST_CASE("nematic order: a packing's long axes through its orientations") {
  Packing ellipses;
  ellipses.dimension = 2;
  ellipses.box = {10, 10};
  ellipses.shape = {ShapeKind::ellipse, 2};
  ellipses.positions = {1, 1, 5, 5, 8, 2};
  ellipses.radii = {0.5, 0.5, 0.5};
  ellipses.orientations = {0, std::numbers::pi, std::numbers::pi / 2};
  NematicOrder nematic;
  nematic.compute(ellipses);
  CHECK(nematic.order() == doctest::Approx(1.0 / 3).epsilon(1e-14));
  CHECK(nematic.director()[0] == doctest::Approx(1));

  Packing rods;
  rods.dimension = 3;
  rods.box = {10, 10, 10};
  rods.shape = {ShapeKind::spherocylinder, 3};
  rods.positions = {1, 1, 1, 5, 5, 5};
  rods.radii = {0.5, 0.5};
  // Both long (body z) axes along lab y.
  const Eigen::Quaterniond q = testing::rotation_to(Vec<3>::UnitY());
  rods.orientations = {q.w(), q.x(), q.y(), q.z(), -q.w(), -q.x(), -q.y(), -q.z()};
  nematic.compute(rods);
  CHECK(nematic.order() == doctest::Approx(1).epsilon(1e-14));
  CHECK(nematic.director()[1] == doctest::Approx(1));

  rods.orientations.pop_back();
  CHECK_THROWS_AS(nematic.compute(rods), std::invalid_argument);
  Packing spheres = rods;
  spheres.shape = {};
  spheres.orientations.clear();
  CHECK_THROWS_AS(nematic.compute(spheres), std::invalid_argument);
}
