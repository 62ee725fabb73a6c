// Spherocylinders: the contact scale against an independent closed form (the ray from the origin
// leaving the Minkowski difference, a parallelogram swept by a ball: its prism, edge cylinders and
// vertex balls), the gap against a nested ternary search over the two segments, on random, parallel,
// crossed and near-touching pairs (relative gaps -+1e-9); known contacts; the volume on a grid.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "shapes/spherocylinder.hpp"
#include "test_shapes_support.hpp"

using namespace hardpack;
using namespace hardpack::shapes;

namespace {

using Pair = testing::ShapePair<3>;

// Half-segment of particle i: (aspect - 1) r along its body z axis, from the definition.
Vec<3> half_segment(double aspect, double r, const Eigen::Quaterniond& o) {
  return (aspect - 1) * r * o.toRotationMatrix().col(2);
}

// Largest rho with rho m in ball(centre, R), or -inf when the ray misses it.
double ball_exit(const Vec<3>& m, const Vec<3>& centre, double R) {
  const double b = m.dot(centre), disc = b * b - centre.squaredNorm() + R * R;
  return disc >= 0 ? b + std::sqrt(disc) : -INFINITY;
}

// The contact scale |d| / rho, rho the distance along d at which the ray leaves
// P + ball(R), P = {a e_i - b e_j : a, b in [-1, 1]}: the largest exit over the convex pieces
// (a convex body is the union of these, so the furthest point along the ray lies in one of them).
double ray_exit_scale(const Pair& p, double aspect) {
  const Vec<3> e_i = half_segment(aspect, p.r_i, p.o_i), e_j = half_segment(aspect, p.r_j, p.o_j);
  const double R = p.r_i + p.r_j, distance = p.separation.norm();
  const Vec<3> m = p.separation / distance;
  double rho = -INFINITY;
  const std::array<Vec<3>, 4> vertices = {e_i - e_j, e_i + e_j, -e_i - e_j, -e_i + e_j};
  for (const auto& v : vertices) rho = std::max(rho, ball_exit(m, v, R));
  // Edges: a = +-1 (direction e_j, centre a e_i), b = +-1 (direction e_i, centre -b e_j).
  const auto cylinder = [&](const Vec<3>& centre, const Vec<3>& direction) {
    const double length2 = direction.squaredNorm();
    if (length2 == 0) return;
    const Vec<3> axis = direction / std::sqrt(length2);
    const Vec<3> m_perp = m - m.dot(axis) * axis, c_perp = centre - centre.dot(axis) * axis;
    const double a2 = m_perp.squaredNorm(), b = m_perp.dot(c_perp), disc = b * b - a2 * (c_perp.squaredNorm() - R * R);
    if (a2 == 0 || disc < 0) return;
    const double t = (b + std::sqrt(disc)) / a2;
    const double along = (t * m - centre).dot(direction) / length2;
    if (std::abs(along) <= 1) rho = std::max(rho, t);
  };
  for (const double a : {-1.0, 1.0}) cylinder(a * e_i, e_j);
  for (const double b : {-1.0, 1.0}) cylinder(-b * e_j, e_i);
  // Prism: the parallelogram thickened by R along its normal.
  const Vec<3> normal = e_i.cross(e_j);
  if (normal.norm() > 1e-9 * e_i.norm() * e_j.norm() && normal.norm() > 0) {
    const Vec<3> n = normal.normalized();
    const Vec<3> in_plane = m - m.dot(n) * n;
    // in_plane = alpha e_i - beta e_j in the Gram system.
    const double g11 = e_i.dot(e_i), g12 = -e_i.dot(e_j), g22 = e_j.dot(e_j);
    const double r1 = in_plane.dot(e_i), r2 = -in_plane.dot(e_j), det = g11 * g22 - g12 * g12;
    const double alpha = (r1 * g22 - g12 * r2) / det, beta = (g11 * r2 - g12 * r1) / det;
    const double through_side = 1 / std::max(std::abs(alpha), std::abs(beta));
    const double through_face = std::abs(m.dot(n)) > 0 ? R / std::abs(m.dot(n)) : INFINITY;
    rho = std::max(rho, std::min(through_side, through_face));
  }
  return distance / rho;
}

// min over a, b in [-1, 1] of |d + b e_j - a e_i|: convex, so nested ternary searches converge to it.
double ternary_segment_distance(const Pair& p, double aspect) {
  const Vec<3> e_i = half_segment(aspect, p.r_i, p.o_i), e_j = half_segment(aspect, p.r_j, p.o_j);
  const auto minimise = [](auto&& f) {
    double low = -1, high = 1;
    for (int k = 0; k < 80; ++k) {
      const double a = low + (high - low) / 3, b = high - (high - low) / 3;
      (f(a) < f(b) ? high : low) = (f(a) < f(b) ? b : a);
    }
    return f(0.5 * (low + high));
  };
  return minimise([&](double a) {
    return minimise([&](double b) { return (p.separation + b * e_j - a * e_i).norm(); });
  });
}

void check_pair(const Spherocylinder& rod, const Pair& p, double aspect) {
  const double s = rod.contact_scale(p.separation, p.r_i, p.o_i, p.r_j, p.o_j);
  const double reference = ray_exit_scale(p, aspect);
  REQUIRE(s == doctest::Approx(reference).epsilon(1e-12));
  if (std::abs(reference - 1) > 1e-12)
    REQUIRE(rod.overlap(p.separation, p.r_i, p.o_i, p.r_j, p.o_j) == (reference < 1));
}

}  // namespace

