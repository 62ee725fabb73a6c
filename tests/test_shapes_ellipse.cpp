// Ellipses: the Perram-Wertheim contact scale against an independent rule (the largest d.n / (h_i(n) +
// h_j(n)) over directions n, h the support function, by golden section), the surface gap against a
// dense sampling of both boundaries refined by golden sections, on random and near-touching pairs
// (relative gaps -+1e-9); side-by-side and end-to-end contacts; nearly circular ellipses against the
// disks; the area on a grid.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "shapes/ellipse.hpp"
#include "shapes/sphere.hpp"
#include "test_shapes_support.hpp"

using namespace hardpack;
using namespace hardpack::shapes;

namespace {

using Pair = testing::ShapePair<2>;
constexpr double kPi = std::numbers::pi;

// Semi-axes aspect r along (cos o, sin o) and r across, from the definition.
Vec<2> boundary_point(double aspect, double r, double o, double phi) {
  const Vec<2> u(std::cos(o), std::sin(o)), v(-std::sin(o), std::cos(o));
  return aspect * r * std::cos(phi) * u + r * std::sin(phi) * v;
}
double support(double aspect, double r, double o, const Vec<2>& n) {
  const Vec<2> u(std::cos(o), std::sin(o)), v(-std::sin(o), std::cos(o));
  return std::hypot(aspect * r * n.dot(u), r * n.dot(v));
}

// Golden-section maximum of a function unimodal on [low, high].
template <class F>
double golden_maximum(F&& f, double low, double high, double tolerance) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = high - g * (high - low), b = low + g * (high - low), fa = f(a), fb = f(b);
  while (high - low > tolerance) {
    if (fa > fb) high = b, b = a, fb = fa, a = high - g * (high - low), fa = f(a);
    else low = a, a = b, fa = fb, b = low + g * (high - low), fb = f(b);
  }
  return std::max(fa, fb);
}

// The scaled ellipses touch when the ray along d leaves the Minkowski difference, whose support
// function is h_i + h_j: s = max_n d.n / (h_i(n) + h_j(n)), quasi-concave on the half circle around d.
double support_scale(const Pair& p, double aspect) {
  const double centre = std::atan2(p.separation[1], p.separation[0]);
  return golden_maximum(
      [&](double angle) {
        const Vec<2> n(std::cos(angle), std::sin(angle));
        return p.separation.dot(n) / (support(aspect, p.r_i, p.o_i, n) + support(aspect, p.r_j, p.o_j, n));
      },
      centre - kPi / 2, centre + kPi / 2, 1e-13);
}

// Smallest distance between the boundaries: a 96-point scan on each, then golden sections around the best.
double sampled_distance(const Pair& p, double aspect) {
  const auto to_j = [&](const Vec<2>& x) {
    const auto f = [&](double phi) { return -(p.separation + boundary_point(aspect, p.r_j, p.o_j, phi) - x).norm(); };
    double best = 0, best_value = -INFINITY;
    for (int k = 0; k < 96; ++k)
      if (f(2 * kPi * k / 96) > best_value) best_value = f(2 * kPi * k / 96), best = 2 * kPi * k / 96;
    return -golden_maximum(f, best - 2 * kPi / 96, best + 2 * kPi / 96, 1e-12);
  };
  const auto f = [&](double phi) { return -to_j(boundary_point(aspect, p.r_i, p.o_i, phi)); };
  double best = 0, best_value = -INFINITY;
  for (int k = 0; k < 96; ++k)
    if (f(2 * kPi * k / 96) > best_value) best_value = f(2 * kPi * k / 96), best = 2 * kPi * k / 96;
  return -golden_maximum(f, best - 2 * kPi / 96, best + 2 * kPi / 96, 1e-12);
}

}  // namespace

