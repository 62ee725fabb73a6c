// MC growth: never an overlap, exact growth to contact, monotone packing fraction, determinism, and
// packing fractions in the ranges known for random packings, all checked by brute force over pairs.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <boost/random/uniform_real_distribution.hpp>

#include "core/random.hpp"
#include "mc/mc_growth.hpp"
#include "mc/run_mc_growth.hpp"
#include "scene/scene.hpp"
#include "support/brute_force_overlap.hpp"

using namespace hardpack;

namespace {

// A touching pair's relative gap is zero up to the round-off of computing it (about 10 ulp).
constexpr double kTouching = 2e-15;

// ... plus that of this test's own separations, x_j + shift - x_i, formed in another order than the
// engine's (x_j - x_i) + shift: a few ulp of the box length, relative to the smallest contact.
double touching_tolerance(const Packing& packing) {
  const double box = *std::max_element(packing.box.begin(), packing.box.end());
  const double smallest_contact = 2 * *std::min_element(packing.radii.begin(), packing.radii.end());
  return kTouching + 4 * std::numeric_limits<double>::epsilon() * box / smallest_contact;
}

// Smallest relative gap over every pair and every periodic image, self images included: in the
// small boxes used here a pair can meet through an image that is not the nearest.
double smallest_gap_all_images(const Packing& packing) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& pair : testing::pairs_below(packing, 1e-6)) smallest = std::min(smallest, pair.gap);
  return smallest;
}

std::vector<double> uniform_points(const std::vector<double>& box, std::size_t count, std::uint64_t seed) {
  RandomEngine engine = make_engine(seed, RandomStream::positions);
  std::vector<double> points(count * box.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    points[k] = boost::random::uniform_real_distribution<double>(0.0, box[k % box.size()])(engine);
  return points;
}

Scene mc_scene(int dimension, std::size_t count, std::uint64_t iterations) {
  Scene scene;
  scene.dimension = dimension;
  scene.count = count;
  scene.protocol = Scene::ProtocolKind::mc;
  scene.mc.iterations = iterations;
  return scene;
}

Scene bidisperse(Scene scene) {
  scene.distribution.kind = SizeDistribution::Kind::bidisperse;
  scene.distribution.ratio = 1.4;
  return scene;
}

// Every iteration of a small run: no overlap, some pair exactly in contact, phi never decreasing.
void check_every_iteration(int dimension, const std::vector<double>& radii, std::uint64_t iterations,
                           std::uint64_t seed = 7) {
  const std::vector<double> box(dimension, 1.0);
  McGrowth growth(dimension, box, radii, uniform_points(box, radii.size(), seed));
  RandomEngine engine = make_engine(seed, RandomStream::monte_carlo);
  double previous = growth.packing().packing_fraction();
  CHECK(std::abs(smallest_gap_all_images(growth.packing())) < touching_tolerance(growth.packing()));
  for (std::uint64_t k = 0; k < iterations; ++k) {
    growth.iterate(engine);
    const Packing packing = growth.packing();
    REQUIRE(std::abs(smallest_gap_all_images(packing)) < touching_tolerance(packing));
    REQUIRE(packing.packing_fraction() >= previous);
    previous = packing.packing_fraction();
    for (std::size_t i = 0; i < packing.size(); ++i)
      REQUIRE(packing.radii[i] / packing.radii[0] == doctest::Approx(radii[i] / radii[0]).epsilon(1e-15));
  }
  MESSAGE(dimension << "D, N = " << radii.size() << ": phi = " << previous << " after " << iterations
                    << " iterations");
}

}  // namespace

TEST_CASE("every iteration: no overlap, the closest pair touches, phi does not decrease") {
  SUBCASE("2D bidisperse, N = 16") {
    std::vector<double> radii(16, 0.5);
    std::fill(radii.begin() + 8, radii.end(), 0.7);
    check_every_iteration(2, radii, 3000);
  }
  SUBCASE("3D polydisperse, N = 12") {
    std::vector<double> radii;
    for (int i = 0; i < 12; ++i) radii.push_back(1.0 + 0.15 * i);
    check_every_iteration(3, radii, 3000);
  }
  SUBCASE("2D, N = 3: pairs meet through several images") { check_every_iteration(2, {1.0, 1.0, 1.3}, 3000); }
  SUBCASE("2D bidisperse, N = 200, and 3D, N = 100: many cells, rebuilt as the radii grow") {
    std::vector<double> radii(200, 1.0);
    std::fill(radii.begin() + 100, radii.end(), 1.4);
    check_every_iteration(2, radii, 300);
    check_every_iteration(3, std::vector<double>(100, 1.0), 300);
  }
  SUBCASE("2D bidisperse, N = 6, ten starts: jammed to round-off, where contacts tie") {
    for (std::uint64_t seed = 1; seed <= 10; ++seed)
      check_every_iteration(2, {1, 1, 1, 1.4, 1.4, 1.4}, 10000, seed);
  }
}

