// Spheres and rigid dimers: every pair rule against the sphere-pair geometry written out directly
// (sphere centres at scale s, a scan over s for the first touching), on random pairs in 2D and 3D,
// near-touching pairs at relative gaps +-1e-9, aspect below and above 1, and the area/volume by a grid.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "shapes/with_shape.hpp"
#include "test_shapes_support.hpp"

using namespace hardpack;
using namespace hardpack::shapes;

namespace {

// The four sphere centres of a dimer at (centre, scale s): written from the definition, not through
// Dimer's offsets.
template <int Dim>
std::array<Vec<Dim>, 2> sphere_centres(const Vec<Dim>& centre, double aspect, double r, const Orientation<Dim>& o,
                                       double s) {
  Vec<Dim> axis;
  if constexpr (Dim == 2)
    axis = Vec<2>(std::cos(o), std::sin(o));
  else
    axis = o.toRotationMatrix().col(2);
  return {centre - s * aspect * r * axis, centre + s * aspect * r * axis};
}

template <int Dim>
bool overlaps_at(const testing::ShapePair<Dim>& p, double aspect, double s) {
  for (const auto& a : sphere_centres<Dim>(Vec<Dim>::Zero(), aspect, p.r_i, p.o_i, s))
    for (const auto& b : sphere_centres<Dim>(p.separation, aspect, p.r_j, p.o_j, s))
      if ((a - b).norm() < s * (p.r_i + p.r_j)) return true;
  return false;
}

template <int Dim>
double smallest_sphere_gap(const testing::ShapePair<Dim>& p, double aspect) {
  double smallest = INFINITY;
  for (const auto& a : sphere_centres<Dim>(Vec<Dim>::Zero(), aspect, p.r_i, p.o_i, 1.0))
    for (const auto& b : sphere_centres<Dim>(p.separation, aspect, p.r_j, p.o_j, 1.0))
      smallest = std::min(smallest, (a - b).norm() - p.r_i - p.r_j);
  return smallest;
}

template <int Dim>
void check_random_dimers(double aspect, int count) {
  const Dimer<Dim> dimer(aspect);
  const bool star_shaped = aspect <= 1;  // one touching scale; else windows of overlap in s
  testing::RandomPairs random(17 + Dim + static_cast<int>(aspect * 100));
  int apart = 0, overlapping = 0, never = 0;
  for (int k = 0; k < count; ++k) {
    const testing::ShapePair<Dim> p = testing::random_pair<Dim>(random, (1 + aspect) * 1.2);
    const double s = dimer.contact_scale(p.separation, p.r_i, p.o_i, p.r_j, p.o_j);
    const bool overlapping_now = overlaps_at(p, aspect, 1.0);
    REQUIRE(dimer.overlap(p.separation, p.r_i, p.o_i, p.r_j, p.o_j) == overlapping_now);
    REQUIRE((s < 1) == overlapping_now);
    // The gap at scale 1, against the sphere pairs directly.
    const double gap = smallest_sphere_gap(p, aspect);
    REQUIRE(dimer.surface_gap(p.separation, p.r_i, p.o_i, p.r_j, p.o_j) == doctest::Approx(gap).epsilon(1e-12).scale(1));
    REQUIRE((gap < 0) == overlapping_now);
    (overlapping_now ? overlapping : apart) += 1;
    if (!std::isfinite(s)) {
      // Never touching again: apart at every scale up to far beyond.
      REQUIRE(!star_shaped);
      for (int step = 0; step <= 256; ++step) REQUIRE_FALSE(overlaps_at(p, aspect, std::pow(1.05, step)));
      ++never;
      continue;
    }
    // s is the next touching: no overlap from the start of the scan (0 when star-shaped, else 1, the
    // current radii) up to just below s; overlap just above it.
    const double scan_from = star_shaped ? 0 : 1;
    for (int step = 1; step <= 64 && s > scan_from; ++step)
      REQUIRE_FALSE(overlaps_at(p, aspect, scan_from + (s * (1 - 1e-9) - scan_from) * step / 64));
    REQUIRE(overlaps_at(p, aspect, s * (1 + 1e-9)));
    // Near-touching: scaled to relative gaps -+1e-9 (by the scaling law s(c d) = c s(d) when star-shaped).
    for (const double relative : {-1e-9, 1e-9}) {
      testing::ShapePair<Dim> near = p;
      near.separation = p.separation * (1 + relative) / s;
      const double s_near = dimer.contact_scale(near.separation, near.r_i, near.o_i, near.r_j, near.o_j);
      const bool overlapping_near = overlaps_at(near, aspect, 1.0);
      REQUIRE(dimer.overlap(near.separation, near.r_i, near.o_i, near.r_j, near.o_j) == overlapping_near);
      REQUIRE((s_near < 1) == overlapping_near);
      if (star_shaped) {
        REQUIRE(s_near == doctest::Approx(1 + relative).epsilon(1e-13));
        REQUIRE(overlapping_near == (relative < 0));
      }
    }
  }
  // Every outcome is exercised.
  CHECK(apart > count / 10);
  CHECK(overlapping > count / 10);
  if (!star_shaped) CHECK(never > 0);
}

// Area (2D) or volume (3D) of the union of the two spheres, by the midpoints of a grid.
template <int Dim>
double grid_volume(double aspect, double r, int cells) {
  const double half_x = r, half_z = r * (1 + aspect), h_x = 2 * half_x / cells, h_z = 2 * half_z / cells;
  long inside = 0;
  const auto in_union = [&](double x, double y, double z) {
    const double c = aspect * r;
    return x * x + y * y + (z - c) * (z - c) < r * r || x * x + y * y + (z + c) * (z + c) < r * r;
  };
  for (int a = 0; a < cells; ++a)
    for (int b = 0; b < cells; ++b) {
      const double x = -half_x + (a + 0.5) * h_x, z = -half_z + (b + 0.5) * h_z;
      if constexpr (Dim == 2) {
        inside += in_union(x, 0, z);
      } else {
        for (int c = 0; c < cells; ++c) inside += in_union(x, -half_x + (c + 0.5) * h_x, z);
      }
    }
  return inside * h_x * h_z * (Dim == 3 ? h_x : 1.0);
}

}  // namespace

