// MC growth of ellipses, spherocylinders and dimers: no overlap in any output packing by checks written
// here (exact sphere pairs for dimers; dense sampling of the surfaces, refined, for ellipses and
// spherocylinders), the growth exact (the closest pair touches), unit quaternions, determinism from
// the seed, and aspect -> 1 reproducing the sphere packing fraction of the same protocol.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/packing.hpp"
#include "mc/run_mc_growth.hpp"
#include "scene/scene.hpp"
#include "support/bit_identical.hpp"

using namespace hardpack;

namespace {

constexpr double kPi = std::numbers::pi;

Scene shape_scene(int dimension, std::size_t count, ShapeKind kind, double aspect, std::uint64_t iterations,
                  std::uint64_t seed = 1) {
  Scene scene;
  scene.dimension = dimension;
  scene.count = count;
  scene.protocol = Scene::ProtocolKind::mc;
  scene.mc.iterations = iterations;
  scene.shape = {kind, aspect};
  scene.seed = seed;
  if (dimension == 2) {
    scene.distribution.kind = SizeDistribution::Kind::bidisperse;
    scene.distribution.ratio = 1.4;
  }
  return scene;
}

// ---- The test's own geometry: nothing from lib/shapes or lib/mc. ----

using Point = std::array<double, 3>;

double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Point plus(const Point& a, const Point& b, double t = 1) { return {a[0] + t * b[0], a[1] + t * b[1], a[2] + t * b[2]}; }

// x_j - x_i through the nearest image (the boxes here are many particles wide).
Point separation(const Packing& p, std::size_t i, std::size_t j) {
  Point d{0, 0, 0};
  for (int a = 0; a < p.dimension; ++a) {
    double x = p.positions[j * p.dimension + a] - p.positions[i * p.dimension + a];
    x -= p.box[a] * std::round(x / p.box[a]);
    d[a] = x;
  }
  return d;
}

// The body long axis in the lab frame: (cos t, sin t) in 2D, R(q) e_z in 3D (q = w, x, y, z).
Point long_axis(const Packing& p, std::size_t i) {
  if (p.dimension == 2) return {std::cos(p.orientations[i]), std::sin(p.orientations[i]), 0};
  const double* q = p.orientations.data() + 4 * i;
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
}

// Golden-section minimum of f on [lo, hi] (f unimodal there).
double golden_minimum(const std::function<double(double)>& f, double lo, double hi) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = lo, b = hi, c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
  for (int k = 0; k < 80; ++k) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
    }
  }
  return std::min(fc, fd);
}

// Dense samples, then golden-section refinement around the best few: the minimum of f over [lo, hi].
double sampled_minimum(const std::function<double(double)>& f, double lo, double hi, int samples) {
  std::vector<std::pair<double, int>> values;
  for (int k = 0; k <= samples; ++k) values.push_back({f(lo + (hi - lo) * k / samples), k});
  std::partial_sort(values.begin(), values.begin() + 3, values.end());
  double best = values[0].first;
  const double step = (hi - lo) / samples;
  for (int n = 0; n < 3; ++n) {
    const double t = lo + step * values[n].second;
    best = std::min(best, golden_minimum(f, std::max(lo, t - step), std::min(hi, t + step)));
  }
  return best;
}

// Ellipses: min over the boundary of i of j's implicit function (x'/a)^2 + (y'/b)^2, taken to the
// power 1/2 so that it is a scale along j's rays: below 1 means a point of i lies inside j. The
// relative overlap is 1 minus the smaller of the two directions.
double ellipse_pair_measure(const Packing& p, std::size_t i, std::size_t j) {
  const auto inside_measure = [&](std::size_t from, std::size_t to, const Point& d_to) {
    const double a_f = p.shape.aspect * p.radii[from], b_f = p.radii[from];
    const double a_t = p.shape.aspect * p.radii[to], b_t = p.radii[to];
    const Point u_f = long_axis(p, from), u_t = long_axis(p, to);
    const auto f = [&](double t) {
      // A boundary point of `from`, relative to `to`'s centre, in `to`'s body frame.
      const Point v_f{-u_f[1], u_f[0], 0};
      Point x = plus(plus(Point{-d_to[0], -d_to[1], 0}, u_f, a_f * std::cos(t)), v_f, b_f * std::sin(t));
      const double along = x[0] * u_t[0] + x[1] * u_t[1], across = -x[0] * u_t[1] + x[1] * u_t[0];
      return std::sqrt(along * along / (a_t * a_t) + across * across / (b_t * b_t));
    };
    return sampled_minimum(f, 0, 2 * kPi, 720);
  };
  const Point d = separation(p, i, j);
  return std::min(inside_measure(i, j, d), inside_measure(j, i, Point{-d[0], -d[1], 0}));
}