TEST_CASE("one particle grows until it touches its own image") {
  // Exact: the diameter becomes the shortest box length.
  McGrowth disk(2, {1.0, 1.5}, {0.2}, {0.3, 0.4});
  CHECK(disk.packing().radii[0] == doctest::Approx(0.5).epsilon(1e-15));
  McGrowth sphere(3, {2.0, 2.0, 2.0}, {3.0}, {0.5, 1.5, 1.0});
  RandomEngine engine = make_engine(1, RandomStream::monte_carlo);
  sphere.run(engine);
  CHECK(sphere.packing().radii[0] == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(sphere.packing_fraction() == doctest::Approx(std::numbers::pi / 6).epsilon(1e-14));
}

TEST_CASE("invalid input is rejected") {
  CHECK_THROWS_AS(McGrowth(2, {1.0, 1.0}, {0.5, 0.5}, {0.2, 0.2, 0.2, 0.2}), std::invalid_argument);
  CHECK_THROWS_AS(McGrowth(4, {1.0, 1.0, 1.0, 1.0}, {0.5}, {0.1, 0.1, 0.1, 0.1}), std::invalid_argument);
  CHECK_THROWS_AS(McGrowth(2, {1.0, 1.0}, {0.5, 0.5}, {0.2, 0.2, 0.4}), std::invalid_argument);
  CHECK_THROWS_AS(McGrowth(2, {1.0, 1.0}, {0.5, -0.5}, {0.2, 0.2, 0.4, 0.4}), std::invalid_argument);
}

TEST_CASE("same scene and trial index: the same packing, bit for bit; another trial differs") {
  const Scene scene = bidisperse(mc_scene(2, 50, 200));
  const McResult first = run_mc_growth(scene, 3);
  const McResult again = run_mc_growth(scene, 3);
  CHECK(first.packing.positions == again.packing.positions);
  CHECK(first.packing.radii == again.packing.radii);
  CHECK(first.iterations == 200);
  const McResult other = run_mc_growth(scene, 4);
  CHECK(other.packing.positions != first.packing.positions);
}

TEST_CASE("tolerance stops the run once the radii stop growing, at the jammed packing") {
  Scene scene = bidisperse(mc_scene(2, 6, 100000));
  scene.mc.tolerance = 1e-12;
  Scene full = scene;
  full.mc.tolerance = 0;
  for (std::uint64_t trial = 0; trial < 3; ++trial) {
    const McResult stopped = run_mc_growth(scene, trial);
    CHECK(stopped.iterations < 100000);
    // Later iterations of the same trajectory no longer grow the radii: the packing is jammed.
    const double phi = stopped.packing.packing_fraction();
    CHECK(phi == doctest::Approx(run_mc_growth(full, trial).packing.packing_fraction()).epsilon(1e-9));
  }
}

TEST_CASE("six bidisperse disks (3 small, 3 large, ratio 1.4) jam in a tiny periodic square") {
  const Scene scene = bidisperse(mc_scene(2, 6, 10000));
  double lowest = 1, highest = 0, sum = 0;
  constexpr int trials = 20;
  for (int trial = 0; trial < trials; ++trial) {
    const McResult result = run_mc_growth(scene, trial);
    REQUIRE(smallest_gap_all_images(result.packing) > -kTouching);
    const double phi = result.packing.packing_fraction();
    lowest = std::min(lowest, phi);
    highest = std::max(highest, phi);
    sum += phi;
  }
  MESSAGE("N = 6 bidisperse disks, N_I = 1e4: phi mean " << sum / trials << ", range " << lowest << " .. "
                                                         << highest);
  // Jammed disk packings of a few particles: well above the fluid, below hexagonal packing.
  CHECK(lowest > 0.6);
  CHECK(highest < std::numbers::pi / (2 * std::sqrt(3.0)));
}

TEST_CASE("2D bidisperse N = 100 (ratio 1.4) approaches random close packing") {
  const McResult result = run_mc_growth(bidisperse(mc_scene(2, 100, 10000)));
  const double phi = result.packing.packing_fraction();
  MESSAGE("2D bidisperse N = 100, N_I = 1e4: phi = " << phi << ", acceptance " << result.acceptance);
  CHECK(testing::smallest_relative_gap(result.packing) > -kTouching);
  // Jamming of the 50/50 1:1.4 mixture is at phi ~ 0.84.
  CHECK(phi > 0.80);
  CHECK(phi < 0.86);
}

TEST_CASE("3D monodisperse N = 500: no overlap, phi rises towards random close packing") {
  Scene scene = mc_scene(3, 500, 1000);
  const McResult early = run_mc_growth(scene);
  scene.mc.iterations = 30000;
  const McResult late = run_mc_growth(scene);
  MESSAGE("3D N = 500: phi = " << early.packing.packing_fraction() << " after 1e3 iterations, "
                               << late.packing.packing_fraction() << " after 3e4");
  CHECK(testing::smallest_relative_gap(late.packing) > -kTouching);
  CHECK(testing::smallest_relative_gap(late.packing) < kTouching);
  CHECK(late.packing.packing_fraction() > early.packing.packing_fraction());
  // The same trajectory, longer: by 3e4 iterations a random packing between the freezing point and
  // random close packing (~0.64).
  CHECK(late.packing.packing_fraction() > 0.6);
  CHECK(late.packing.packing_fraction() < 0.65);
}