TEST_CASE("ellipses: the Perram-Wertheim scale and overlap against the support-function rule") {
  testing::RandomPairs random(53);
  int overlapping = 0, count = 0;
  for (const double aspect : {1.0, 1.1, 1.5, 2.0, 3.0, 5.0}) {
    CAPTURE(aspect);
    const Ellipse ellipse(aspect);
    for (int k = 0; k < 5000; ++k) {
      Pair p = testing::random_pair<2>(random, 1.5 * aspect);
      if (k % 4 == 1) p.o_j = p.o_i;             // parallel
      if (k % 4 == 2) p.o_j = p.o_i + kPi / 2;   // crossed
      CAPTURE(k);
      const double s = ellipse.contact_scale(p.separation, p.r_i, p.o_i, p.r_j, p.o_j);
      const double reference = support_scale(p, aspect);
      REQUIRE(s == doctest::Approx(reference).epsilon(1e-12));
      if (std::abs(reference - 1) > 1e-12)
        REQUIRE(ellipse.overlap(p.separation, p.r_i, p.o_i, p.r_j, p.o_j) == (reference < 1));
      overlapping += s < 1;
      ++count;
      for (const double relative : {-1e-9, 1e-9}) {
        Pair near = p;
        near.separation = p.separation * (1 + relative) / s;
        REQUIRE(ellipse.overlap(near.separation, near.r_i, near.o_i, near.r_j, near.o_j) == (relative < 0));
        REQUIRE((support_scale(near, aspect) < 1) == (relative < 0));
      }
    }
  }
  CHECK(overlapping > count / 10);
  CHECK(overlapping < count * 9 / 10);
}

TEST_CASE("ellipses: the surface gap against sampled boundaries; negative when overlapping") {
  testing::RandomPairs random(59);
  for (const double aspect : {1.0, 1.5, 3.0}) {
    CAPTURE(aspect);
    const Ellipse ellipse(aspect);
    for (int k = 0; k < 400; ++k) {
      const Pair p = testing::random_pair<2>(random, 1.5 * aspect);
      const double gap = ellipse.surface_gap(p.separation, p.r_i, p.o_i, p.r_j, p.o_j);
      const double s = ellipse.contact_scale(p.separation, p.r_i, p.o_i, p.r_j, p.o_j);
      if (s <= 1) {
        REQUIRE(gap <= 0);
        continue;
      }
      REQUIRE(gap == doctest::Approx(sampled_distance(p, aspect)).epsilon(1e-9).scale(1));
      // Near touching the gap is small and positive, and scales with the relative gap.
      Pair near = p;
      near.separation = p.separation * (1 + 1e-6) / s;
      const double near_gap = ellipse.surface_gap(near.separation, near.r_i, near.o_i, near.r_j, near.o_j);
      REQUIRE(near_gap > 0);
      REQUIRE(near_gap == doctest::Approx(sampled_distance(near, aspect)).epsilon(1e-9).scale(1));
    }
  }
}