TEST_CASE("spheres: contact scale, overlap and gap are the centre distance over the radius sum") {
  const Sphere<3> sphere;
  const Vec<3> d(3, 4, 0);
  const auto q = Eigen::Quaterniond::Identity();
  CHECK(sphere.contact_scale(d, 1, q, 1.5, q) == 2);
  CHECK(sphere.surface_gap(d, 1, q, 1.5, q) == 2.5);
  CHECK_FALSE(sphere.overlap(d, 2, q, 3, q));  // touching is not overlapping
  CHECK(sphere.overlap(d, 2, q, 3.0000001, q));
  CHECK(sphere.volume(1) == doctest::Approx(4 * std::numbers::pi / 3));
  CHECK(Sphere<2>{}.volume(2) == doctest::Approx(4 * std::numbers::pi));
  CHECK(sphere.bounding_radius(0.7) == 0.7);
}

TEST_CASE("dimers: first touching, overlap and gap against the sphere pairs, aspect below and above 1") {
  for (const double aspect : {0.3, 0.5, 1.0, 1.7}) {
    CAPTURE(aspect);
    check_random_dimers<2>(aspect, 2500);
    check_random_dimers<3>(aspect, 2500);
  }
}

TEST_CASE("dimers: end-to-end and side-by-side contact at known distances; the scaling law") {
  const double aspect = 0.5, r = 1;
  const Dimer<2> dimer(aspect);
  // Along the axis the extent is (1 + aspect) r each; across it, r each.
  CHECK(dimer.contact_scale(Vec<2>(6, 0), r, 0.0, r, 0.0) == doctest::Approx(6 / (2 * (1 + aspect))).epsilon(1e-15));
  CHECK(dimer.contact_scale(Vec<2>(0, 5), r, 0.0, r, 0.0) == doctest::Approx(2.5).epsilon(1e-15));
  CHECK(dimer.surface_gap(Vec<2>(0, 5), r, 0.0, r, 0.0) == doctest::Approx(3));
  const Dimer<3> dimer3(0.8);
  testing::RandomPairs random(5);
  for (int k = 0; k < 200; ++k) {
    const Vec<3> d = random.uniform(1, 4) * random.direction<3>();
    const auto o_i = random.rotation(), o_j = random.rotation();
    const double c = random.uniform(0.5, 2);
    CHECK(dimer3.contact_scale(c * d, 1, o_i, 0.8, o_j) ==
          doctest::Approx(c * dimer3.contact_scale(d, 1, o_i, 0.8, o_j)).epsilon(1e-14));
  }
}

TEST_CASE("dimers with aspect > 1: two dumbbells crossed through each other's gap never touch as they grow") {
  const Dimer<2> dimer(2);  // spheres of radius 1 at -/+2: centre distance 4, gap 2
  // Concentric and crossed: the nearest spheres are 2 sqrt 2 apart at every scale.
  CHECK(dimer.contact_scale(Vec<2>(0, 0), 1, 0.0, 1, std::numbers::pi / 2) == INFINITY);
  CHECK_FALSE(dimer.overlap(Vec<2>(0, 0), 1, 0.0, 1, std::numbers::pi / 2));
  CHECK(dimer.surface_gap(Vec<2>(0, 0), 1, 0.0, 1, std::numbers::pi / 2) == doctest::Approx(2 * std::sqrt(2.0) - 2));
}

TEST_CASE("dimers and spheres: bounding radius holds every surface point; volume against a grid") {
  for (const double aspect : {0.5, 1.0, 2.0}) {
    CAPTURE(aspect);
    CHECK(Dimer<2>(aspect).volume(1.3) == doctest::Approx(grid_volume<2>(aspect, 1.3, 2000)).epsilon(1e-4));
    CHECK(Dimer<3>(aspect).volume(1.3) == doctest::Approx(grid_volume<3>(aspect, 1.3, 200)).epsilon(3e-3));
    CHECK(Dimer<3>(aspect).bounding_radius(1.3) == doctest::Approx(1.3 * (1 + aspect)));
  }
}

TEST_CASE("with_shape dispatches on the kind and refuses shapes of the other dimension") {
  CHECK(with_shape<2>(ParticleShape{}, [](const auto& shape) { return shape.bounding_radius(1); }) == 1);
  CHECK(with_shape<3>({ShapeKind::dimer, 0.5}, [](const auto& shape) { return shape.bounding_radius(1); }) == 1.5);
  CHECK(with_shape<3>({ShapeKind::spherocylinder, 2}, [](const auto& shape) { return shape.bounding_radius(1); }) == 2);
  CHECK(with_shape<2>({ShapeKind::ellipse, 3}, [](const auto& shape) { return shape.bounding_radius(1); }) == 3);
  CHECK_THROWS_AS(with_shape<3>({ShapeKind::ellipse, 3}, [](const auto&) { return 0; }), std::invalid_argument);
  CHECK_THROWS_AS(with_shape<2>({ShapeKind::spherocylinder, 2}, [](const auto&) { return 0; }), std::invalid_argument);
}
