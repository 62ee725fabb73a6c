// Shapes in scene and packing files: particles.shape read, validated and written back exactly;
// packing files carrying the shape and the orientations bit for bit, sphere files without either;
// every bad orientation array refused with an error naming the field.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include <boost/random/uniform_real_distribution.hpp>

#include "core/random.hpp"
#include "io/packing_json.hpp"
#include "scene/scene.hpp"
#include "support/bit_identical.hpp"

using namespace hardpack;
using nlohmann::json;

namespace {

json scene_with(const json& patch) {
  json document = {{"dimension", 2}, {"particles", {{"count", 10}}}, {"protocol", {{"type", "mc"}}}};
  document.merge_patch(patch);
  return document;
}

std::string scene_error(const json& document) {
  try {
    parse_scene(document);
  } catch (const ValidationError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string packing_error(const json& document) {
  try {
    packing_from_json(document);
  } catch (const ValidationError& e) {
    return e.what();
  }
  return "(accepted)";
}

// Random positions, radii and orientations (angles, or quaternions normalised from Gaussian-free
// uniform cubes) of a shaped packing.
Packing shaped_packing(int dimension, ParticleShape shape, std::size_t count, std::uint64_t seed) {
  RandomEngine engine = make_engine(seed, RandomStream::positions);
  boost::random::uniform_real_distribution<double> unit(0.0, 1.0);
  Packing packing;
  packing.dimension = dimension;
  packing.shape = shape;
  packing.box.assign(dimension, 20.0);
  for (std::size_t i = 0; i < count; ++i) {
    for (int a = 0; a < dimension; ++a) packing.positions.push_back(20 * unit(engine));
    packing.radii.push_back(0.3 + 0.2 * unit(engine));
    if (dimension == 2) {
      packing.orientations.push_back(6.283 * unit(engine));
      continue;
    }
    double q[4], norm = 0;
    for (double& c : q) {
      c = 2 * unit(engine) - 1;
      norm += c * c;
    }
    for (double c : q) packing.orientations.push_back(c / std::sqrt(norm));
  }
  return packing;
}

}  // namespace

TEST_CASE("particles.shape: each shape with its aspect, with the size distributions, written back exactly") {
  const Scene ellipses = parse_scene(scene_with(
      {{"particles", {{"shape", {{"type", "ellipse"}, {"aspect", 1.5}}}, {"distribution", {{"type", "bidisperse"}}}}}}));
  CHECK(ellipses.shape.kind == ShapeKind::ellipse);
  CHECK(ellipses.shape.aspect == 1.5);
  CHECK(ellipses.distribution.kind == SizeDistribution::Kind::bidisperse);
  for (const json& patch :
       {json{{"dimension", 3}, {"particles", {{"shape", {{"type", "spherocylinder"}, {"aspect", 1.4}}}}}},
        json{{"dimension", 3}, {"particles", {{"shape", {{"type", "dimer"}, {"aspect", 0.8}}}}}},
        json{{"particles", {{"shape", {{"type", "dimer"}, {"aspect", 2.5}}}}}},
        json{{"particles", {{"shape", {{"type", "ellipse"}, {"aspect", 3}}}}}}}) {
    const Scene scene = parse_scene(scene_with(patch));
    const json written = scene_to_json(scene);
    CHECK(written["particles"]["shape"] == patch["particles"]["shape"]);
    CHECK(scene_to_json(parse_scene(json::parse(written.dump()))) == written);
  }
  // A sphere scene writes no shape, so that its packing files stay as they were.
  CHECK_FALSE(scene_to_json(parse_scene(scene_with(json::object()))).at("particles").contains("shape"));
  const Scene spheres = parse_scene(scene_with({{"particles", {{"shape", {{"type", "sphere"}}}}}}));
  CHECK(spheres.shape.is_sphere());
  CHECK_FALSE(scene_to_json(spheres).at("particles").contains("shape"));
}

TEST_CASE("particles.shape: bad shapes and protocols that take spheres only are refused, naming the key") {
  const auto shape = [](const json& value) { return json{{"particles", {{"shape", value}}}}; };
  CHECK(scene_error(scene_with(shape({{"type", "ellipsoid"}}))).starts_with("particles.shape.type: unknown shape type"));
  CHECK(scene_error(scene_with(shape({{"type", 3}}))).starts_with("particles.shape.type: must be a string"));
  CHECK(scene_error(scene_with(shape({{"aspect", 2}}))).starts_with("particles.shape.type: required"));
  CHECK(scene_error(scene_with(shape({{"type", "ellipse"}, {"aspect", 0.5}})))
            .starts_with("particles.shape.aspect: shape \"ellipse\": aspect must be >= 1"));
  CHECK(scene_error(scene_with(shape({{"type", "ellipse"}, {"ratio", 2}}))).starts_with("particles.shape.ratio: unknown key"));
  CHECK(scene_error(scene_with(shape({{"type", "sphere"}, {"aspect", 2}}))).starts_with("particles.shape.aspect:"));
  CHECK(scene_error(scene_with({{"dimension", 3}, {"particles", {{"shape", {{"type", "ellipse"}, {"aspect", 2}}}}}}))
            .starts_with("particles.shape.type: shape \"ellipse\" exists in 2D only"));
  CHECK(scene_error(scene_with(shape({{"type", "spherocylinder"}, {"aspect", 2}})))
            .starts_with("particles.shape.type: shape \"spherocylinder\" exists in 3D only"));
  const json ellipses = shape({{"type", "ellipse"}, {"aspect", 1.5}});
  for (const char* protocol : {"ls", "nve", "soft"}) {
    json patch = ellipses;
    patch["protocol"] = {{"type", protocol}};
    if (std::string(protocol) == "nve") patch["protocol"]["time"] = 1;
    CHECK(scene_error(scene_with(patch)).starts_with("particles.shape: \"ellipse\" particles are grown by the mc protocol only"));
  }
  json deposition = ellipses;
  deposition["protocol"] = {{"type", "deposition"}};
  deposition["box"] = {{"periodic", {true, false}}, {"lengths", {10, 20}}};
  CHECK(scene_error(scene_with(deposition)).starts_with("particles.shape: \"ellipse\" particles are grown by the mc protocol only"));
  json finish = ellipses;
  finish["protocol"] = {{"type", "mc"}, {"finish", "linear_programming"}};
  CHECK(scene_error(scene_with(finish)).starts_with("protocol.finish: must be \"none\" for particles.shape \"ellipse\""));
}

TEST_CASE("packing files: the shape and the orientations round-trip bit for bit; spheres write neither") {
  for (const auto& [dimension, shape] : {std::pair{2, ParticleShape{ShapeKind::ellipse, 1.5}},
                                         std::pair{2, ParticleShape{ShapeKind::dimer, 0.8}},
                                         std::pair{3, ParticleShape{ShapeKind::spherocylinder, 1.4}},
                                         std::pair{3, ParticleShape{ShapeKind::dimer, 2.0}}}) {
    const Packing packing = shaped_packing(dimension, shape, 200, 5 + dimension);
    const json document = packing_to_json(packing);
    CHECK(document.at("shape") == json{{"type", shape_kind_name(shape.kind)}, {"aspect", shape.aspect}});
    const Packing read = packing_from_json(json::parse(document.dump(-1, ' ', false)));
    CHECK(read.shape.kind == shape.kind);
    CHECK(read.shape.aspect == shape.aspect);
    CHECK(testing::bit_identical(read.orientations, packing.orientations));
    CHECK(testing::bit_identical(read.positions, packing.positions));
    CHECK(read.packing_fraction() == packing.packing_fraction());
  }
  Packing spheres = shaped_packing(3, {}, 10, 3);
  spheres.orientations.clear();
  const json document = packing_to_json(spheres);
  CHECK_FALSE(document.contains("shape"));
  CHECK_FALSE(document.at("particles").contains("orientations"));
}

TEST_CASE("packing files: bad orientation arrays are refused, naming the field") {
  const json ellipses = packing_to_json(shaped_packing(2, {ShapeKind::ellipse, 2}, 3, 1));
  const json rods = packing_to_json(shaped_packing(3, {ShapeKind::spherocylinder, 2}, 3, 2));
  json missing = ellipses;
  missing["particles"].erase("orientations");
  CHECK(packing_error(missing) == "particles.orientations: is required for shape \"ellipse\"");
  json short_array = ellipses;
  short_array["particles"]["orientations"].erase(2);
  CHECK(packing_error(short_array) == "particles.orientations: must have 3 entries (one per radius), got 2");
  json not_angle = ellipses;
  not_angle["particles"]["orientations"][1] = {1, 0};
  CHECK(packing_error(not_angle).starts_with("particles.orientations[1] (an angle in radians): must be a number"));
  json three = rods;
  three["particles"]["orientations"][2] = {1, 0, 0};
  CHECK(packing_error(three) == "particles.orientations[2] (a quaternion [w, x, y, z]): must have 4 entries, got 3");
  json long_quaternion = rods;
  long_quaternion["particles"]["orientations"][0] = {1, 1e-4, 0, 0};
  CHECK(packing_error(long_quaternion).starts_with("particles.orientations[0]: must be a unit quaternion (norm within 1e-09 of 1)"));
  json nearly_unit = rods;
  nearly_unit["particles"]["orientations"][0] = {1 + 1e-12, 0, 0, 0};
  CHECK(packing_error(nearly_unit) == "(accepted)");
  json infinite = rods;
  infinite["particles"]["orientations"][1][3] = std::numeric_limits<double>::infinity();
  CHECK(packing_error(infinite).starts_with("particles.orientations[1][3]: must be"));
  json sphere_orientations = ellipses;
  sphere_orientations.erase("shape");
  CHECK(packing_error(sphere_orientations).starts_with("particles.orientations: spheres have no orientations"));
  json bad_shape = ellipses;
  bad_shape["shape"]["aspect"] = 0.5;
  CHECK(packing_error(bad_shape).starts_with("shape.aspect: shape \"ellipse\": aspect must be >= 1"));
  json wrong_dimension = rods;
  wrong_dimension["shape"]["type"] = "ellipse";
  CHECK(packing_error(wrong_dimension).starts_with("shape.type: shape \"ellipse\" exists in 2D only"));
}