TEST_CASE("ellipses: side by side, end to end and T contacts at known distances") {
  const double aspect = 2.5, r = 1;
  const Ellipse ellipse(aspect);
  CHECK(ellipse.contact_scale(Vec<2>(0, 3), r, 0, r, 0) == doctest::Approx(1.5).epsilon(1e-15));
  CHECK(ellipse.contact_scale(Vec<2>(7, 0), r, 0, r, 0) == doctest::Approx(7 / (2 * aspect)).epsilon(1e-15));
  CHECK(ellipse.contact_scale(Vec<2>(7, 0), r, 0, r, kPi / 2) == doctest::Approx(7 / (aspect + 1)).epsilon(1e-15));
  CHECK(ellipse.surface_gap(Vec<2>(0, 3), r, 0, r, 0) == doctest::Approx(1).epsilon(1e-12));
  CHECK(ellipse.surface_gap(Vec<2>(7, 0), r, 0, r, 0) == doctest::Approx(2).epsilon(1e-12));
  CHECK(ellipse.surface_gap(Vec<2>(7, 0), r, 0, r, kPi / 2) == doctest::Approx(3.5).epsilon(1e-12));
  CHECK_FALSE(ellipse.overlap(Vec<2>(5, 0), r, 0, r, 0));  // exactly touching end to end
  CHECK(ellipse.overlap(Vec<2>(5 - 1e-12, 0), r, 0, r, 0));
  CHECK(ellipse.overlap(Vec<2>(0, 2 - 1e-12), r, 0, r, 0));
  CHECK(ellipse.axis(kPi / 2).isApprox(Vec<2>(0, 1)));
  CHECK(ellipse.contact_scale(Vec<2>(0, 0), r, 0, r, 1) == 0);  // coincident centres
  CHECK(ellipse.surface_gap(Vec<2>(0, 0), r, 0, r, 1) == -2 * r);
  CHECK(ellipse.bounding_radius(2) == 5);
  testing::RandomPairs random(61);
  for (int k = 0; k < 200; ++k) {
    const Pair p = testing::random_pair<2>(random, 1.5 * aspect);
    const double c = random.uniform(0.3, 3);
    CHECK(ellipse.contact_scale(c * p.separation, p.r_i, p.o_i, p.r_j, p.o_j) ==
          doctest::Approx(c * ellipse.contact_scale(p.separation, p.r_i, p.o_i, p.r_j, p.o_j)).epsilon(1e-14));
  }
}

TEST_CASE("ellipses: aspect 1 is the disk; aspect 1 + 1e-9 lies between the inscribed and circumscribed disks") {
  testing::RandomPairs random(67);
  const Sphere<2> disk;
  for (const double aspect : {1.0, 1 + 1e-9}) {
    const Ellipse ellipse(aspect);
    int compared = 0;
    for (int k = 0; k < 3000; ++k) {
      const Vec<2> d = random.uniform(0.5, 3) * random.direction<2>();
      const double r_i = random.uniform(0.5, 1.5), r_j = random.uniform(0.5, 1.5), o_i = random.angle(),
                   o_j = random.angle();
      const double s = ellipse.contact_scale(d, r_i, o_i, r_j, o_j), s_disk = disk.contact_scale(d, r_i, o_i, r_j, o_j);
      if (aspect == 1) {
        REQUIRE(s == doctest::Approx(s_disk).epsilon(1e-14));
      } else {
        REQUIRE(s <= s_disk * (1 + 1e-14));
        REQUIRE(s >= s_disk / aspect * (1 - 1e-14));
      }
      // The overlap test agrees with the disks' wherever the disk gap exceeds the aspect's 1e-9.
      if (std::abs(s_disk - 1) > 2e-9) {
        REQUIRE(ellipse.overlap(d, r_i, o_i, r_j, o_j) == disk.overlap(d, r_i, o_i, r_j, o_j));
        ++compared;
      }
      const Vec<2> near = d * (1 + 3e-9) / s_disk;  // disks apart by 3e-9: the ellipses too
      REQUIRE_FALSE(ellipse.overlap(near, r_i, o_i, r_j, o_j));
      REQUIRE(ellipse.overlap(d * (1 - 1e-9) / s_disk, r_i, o_i, r_j, o_j));
    }
    CHECK(compared > 2900);
  }
}

TEST_CASE("ellipses: area against a grid") {
  for (const double aspect : {1.0, 1.5, 4.0}) {
    const double r = 0.7, a = aspect * r;
    const int cells = 2000;
    long inside = 0;
    for (int i = 0; i < cells; ++i)
      for (int j = 0; j < cells; ++j) {
        const double x = -a + (i + 0.5) * 2 * a / cells, y = -r + (j + 0.5) * 2 * r / cells;
        inside += (x / a) * (x / a) + (y / r) * (y / r) < 1;
      }
    CHECK(Ellipse(aspect).volume(r) == doctest::Approx(inside * (2 * a / cells) * (2 * r / cells)).epsilon(1e-4));
  }
}
