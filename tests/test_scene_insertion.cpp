// Random insertion inside walls and containers, checked independently: no overlap (all pairs, brute
// force, minimum image written here along the periodic axes only), no particle through a wall (the
// walls' equations written here), every particle placed, uniform along a walled axis, reproducible;
// and the box and packing fraction a container's scene implies.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "scene/initial_conditions.hpp"
#include "scene/scene.hpp"

using hardpack::Scene;
using nlohmann::json;

namespace {

struct Start {
  std::vector<double> radii, box, positions;
};

Start start_of(const Scene& scene) {
  Start s;
  s.radii = hardpack::make_relative_radii(scene);
  s.box = hardpack::box_lengths(scene, s.radii, hardpack::box_packing_fraction(scene));
  s.positions = hardpack::insert_at_random(scene, s.radii, s.box);
  return s;
}

// The deepest overlap over all pairs, as a relative gap (> 0 when none overlap).
double smallest_gap(const Scene& scene, const Start& s) {
  const int d = scene.dimension;
  double smallest = 1e300;
  for (std::size_t i = 0; i < s.radii.size(); ++i)
    for (std::size_t j = i + 1; j < s.radii.size(); ++j) {
      double squared = 0;
      for (int a = 0; a < d; ++a) {
        double dx = s.positions[i * d + a] - s.positions[j * d + a];
        if (scene.boundary.periodic[a]) dx -= s.box[a] * std::round(dx / s.box[a]);
        squared += dx * dx;
      }
      smallest = std::min(smallest, std::sqrt(squared) / (s.radii[i] + s.radii[j]) - 1);
    }
  return smallest;
}

}  // namespace

TEST_CASE("insertion in a slab walled along z: no overlap, nothing through the floor or ceiling, uniform in z") {
  const Scene scene = hardpack::parse_scene(
      {{"dimension", 3}, {"particles", {{"count", 400}}}, {"box", {{"periodic", {true, true, false}}}},
       {"protocol", {{"initial_packing_fraction", 0.3}}}});
  const Start s = start_of(scene);
  REQUIRE(s.positions.size() == 1200);
  CHECK(smallest_gap(scene, s) >= 0);
  const double r = s.radii[0], height = s.box[2];
  std::size_t lower_half = 0;
  for (std::size_t i = 0; i < 400; ++i) {
    const double z = s.positions[3 * i + 2];
    CHECK(z >= r);
    CHECK(z <= height - r);
    for (int a = 0; a < 2; ++a) CHECK((s.positions[3 * i + a] >= 0 && s.positions[3 * i + a] < s.box[a]));
    lower_half += z < height / 2;
  }
  // Binomial(400, 1/2) by symmetry of the slab: within 4 standard deviations (10) of 200.
  CHECK(std::abs(static_cast<double>(lower_half) - 200) <= 40);
  // The same seed gives the same start; another seed another.
  CHECK(start_of(scene).positions == s.positions);
  Scene other = scene;
  other.seed = 2;
  CHECK(start_of(other).positions != s.positions);
}

TEST_CASE("insertion in a closed can and in a disk: every centre within R - r of the axis or centre") {
  const Scene can = hardpack::parse_scene({{"dimension", 3},
                                           {"particles", {{"count", 300}, {"distribution", {{"type", "bidisperse"}}}}},
                                           {"box", {{"periodic", false}, {"lengths", {8, 8, 14}}}},
                                           {"container", {{"type", "cylinder"}, {"axis", "z"}, {"radius", 4}}}});
  const Start s = start_of(can);
  CHECK(smallest_gap(can, s) >= 0);
  for (std::size_t i = 0; i < 300; ++i) {
    const double* x = s.positions.data() + 3 * i;
    CHECK(std::hypot(x[0] - 4, x[1] - 4) + s.radii[i] <= 4 * (1 + 1e-15));
    CHECK(x[2] >= s.radii[i]);
    CHECK(x[2] <= 14 - s.radii[i]);
  }
  // phi over the can's volume: 300 particles of mean diameter 1 (bidisperse 1.4) in pi 16 14.
  double occupied = 0;
  for (double r : s.radii) occupied += 4.0 / 3 * std::numbers::pi * r * r * r;
  CHECK(hardpack::box_packing_fraction(can) == doctest::Approx(occupied / (std::numbers::pi * 16 * 14)).epsilon(1e-14));

  const Scene disk = hardpack::parse_scene(
      {{"dimension", 2}, {"particles", {{"count", 60}}}, {"container", {{"type", "sphere"}, {"radius", 6}}}});
  const Start d = start_of(disk);
  CHECK(d.box == std::vector<double>{12, 12});  // the bounding square
  CHECK(hardpack::box_packing_fraction(disk) == doctest::Approx(60 * 0.25 / 36).epsilon(1e-14));
  CHECK(smallest_gap(disk, d) >= 0);
  for (std::size_t i = 0; i < 60; ++i)
    CHECK(std::hypot(d.positions[2 * i] - 6, d.positions[2 * i + 1] - 6) <= 5.5 * (1 + 1e-15));
}

TEST_CASE("a cylinder's scene without box.lengths: the bounding box across it, the length along it from phi") {
  const Scene tube = hardpack::parse_scene({{"dimension", 3},
                                            {"particles", {{"count", 200}}},
                                            {"container", {{"type", "cylinder"}, {"axis", "y"}, {"radius", 3}}},
                                            {"protocol", {{"initial_packing_fraction", 0.2}}}});
  CHECK(tube.boundary.periodic == std::array<bool, 3>{false, true, false});
  const std::vector<double> radii = hardpack::make_relative_radii(tube);
  const std::vector<double> box = hardpack::box_lengths(tube, radii, 0.2);
  CHECK(box[0] == 6);
  CHECK(box[2] == 6);
  CHECK(box[1] == doctest::Approx(200 * std::numbers::pi / 6 / 0.2 / (std::numbers::pi * 9)).epsilon(1e-14));
  CHECK(tube.boundary.container_volume(box) * 0.2 == doctest::Approx(200 * std::numbers::pi / 6).epsilon(1e-14));
}

TEST_CASE("insertion that cannot reach the packing fraction fails naming the key, within its attempt budget") {
  // Built in code, past parse_scene's bound: 0.5 in 3D is above random insertion's saturation (0.38).
  Scene scene = hardpack::parse_scene({{"dimension", 3}, {"particles", {{"count", 40}}}, {"box", {{"periodic", false}}}});
  scene.ls.initial_packing_fraction = 0.5;
  const std::vector<double> radii = hardpack::make_relative_radii(scene);
  const std::vector<double> box = hardpack::box_lengths(scene, radii, 0.5);
  CHECK_THROWS_WITH_AS(hardpack::insert_at_random(scene, radii, box),
                       doctest::Contains("protocol.initial_packing_fraction: random insertion placed only"),
                       hardpack::ValidationError);
}

TEST_CASE("the default starts fill with walls: 2D at 0.5 and 3D at 0.3, N = 1000, without overlaps") {
  for (const int dimension : {2, 3}) {
    CAPTURE(dimension);
    const json periodic = dimension == 2 ? json{true, false} : json{true, true, false};
    const Scene scene = hardpack::parse_scene(
        {{"dimension", dimension}, {"particles", {{"count", 1000}}}, {"box", {{"periodic", periodic}}}});
    CHECK(hardpack::box_packing_fraction(scene) == (dimension == 2 ? 0.5 : 0.3));
    const Start s = start_of(scene);
    CHECK(smallest_gap(scene, s) >= 0);
  }
}