// Spherocylinders: the distance of the two axis segments, by sampling one segment and minimising the
// distance to the other (a point-segment distance is exact), over (r_i + r_j): 1 touching, < 1 overlap.
double spherocylinder_pair_measure(const Packing& p, std::size_t i, std::size_t j) {
  const Point d = separation(p, i, j), u_i = long_axis(p, i), u_j = long_axis(p, j);
  const double h_i = (p.shape.aspect - 1) * p.radii[i], h_j = (p.shape.aspect - 1) * p.radii[j];
  const auto distance_to_j = [&](double t) {
    const Point x = plus(Point{-d[0], -d[1], -d[2]}, u_i, t);  // point of i's axis relative to j's centre
    const double s = std::clamp(dot(x, u_j), -h_j, h_j);
    const Point r = plus(x, u_j, -s);
    return std::sqrt(dot(r, r));
  };
  const double distance = h_i > 0 ? sampled_minimum(distance_to_j, -h_i, h_i, 400) : distance_to_j(0);
  return distance / (p.radii[i] + p.radii[j]);
}

// Dimers: the closest of the four sphere pairs, exactly, over (r_i + r_j).
double dimer_pair_measure(const Packing& p, std::size_t i, std::size_t j) {
  const Point d = separation(p, i, j), u_i = long_axis(p, i), u_j = long_axis(p, j);
  const double c_i = p.shape.aspect * p.radii[i], c_j = p.shape.aspect * p.radii[j];
  double closest = std::numeric_limits<double>::infinity();
  for (double s : {-1.0, 1.0})
    for (double t : {-1.0, 1.0}) {
      const Point r = plus(plus(d, u_j, t * c_j), u_i, -s * c_i);
      closest = std::min(closest, std::sqrt(dot(r, r)));
    }
  return closest / (p.radii[i] + p.radii[j]);
}

double bounding_radius(const Packing& p, std::size_t i) {
  const double a = p.shape.aspect, r = p.radii[i];
  return p.shape.kind == ShapeKind::dimer ? r * (1 + a) : r * a;
}

// The smallest pair measure over pairs whose bounding circles or spheres meet (1: touching).
double smallest_pair_measure(const Packing& p) {
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const Point d = separation(p, i, j);
      if (std::sqrt(dot(d, d)) > bounding_radius(p, i) + bounding_radius(p, j)) continue;
      const double measure = p.shape.kind == ShapeKind::dimer      ? dimer_pair_measure(p, i, j)
                             : p.shape.kind == ShapeKind::ellipse ? ellipse_pair_measure(p, i, j)
                                                                  : spherocylinder_pair_measure(p, i, j);
      smallest = std::min(smallest, measure);
    }
  return smallest;
}

void check_no_overlap_and_touching(const McResult& result, double tolerance) {
  const double smallest = smallest_pair_measure(result.packing);
  MESSAGE(std::string(shape_kind_name(result.packing.shape.kind)) << " aspect " << result.packing.shape.aspect << ", "
                                                     << result.packing.dimension << "D N = " << result.packing.size()
                                                     << ": phi " << result.packing.packing_fraction()
                                                     << ", closest pair measure - 1 = " << smallest - 1);
  CHECK(smallest > 1 - tolerance);  // no overlap
  CHECK(smallest < 1 + tolerance);  // the closest pair touches: the growth is exact
}

}  // namespace