TEST_CASE("spherocylinders: contact scale and overlap against the ray leaving the Minkowski difference") {
  testing::RandomPairs random(31);
  int overlapping = 0, count = 0;
  for (const double aspect : {1.0, 1.2, 1.5, 2.0, 3.0, 6.0}) {
    CAPTURE(aspect);
    const Spherocylinder rod(aspect);
    for (int k = 0; k < 4000; ++k) {
      Pair p = testing::random_pair<3>(random, 1.5 * aspect);
      // A quarter parallel (exactly or to 1e-7 rad), a quarter crossed at right angles.
      if (k % 4 == 1) p.o_j = (k % 8 == 1) ? p.o_i : p.o_i * Eigen::AngleAxisd(1e-7, Vec<3>::UnitX());
      if (k % 4 == 2) p.o_j = p.o_i * Eigen::AngleAxisd(std::numbers::pi / 2, random.direction<3>().cross(Vec<3>::UnitZ()).normalized());
      CAPTURE(k);
      check_pair(rod, p, aspect);
      const double s = rod.contact_scale(p.separation, p.r_i, p.o_i, p.r_j, p.o_j);
      overlapping += s < 1;
      ++count;
      // Near-touching, relative gaps -+1e-9: the reference puts them on the right side.
      for (const double relative : {-1e-9, 1e-9}) {
        Pair near = p;
        near.separation = p.separation * (1 + relative) / s;
        check_pair(rod, near, aspect);
        REQUIRE(rod.overlap(near.separation, near.r_i, near.o_i, near.r_j, near.o_j) == (relative < 0));
        REQUIRE((ray_exit_scale(near, aspect) < 1) == (relative < 0));
      }
    }
  }
  CHECK(overlapping > count / 10);
  CHECK(overlapping < count * 9 / 10);
}

TEST_CASE("spherocylinders: the surface gap against a nested ternary search over the segments") {
  testing::RandomPairs random(37);
  for (const double aspect : {1.0, 1.5, 3.0}) {
    const Spherocylinder rod(aspect);
    for (int k = 0; k < 600; ++k) {
      Pair p = testing::random_pair<3>(random, 1.5 * aspect);
      if (k % 3 == 1) p.o_j = p.o_i;
      const double reference = ternary_segment_distance(p, aspect) - p.r_i - p.r_j;
      REQUIRE(rod.surface_gap(p.separation, p.r_i, p.o_i, p.r_j, p.o_j) == doctest::Approx(reference).epsilon(1e-11).scale(1));
    }
  }
}