TEST_CASE("no overlap in the output and the closest pair touching, by the test's own geometry") {
  SUBCASE("dimers, exact sphere pairs: 2D aspect 0.5 and 1.5, 3D aspect 0.8") {
    check_no_overlap_and_touching(run_mc_growth(shape_scene(2, 150, ShapeKind::dimer, 0.5, 300)), 1e-12);
    check_no_overlap_and_touching(run_mc_growth(shape_scene(2, 150, ShapeKind::dimer, 1.5, 300)), 1e-12);
    check_no_overlap_and_touching(run_mc_growth(shape_scene(3, 150, ShapeKind::dimer, 0.8, 200)), 1e-12);
  }
  SUBCASE("ellipses 2D bidisperse, aspect 1.5 and 3: sampled boundaries") {
    check_no_overlap_and_touching(run_mc_growth(shape_scene(2, 150, ShapeKind::ellipse, 1.5, 300)), 1e-9);
    check_no_overlap_and_touching(run_mc_growth(shape_scene(2, 100, ShapeKind::ellipse, 3.0, 300)), 1e-9);
  }
  SUBCASE("spherocylinders 3D, aspect 1.4 and 2.5: sampled axes") {
    check_no_overlap_and_touching(run_mc_growth(shape_scene(3, 150, ShapeKind::spherocylinder, 1.4, 200)), 1e-9);
    check_no_overlap_and_touching(run_mc_growth(shape_scene(3, 100, ShapeKind::spherocylinder, 2.5, 200)), 1e-9);
  }
}

TEST_CASE("orientations: uniform at the start, moved by the rotations, quaternions of unit norm") {
  const McResult rods = run_mc_growth(shape_scene(3, 200, ShapeKind::spherocylinder, 2.0, 100));
  REQUIRE(rods.packing.orientations.size() == 4 * 200);
  double largest_error = 0, mean_z = 0;
  for (std::size_t i = 0; i < 200; ++i) {
    const double* q = rods.packing.orientations.data() + 4 * i;
    largest_error = std::max(largest_error, std::abs(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) - 1));
    mean_z += std::abs(long_axis(rods.packing, i)[2]) / 200;
  }
  CHECK(largest_error < 1e-15);
  // Isotropic axes: <|u_z|> = 1/2 (standard deviation of the mean 0.29 / sqrt(200) = 0.02).
  CHECK(mean_z == doctest::Approx(0.5).epsilon(0.15));
  CHECK(rods.rotation_acceptance > 0.05);
  CHECK(rods.rotation_acceptance < 0.95);
  CHECK(rods.rotation_step != McOptions{}.initial_rotation_step);
  const McResult spheres = run_mc_growth(shape_scene(3, 50, ShapeKind::sphere, 1, 10));
  CHECK(spheres.packing.orientations.empty());
  CHECK(std::isnan(spheres.rotation_acceptance));
}

TEST_CASE("same scene and seed: the same packing bit for bit; another seed differs") {
  for (const Scene& scene : {shape_scene(2, 60, ShapeKind::ellipse, 1.5, 100), shape_scene(3, 60, ShapeKind::dimer, 1.0, 100)}) {
    const McResult first = run_mc_growth(scene), again = run_mc_growth(scene);
    CHECK(testing::bit_identical(first.packing.positions, again.packing.positions));
    CHECK(testing::bit_identical(first.packing.orientations, again.packing.orientations));
    CHECK(testing::bit_identical(first.packing.radii, again.packing.radii));
    Scene other = scene;
    other.seed = 2;
    CHECK(run_mc_growth(other).packing.orientations != first.packing.orientations);
  }
}

TEST_CASE("aspect 1 + 1e-6: ellipses and spherocylinders reproduce the sphere packing fraction of the same protocol") {
  // Several seeds each; the means must agree within three standard errors of their difference.
  const auto mean_and_error = [](const Scene& base, int seeds) {
    double sum = 0, squares = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      Scene scene = base;
      scene.seed = seed;
      const double phi = run_mc_growth(scene).packing.packing_fraction();
      sum += phi, squares += phi * phi;
    }
    const double mean = sum / seeds;
    return std::pair{mean, std::sqrt(std::max(squares / seeds - mean * mean, 0.0) / (seeds - 1))};
  };
  const auto compare = [&](int dimension, ShapeKind kind, std::size_t count, std::uint64_t iterations) {
    const auto [sphere, sphere_error] = mean_and_error(shape_scene(dimension, count, ShapeKind::sphere, 1, iterations), 4);
    const auto [shape, shape_error] = mean_and_error(shape_scene(dimension, count, kind, 1 + 1e-6, iterations), 4);
    MESSAGE(dimension << "D N = " << count << ", " << iterations << " iterations: spheres phi " << sphere << " +- "
                      << sphere_error << ", " << std::string(shape_kind_name(kind)) << " aspect 1 + 1e-6 phi " << shape << " +- "
                      << shape_error);
    CHECK(std::abs(shape - sphere) < 3 * std::hypot(sphere_error, shape_error) + 2e-3);
  };
  compare(2, ShapeKind::ellipse, 100, 1500);
  compare(3, ShapeKind::spherocylinder, 100, 1000);
}