TEST_CASE("spherocylinders: side by side, end to end, crossed and T contacts at known distances") {
  const double aspect = 2.5, r = 1, h = r * (aspect - 1);  // half-length 1.5, total length 2 aspect r = 5
  const Spherocylinder rod(aspect);
  const auto up = Eigen::Quaterniond::Identity();
  const auto along_x = testing::rotation_to(Vec<3>::UnitX());
  CHECK(rod.contact_scale(Vec<3>(3, 0, 1), r, up, r, up) == doctest::Approx(1.5).epsilon(1e-15));  // parallel, shifted
  CHECK(rod.contact_scale(Vec<3>(0, 0, 7), r, up, r, up) == doctest::Approx(7 / (2 * aspect * r)).epsilon(1e-15));
  CHECK(rod.contact_scale(Vec<3>(0, 3, 0), r, up, r, along_x) == doctest::Approx(1.5).epsilon(1e-15));  // crossed
  CHECK(rod.contact_scale(Vec<3>(0, 0, 4), r, up, r, along_x) == doctest::Approx(4 / (h + 2 * r)).epsilon(1e-15));  // T
  CHECK(rod.surface_gap(Vec<3>(0, 0, 7), r, up, r, up) == doctest::Approx(2));
  CHECK(rod.surface_gap(Vec<3>(0, 3, 0), r, up, r, along_x) == doctest::Approx(1));
  CHECK_FALSE(rod.overlap(Vec<3>(2, 0, 0), r, up, r, up));  // exactly touching
  CHECK(rod.overlap(Vec<3>(2 - 1e-12, 0, 0), r, up, r, up));
  CHECK(rod.axis(along_x).isApprox(Vec<3>::UnitX(), 1e-15));
  CHECK(rod.bounding_radius(2) == 5);
  // The scaling law.
  testing::RandomPairs random(41);
  for (int k = 0; k < 200; ++k) {
    const Pair p = testing::random_pair<3>(random, 1.5 * aspect);
    const double c = random.uniform(0.3, 3);
    CHECK(rod.contact_scale(c * p.separation, p.r_i, p.o_i, p.r_j, p.o_j) ==
          doctest::Approx(c * rod.contact_scale(p.separation, p.r_i, p.o_i, p.r_j, p.o_j)).epsilon(1e-14));
  }
}

TEST_CASE("spherocylinders: aspect 1 is the sphere") {
  const Spherocylinder rod(1);
  testing::RandomPairs random(43);
  for (int k = 0; k < 1000; ++k) {
    const Vec<3> d = random.uniform(0.5, 3) * random.direction<3>();
    const double r_i = random.uniform(0.5, 1.5), r_j = random.uniform(0.5, 1.5);
    CHECK(rod.contact_scale(d, r_i, random.rotation(), r_j, random.rotation()) ==
          doctest::Approx(d.norm() / (r_i + r_j)).epsilon(1e-15));
  }
}

TEST_CASE("spherocylinders: volume against a grid") {
  for (const double aspect : {1.0, 1.5, 3.0}) {
    const double r = 0.9, h = r * (aspect - 1);
    const int cells = 200;
    const double step_x = 2 * r / cells, step_z = 2 * (h + r) / cells;
    long inside = 0;
    for (int a = 0; a < cells; ++a)
      for (int b = 0; b < cells; ++b)
        for (int c = 0; c < cells; ++c) {
          const double x = -r + (a + 0.5) * step_x, y = -r + (b + 0.5) * step_x, z = -h - r + (c + 0.5) * step_z;
          const double axial = std::max(0.0, std::abs(z) - h);
          inside += x * x + y * y + axial * axial < r * r;
        }
    CHECK(Spherocylinder(aspect).volume(r) == doctest::Approx(inside * step_x * step_x * step_z).epsilon(2e-3));
  }
}
