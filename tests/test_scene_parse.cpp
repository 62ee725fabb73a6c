// Scene files: validation messages, defaults, the exact round trip through scene_to_json, agreement with
// data/schema/scene.schema.json (checked by python3's jsonschema, an independent validator), and the
// radii and box the scene asks for.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

#include <boost/random/uniform_real_distribution.hpp>

#include "core/random.hpp"
#include "scene/initial_conditions.hpp"
#include "scene/scene.hpp"

using hardpack::Scene;
using nlohmann::json;

namespace {

const std::filesystem::path source_dir = HARDPACK_SOURCE_DIR;

// The smallest valid scene; test documents are patches of it (RFC 7386: null deletes a key).
json scene_with(const json& patch = json::object()) {
  json document = {{"dimension", 3}, {"particles", {{"count", 10}}}};
  document.merge_patch(patch);
  return document;
}

std::string rejection_message(const json& document) {
  try {
    hardpack::parse_scene(document);
  } catch (const hardpack::ValidationError& error) {
    return error.what();
  }
  return "";
}

struct Rejection {
  json document;
  std::string path;   // the key path the message must start with
  std::string value;  // the offending value as the message shows it, empty when there is none
  bool schema_can_tell = true;
};

// One case per rule of the format. A case that JSON Schema cannot express is marked.
std::vector<Rejection> rejections() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {
      {json::array({1, 2}), "scene", "[1,2]"},
      {scene_with({{"colour", "red"}}), "colour: unknown key", ""},
      {scene_with({{"engine", {{"sheel", 0.1}}}}), "engine.sheel: unknown key", ""},
      {scene_with({{"protocol", {{"stop", {{"foo", 1}}}}}}), "protocol.stop.foo: unknown key", ""},
      {scene_with({{"protocol", {{"iterations", 5}}}}), "protocol.iterations: unknown key", ""},
      {scene_with({{"protocol", {{"type", "mc"}, {"growth_rate", 0.1}}}}), "protocol.growth_rate: unknown key", ""},
      {scene_with({{"particles", {{"distribution", {{"type", "uniform"}, {"ratio", 2}}}}}}),
       "particles.distribution.ratio: unknown key", ""},
      {scene_with({{"dimension", nullptr}}), "dimension: required", ""},
      {scene_with({{"particles", nullptr}}), "particles: required", ""},
      {scene_with({{"particles", {{"count", nullptr}}}}), "particles.count: required", ""},
      {scene_with({{"particles", {{"distribution", {{"ratio", 1.4}}}}}}), "particles.distribution.type: required", ""},
      {scene_with({{"particles", {{"distribution", {{"type", "list"}}}}}}), "particles.distribution.radii: required",
       ""},
      {scene_with({{"protocol", {{"growth_rate", 0}}}}), "protocol.stop.time: required", ""},
      {scene_with({{"protocol", {{"type", "nve"}}}}), "protocol.time: required", ""},
      {scene_with({{"protocol", {{"type", "nve"}, {"time", 1}, {"growth_rate", 0}}}}), "protocol.growth_rate: unknown key", ""},
      {scene_with({{"protocol", {{"type", "nve"}, {"time", 1}, {"stop", {{"time", 1}}}}}}), "protocol.stop: unknown key", ""},
      {scene_with({{"protocol", {{"growth_rate", 0}, {"stop", {{"reduced_pressure", 10}, {"time", 1}}}}}}),
       "protocol.stop.reduced_pressure: does not apply to an equilibrium run", ""},
      {scene_with({{"protocol", {{"growth_rate", 0}, {"stop", {{"time", 1}}}, {"rescale_period", 2}}}}),
       "protocol.rescale_period: does not apply to an equilibrium run", ""},
      {scene_with({{"protocol", {{"growth_rate", 0}, {"stop", {{"time", 1}}}, {"finish", "linear_programming"}}}}),
       "protocol.finish: does not apply to an equilibrium run", ""},
      {scene_with({{"protocol", {{"stop", {{"time", 1}}}}}}), "protocol.stop.time: the compression stops by pressure", ""},
      {scene_with({{"dimension", 4}}), "dimension", "4"},
      {scene_with({{"dimension", "3"}}), "dimension", "\"3\""},
      {scene_with({{"particles", 10}}), "particles", "10"},
      {scene_with({{"particles", {{"count", 0}}}}), "particles.count", "0"},
      {scene_with({{"particles", {{"count", 1}}}}), "particles.count", "1"},
      {scene_with({{"particles", {{"count", 1.5}}}}), "particles.count", "1.5"},
      {scene_with({{"particles", {{"count", -5}}}}), "particles.count", "-5"},
      {scene_with({{"particles", {{"count", "10"}}}}), "particles.count", "\"10\""},
      {scene_with({{"particles", {{"distribution", {{"type", "gaussian"}}}}}}), "particles.distribution.type",
       "\"gaussian\""},
      {scene_with({{"particles", {{"distribution", {{"type", "bidisperse"}, {"ratio", -1}}}}}}),
       "particles.distribution.ratio", "-1"},
      {scene_with({{"particles", {{"distribution", {{"type", "bidisperse"}, {"ratio", 0.9}}}}}}),
       "particles.distribution.ratio", "0.9"},
      {scene_with({{"particles", {{"distribution", {{"type", "bidisperse"}, {"fraction_small", 1}}}}}}),
       "particles.distribution.fraction_small", "1"},
      {scene_with({{"particles", {{"distribution", {{"type", "bidisperse"}, {"fraction_small", 0}}}}}}),
       "particles.distribution.fraction_small", "0"},
      {scene_with({{"particles", {{"distribution", {{"type", "uniform"}, {"width", 0.5}}}}}}),
       "particles.distribution.width", "0.5"},
      {scene_with({{"particles", {{"count", 3}, {"distribution", {{"type", "list"}, {"radii", {1, 2}}}}}}}),
       "particles.distribution.radii", "2 radii", false},
      {scene_with({{"particles", {{"count", 3}, {"distribution", {{"type", "list"}, {"radii", {1, -2, 3}}}}}}}),
       "particles.distribution.radii[1]", "-2"},
      {scene_with({{"particles", {{"count", 2}, {"distribution", {{"type", "list"}, {"radii", 1}}}}}}),
       "particles.distribution.radii", "1"},
      {scene_with({{"box", {{"periodic", {true, false}}}}}), "box.periodic", "[true,false]"},
      {scene_with({{"box", {{"periodic", 1}}}}), "box.periodic", "1"},
      {scene_with({{"box", {{"periodic", {true, 1, true}}}}}), "box.periodic[1]", "1"},
      {scene_with({{"box", {{"aspect", {1, 1, 1}}, {"lengths", {5, 5, 5}}}}}), "box.aspect and box.lengths", ""},
      {scene_with({{"box", {{"lengths", {5, 5}}}}}), "box.lengths", "[5,5]"},
      {scene_with({{"box", {{"lengths", {5, -5, 5}}}}}), "box.lengths[1]", "-5"},
      {scene_with({{"box", {{"aspect", {1, 1, 2}}}}, {"container", {{"type", "sphere"}, {"radius", 3}}}}), "box.aspect", ""},
      {scene_with({{"container", {{"type", "box"}, {"radius", 3}}}}), "container.type", "\"box\""},
      {scene_with({{"container", {{"type", "sphere"}}}}), "container.radius: required", ""},
      {scene_with({{"container", {{"type", "sphere"}, {"radius", 0}}}}), "container.radius", "0"},
      {scene_with({{"container", {{"type", "sphere"}, {"radius", 3}, {"axis", "z"}}}}), "container.axis: unknown key", ""},
      {scene_with({{"container", {{"type", "cylinder"}, {"radius", 3}, {"axis", "w"}}}}), "container.axis", "\"w\""},
      {scene_with({{"dimension", 2}, {"container", {{"type", "cylinder"}, {"radius", 3}}}}), "container.type", "\"cylinder\""},
      // Rules of the boundary that JSON Schema cannot express.
      {scene_with({{"box", {{"periodic", true}}}, {"container", {{"type", "sphere"}, {"radius", 3}}}}), "box.periodic", "true",
       false},
      {scene_with({{"box", {{"periodic", {false, true, true}}}}, {"container", {{"type", "cylinder"}, {"radius", 3}}}}),
       "box.periodic[1]", "true", false},
      {scene_with({{"box", {{"lengths", {5, 5, 8}}}}, {"container", {{"type", "cylinder"}, {"axis", 2}, {"radius", 3}}}}),
       "container.radius: the container (diameter 6) is larger than the box along x", "", false},
      {scene_with({{"container", {{"type", "sphere"}, {"radius", 0.4}}}}), "container.radius", "0.4", false},
      {scene_with({{"container", {{"type", "sphere"}, {"radius", 1.5}}}}),
       "container.radius: the initial packing fraction would be 0.37037, above 0.3", "", false},
      {scene_with({{"box", {{"periodic", false}}}, {"protocol", {{"initial_packing_fraction", 0.4}}}}),
       "protocol.initial_packing_fraction: the initial packing fraction would be 0.4, above 0.3", "", false},
      {scene_with({{"box", {{"lengths", {5, 5, 5}}}}, {"protocol", {{"initial_packing_fraction", 0.3}}}}),
       "box.lengths and protocol.initial_packing_fraction: both set the initial packing fraction", "", false},
      {scene_with({{"container", {{"type", "sphere"}, {"radius", 3}}}, {"protocol", {{"initial_packing_fraction", 0.3}}}}),
       "container.radius and protocol.initial_packing_fraction", "", false},
      {scene_with({{"box", {{"lengths", {2, 2, 2}}}}}), "box.lengths: the initial packing fraction would be 0.654498, above 0.45",
       "", false},
      {scene_with({{"box", {{"periodic", {false, true, true}}, {"lengths", {0.9, 5, 5}}}}}),
       "box.lengths: the box between the walls along x would be 0.9", "", false},
      {scene_with({{"box", {{"periodic", false}}}, {"protocol", {{"type", "mc"}}}}), "box.periodic: the mc protocol", "", false},
      {scene_with({{"protocol", {{"type", "soft"}, {"gravity", 1}}}}), "protocol.gravity: acts along -z, which must be walled", "",
       false},
      {scene_with({{"box", {{"aspect", {1, 2}}}}}), "box.aspect", "[1,2]"},
      {scene_with({{"dimension", 2}, {"box", {{"aspect", {1, 2, 3}}}}}), "box.aspect", "[1,2,3]"},
      {scene_with({{"box", {{"aspect", {1, 0, 1}}}}}), "box.aspect[1]", "0"},
      // Boxes whose particles would grow wider than the box (they would overlap their own images):
      // the shortest length must reach (1 / phi_0)^(1/d) initial diameters, 1.494 at LS's phi_0 = 0.3.
      {scene_with({{"particles", {{"count", 50}}}, {"box", {{"aspect", {1, 1, 0.1}}}}}),
       "box.aspect: the box would be 0.9556 initial mean diameters along z, shorter than the 1.494", "", false},
      {scene_with({{"dimension", 2}, {"particles", {{"count", 50}}}, {"protocol", {{"type", "mc"}}}, {"box", {{"aspect", {1, 0.02}}}}}),
       "box.aspect: the box would be 1.253 initial mean diameters along y, shorter than the 1.414", "", false},
      {scene_with({{"protocol", {{"type", "fire"}}}}), "protocol.type", "\"fire\""},
      {scene_with({{"protocol", {{"initial_packing_fraction", 0.5}}}}), "protocol.initial_packing_fraction", "0.5"},
      {scene_with({{"protocol", {{"initial_packing_fraction", 0.55}, {"growth_rate", 0}, {"stop", {{"time", 1}}}}}}),
       "protocol.initial_packing_fraction", "0.55"},
      {scene_with({{"protocol", {{"initial_packing_fraction", 0}}}}), "protocol.initial_packing_fraction", "0"},
      {scene_with({{"dimension", 2}, {"protocol", {{"initial_packing_fraction", 0.75}}}}),
       "protocol.initial_packing_fraction", "0.75"},
      {scene_with({{"protocol", {{"growth_rate", "fast"}}}}), "protocol.growth_rate", "\"fast\""},
      {scene_with({{"protocol", {{"growth_rate", -0.1}}}}), "protocol.growth_rate", "-0.1"},
      {scene_with({{"protocol", {{"growth_rate", nan}}}}), "protocol.growth_rate", "null"},
      {scene_with({{"protocol", {{"rescale_period", 0}}}}), "protocol.rescale_period", "0"},
      {scene_with({{"protocol", {{"equilibration_time", 5}}}}), "protocol.equilibration_time", "5"},
      {scene_with({{"protocol", {{"type", "nve"}, {"time", 1}, {"equilibration_time", -1}}}}), "protocol.equilibration_time", "-1"},
      {scene_with({{"protocol", {{"type", "nve"}, {"time", 0}}}}), "protocol.time", "0"},
      {scene_with({{"protocol", {{"type", "nve"}, {"time", 1}, {"packing_fraction", 0.55}}}}), "protocol.packing_fraction", "0.55"},
      {scene_with({{"dimension", 2}, {"protocol", {{"type", "nve"}, {"time", 1}, {"packing_fraction", 0.71}}}}),
       "protocol.packing_fraction", "0.71"},
      {scene_with({{"protocol", {{"growth_rate", 0}, {"stop", {{"time", 1}}}, {"initial_packing_fraction", 0.55}}}}),
       "protocol.initial_packing_fraction", "0.55"},
      {scene_with({{"protocol", {{"type", "nve"}, {"time", 1}, {"collisions", 0}}}}), "protocol.collisions", "0"},
      {scene_with({{"protocol", {{"growth_rate", 0}, {"stop", {{"time", 10}}}, {"equilibration_time", -1}}}}),
       "protocol.equilibration_time", "-1"},
      {scene_with({{"protocol", {{"finish", "slowly"}}}}), "protocol.finish", "\"slowly\""},
      {scene_with({{"protocol", {{"type", "mc"}, {"finish", "slow_compression"}}}}), "protocol.finish",
       "\"slow_compression\""},
      {scene_with({{"protocol", {{"stop", {{"reduced_pressure", 1}}}}}}), "protocol.stop.reduced_pressure", "1"},
      {scene_with({{"protocol", {{"stop", {{"reduced_pressure", 2e14}}}}}}), "protocol.stop.reduced_pressure",
       "200000000000000.0"},
      {scene_with({{"protocol", {{"stop", {{"packing_fraction", 1}}}}}}), "protocol.stop.packing_fraction", "1"},
      {scene_with({{"protocol", {{"stop", {{"collisions", 0}}}}}}), "protocol.stop.collisions", "0"},
      {scene_with({{"protocol", {{"stop", {{"collisions", 1e3 + 0.5}}}}}}), "protocol.stop.collisions", "1000.5"},
      {scene_with({{"protocol", {{"growth_rate", 0}, {"stop", {{"time", 0}}}}}}), "protocol.stop.time", "0"},
      {scene_with({{"protocol", {{"stop", 5}}}}), "protocol.stop", "5"},
      {scene_with({{"protocol", {{"type", "mc"}, {"initial_packing_fraction", -0.1}}}}),
       "protocol.initial_packing_fraction", "-0.1"},
      {scene_with({{"protocol", {{"type", "mc"}, {"iterations", 0}}}}), "protocol.iterations", "0"},
      {scene_with({{"protocol", {{"type", "mc"}, {"tolerance", -1}}}}), "protocol.tolerance", "-1"},
      {scene_with({{"protocol", {{"type", "mc"}, {"acceptance_target", 1}}}}), "protocol.acceptance_target", "1"},
      {scene_with({{"seed", -1}}), "seed", "-1"},
      {scene_with({{"seed", 0.5}}), "seed", "0.5"},
      {scene_with({{"seed", 18446744073709551616.0}}), "seed", "1.8446744073709552e+19"},
      {scene_with({{"engine", {{"queue", "list"}}}}), "engine.queue", "\"list\""},
      {scene_with({{"engine", {{"shell", 0}}}}), "engine.shell", "0"},
      {scene_with({{"engine", {{"shell", true}}}}), "engine.shell", "true"},
  };
}

// Runs python3's jsonschema (draft 2020-12) on each document in one process: 1 valid, 0 invalid. Empty when
// python3 or jsonschema is missing.
std::vector<int> schema_verdicts(const std::vector<json>& documents) {
  if (std::system("python3 -c 'import jsonschema' 2>/dev/null") != 0) return {};
  const auto file =
      std::filesystem::temp_directory_path() / ("hardpack-scene-schema-" + std::to_string(getpid()) + ".json");
  std::ofstream(file) << json(documents).dump();
  const std::string command =
      "python3 -c '"
      "import json, sys, jsonschema\n"
      "schema = json.load(open(sys.argv[1]))\n"
      "jsonschema.Draft202012Validator.check_schema(schema)\n"
      "validator = jsonschema.Draft202012Validator(schema)\n"
      "for document in json.load(open(sys.argv[2])): print(int(validator.is_valid(document)))\n"
      "' '" +
      (source_dir / "data/schema/scene.schema.json").string() + "' '" + file.string() + "'";
  std::vector<int> verdicts;
  FILE* output = popen(command.c_str(), "r");
  REQUIRE(output != nullptr);
  for (int verdict; std::fscanf(output, "%d", &verdict) == 1;) verdicts.push_back(verdict);
  CHECK(pclose(output) == 0);
  std::filesystem::remove(file);
  REQUIRE(verdicts.size() == documents.size());
  return verdicts;
}

std::vector<std::filesystem::path> scene_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(source_dir / "data/scenes"))
    files.push_back(entry.path());
  std::ranges::sort(files);
  return files;
}

// Scenes that set every optional field, with doubles that print with 17 digits.
std::vector<Scene> unusual_scenes() {
  return {
      hardpack::parse_scene(scene_with(
          {{"particles", {{"count", 3}, {"distribution", {{"type", "list"}, {"radii", {0.1 + 0.2, 1.0 / 3.0, 0.35}}}}}},
           {"box", {{"aspect", {1.0, std::numbers::pi / 3, 0.7 + 0.2}}}},
           {"protocol",
            {{"initial_packing_fraction", 0.1 + 0.2},
             {"growth_rate", 0.1 + 0.2},
             {"rescale_period", 1.0 / 3.0},
             {"stop",
              {{"reduced_pressure", 1e13 * (0.1 + 0.2)}, {"packing_fraction", 0.55}, {"collisions", 123456789012ULL}}},
             {"finish", "none"}}},
           {"seed", std::numeric_limits<std::uint64_t>::max()},
           {"engine", {{"queue", "heap"}, {"shell", 0.3}}}})),
      hardpack::parse_scene(scene_with(
          {{"protocol",
            {{"type", "nve"},
             {"packing_fraction", 0.4 + 0.1 + 0.04},
             {"equilibration_time", 2.5},
             {"time", 1e-3},
             {"collisions", 123456789012ULL}}}})),
      hardpack::parse_scene(scene_with(
          {{"dimension", 2},
           {"particles", {{"distribution", {{"type", "bidisperse"}, {"ratio", 1.0 / 0.7}, {"fraction_small", 0.3}}}}},
           {"protocol",
            {{"type", "mc"}, {"iterations", 7}, {"tolerance", 1e-6}, {"acceptance_target", 0.45}, {"finish", "linear_programming"}}},
           {"seed", 0}})),
      hardpack::parse_scene(scene_with({{"particles", {{"distribution", {{"type", "uniform"}, {"width", 1}}}}},
                                        {"protocol", {{"type", "mc"}, {"initial_packing_fraction", 0.45}}}})),
      // Walls and containers: a tube along x, a disk, a walled slab of given lengths, a closed can, a
      // periodic box of given lengths.
      hardpack::parse_scene(scene_with({{"particles", {{"count", 100}}}, {"container", {{"type", "cylinder"}, {"axis", "x"}, {"radius", 2.5}}}})),
      hardpack::parse_scene(scene_with({{"dimension", 2}, {"container", {{"type", "sphere"}, {"radius", 4}}}})),
      hardpack::parse_scene(scene_with({{"box", {{"periodic", {false, true, false}}, {"lengths", {6, 5, 7.5}}}},
                                        {"protocol", {{"type", "nve"}, {"time", 1}}}})),
      hardpack::parse_scene(scene_with({{"particles", {{"count", 20}}}, {"box", {{"periodic", false}, {"lengths", {6, 6, 10}}}},
                                        {"container", {{"type", "cylinder"}, {"axis", 2}, {"radius", 3}}}})),
      hardpack::parse_scene(scene_with({{"box", {{"lengths", {3, 3.5, 4}}}}})),
  };
}

auto fields(const hardpack::SizeDistribution& d) {
  return std::tie(d.kind, d.ratio, d.fraction_small, d.width, d.radii);
}
auto fields(const hardpack::StopCriteria& s) { return std::tie(s.reduced_pressure, s.packing_fraction, s.collisions); }
auto fields(const hardpack::LsProtocol& p) {
  return std::tuple_cat(std::tie(p.initial_packing_fraction, p.growth_rate, p.rescale_period, p.finish), fields(p.stop));
}
auto fields(const hardpack::NveProtocol& p) {
  return std::tie(p.packing_fraction, p.equilibration_time, p.time, p.collisions);
}
auto fields(const hardpack::McProtocol& p) {
  return std::tie(p.initial_packing_fraction, p.iterations, p.tolerance, p.acceptance_target, p.finish);
}
auto fields(const hardpack::EngineOptions& e) { return std::tie(e.queue, e.shell); }
auto fields(const Scene& s) {
  return std::tuple_cat(std::tie(s.dimension, s.count, s.aspect, s.boundary, s.lengths, s.protocol, s.seed), fields(s.distribution),
                        fields(s.ls), fields(s.mc), fields(s.nve), fields(s.engine));
}

double mean_diameter(const std::vector<double>& radii) {
  return 2 * std::accumulate(radii.begin(), radii.end(), 0.0) / static_cast<double>(radii.size());
}

Scene bidisperse_scene(std::size_t count, double fraction_small, double ratio) {
  return hardpack::parse_scene(scene_with(
      {{"particles",
        {{"count", count},
         {"distribution", {{"type", "bidisperse"}, {"ratio", ratio}, {"fraction_small", fraction_small}}}}}}));
}

}  // namespace

TEST_CASE("the documented error messages are exact") {
  CHECK(rejection_message(scene_with({{"particles", {{"distribution", {{"type", "bidisperse"}, {"ratio", -1}}}}}})) ==
        "particles.distribution.ratio: must be > 0, got -1");
  CHECK(rejection_message(scene_with({{"particles", {{"count", 1.5}}}})) ==
        "particles.count: must be an integer >= 2, got 1.5");
  CHECK(rejection_message(scene_with({{"dimension", 4}})) == "dimension: must be 2 or 3, got 4");
  CHECK(rejection_message(scene_with({{"protocol", {{"growth_rate", "fast"}}}})) ==
        "protocol.growth_rate: must be a number, got \"fast\"");
  CHECK(rejection_message(scene_with({{"protocol", {{"growth_rate", 0}}}})) ==
        "protocol.stop.time: required when growth_rate is 0 (growth_rate 0 is the NVE measurement: write {\"type\": "
        "\"nve\", \"packing_fraction\": ..., \"equilibration_time\": ..., \"time\": ...})");
  CHECK(rejection_message(scene_with({{"box", {{"periodic", false}}}, {"protocol", {{"type", "mc"}}}})) ==
        "box.periodic: the mc protocol runs in periodic boxes only; walls and containers are for the event-driven "
        "protocols (ls, nve, deposition)");
  CHECK(rejection_message(scene_with(
            {{"particles", {{"count", 5}, {"distribution", {{"type", "list"}, {"radii", {1, 1, 1, 0, 1}}}}}}})) ==
        "particles.distribution.radii[3]: must be > 0, got 0");
  // Above the pressure's plateau in double precision (scene.hpp) a run would never end.
  CHECK(rejection_message(scene_with({{"protocol", {{"stop", {{"reduced_pressure", 2e14}}}}}})) ==
        "protocol.stop.reduced_pressure: must be <= 1e+13: in double precision the pressure saturates near 1e14, "
        "where relative gaps reach the round-off of the collision arithmetic, so a higher stop is never reached, "
        "got 200000000000000.0");
  CHECK(rejection_message(scene_with({{"protocol", {{"stop", {{"foo", 1}}}}}}))
            .starts_with("protocol.stop.foo: unknown key"));
}

TEST_CASE("every rejection names the key path and the offending value") {
  for (const Rejection& rejection : rejections()) {
    CAPTURE(rejection.document.dump());
    const std::string message = rejection_message(rejection.document);
    CAPTURE(message);
    CHECK(message.starts_with(rejection.path));
    if (!rejection.value.empty()) CHECK(message.ends_with("got " + rejection.value));
  }
}

TEST_CASE("defaults fill every absent key") {
  const Scene scene = hardpack::parse_scene(scene_with());
  CHECK(scene.dimension == 3);
  CHECK(scene.count == 10);
  CHECK(scene.distribution.kind == hardpack::SizeDistribution::Kind::monodisperse);
  CHECK(scene.aspect == std::vector<double>{1, 1, 1});
  CHECK(scene.protocol == Scene::ProtocolKind::ls);
  CHECK(scene.ls.initial_packing_fraction == 0.3);
  CHECK(scene.ls.growth_rate > 0);

  SUBCASE("the LS finish: linear programming up to N = 2000, slow compression above; MC: none") {
    CHECK(scene.ls.finish == hardpack::JammingFinish::linear_programming);
    CHECK(hardpack::parse_scene(scene_with({{"particles", {{"count", 2000}}}})).ls.finish ==
          hardpack::JammingFinish::linear_programming);
    CHECK(hardpack::parse_scene(scene_with({{"particles", {{"count", 2001}}}})).ls.finish ==
          hardpack::JammingFinish::slow_compression);
    CHECK(hardpack::parse_scene(scene_with({{"particles", {{"count", 2001}}}, {"protocol", {{"finish", "linear_programming"}}}}))
              .ls.finish == hardpack::JammingFinish::linear_programming);
    CHECK(hardpack::parse_scene(scene_with({{"protocol", {{"type", "mc"}}}})).mc.finish == hardpack::JammingFinish::none);
  }
  SUBCASE("2D starts LS denser") {
    const Scene disks = hardpack::parse_scene(scene_with({{"dimension", 2}}));
    CHECK(disks.aspect == std::vector<double>{1, 1});
    CHECK(disks.ls.initial_packing_fraction == 0.5);
    CHECK(hardpack::parse_scene(scene_with({{"dimension", 2}, {"protocol", {{"type", "ls"}}}}))
              .ls.initial_packing_fraction == 0.5);
  }
  SUBCASE("integers may be written with a zero fraction, as JSON Schema allows") {
    const Scene scene_with_floats =
        hardpack::parse_scene(scene_with({{"dimension", 2.0}, {"particles", {{"count", 1e3}}}, {"seed", 7.0}}));
    CHECK(scene_with_floats.dimension == 2);
    CHECK(scene_with_floats.count == 1000);
    CHECK(scene_with_floats.seed == 7);
  }
  SUBCASE("the whole uint64 seed range") {
    CHECK(hardpack::parse_scene(scene_with({{"seed", std::numeric_limits<std::uint64_t>::max()}})).seed ==
          std::numeric_limits<std::uint64_t>::max());
  }
}

TEST_CASE("scene_to_json round-trips exactly, through text too") {
  std::vector<Scene> scenes = unusual_scenes();
  for (const auto& file : scene_files()) scenes.push_back(hardpack::load_scene(file.string()));
  for (const Scene& scene : scenes) {
    const json written = hardpack::scene_to_json(scene);
    CAPTURE(written.dump());
    CHECK(fields(hardpack::parse_scene(written)) == fields(scene));
    CHECK(fields(hardpack::parse_scene(json::parse(written.dump()))) == fields(scene));
    const json& protocol = written.at("protocol");
    // Each protocol writes its own keys only.
    CHECK(protocol.contains("growth_rate") == (scene.protocol == Scene::ProtocolKind::ls));
    CHECK(protocol.contains("iterations") == (scene.protocol == Scene::ProtocolKind::mc));
    CHECK(protocol.contains("time") == (scene.protocol == Scene::ProtocolKind::nve));
  }
}

TEST_CASE("the scenes in data/scenes load, and default.json is the default job") {
  const auto files = scene_files();
  CHECK(files.size() >= 4);
  for (const auto& file : files) {
    CAPTURE(file);
    CHECK_NOTHROW(hardpack::load_scene(file.string()));
  }
  const auto load = [](const char* name) { return hardpack::load_scene((source_dir / "data/scenes" / name).string()); };
  CHECK(fields(load("default.json")) == fields(hardpack::parse_scene(scene_with({{"particles", {{"count", 1000}}}}))));
  const Scene disks = load("bidisperse-2d.json");
  CHECK(disks.dimension == 2);
  CHECK(disks.distribution.kind == hardpack::SizeDistribution::Kind::bidisperse);
  CHECK(disks.distribution.ratio == 1.4);
  CHECK(disks.distribution.fraction_small == 0.5);
  CHECK(load("uniform-3d-w3.json").distribution.width == 3);
  const Scene nve = load("nve-3d.json");
  CHECK(nve.protocol == Scene::ProtocolKind::nve);
  CHECK(nve.nve.packing_fraction == 0.4);
  CHECK(nve.nve.time == 100);
}

TEST_CASE("an ls protocol with growth_rate 0, the NVE measurement's former form, reads as the nve protocol") {
  const Scene nve = hardpack::parse_scene(scene_with(
      {{"protocol", {{"type", "nve"}, {"packing_fraction", 0.5}, {"equilibration_time", 3}, {"time", 7}, {"collisions", 99}}}}));
  const Scene former = hardpack::parse_scene(scene_with({{"protocol",
                                                          {{"type", "ls"},
                                                           {"initial_packing_fraction", 0.5},
                                                           {"growth_rate", 0},
                                                           {"equilibration_time", 3},
                                                           {"stop", {{"time", 7}, {"collisions", 99}}},
                                                           {"finish", "none"}}}}));
  CHECK(nve.protocol == Scene::ProtocolKind::nve);
  CHECK(fields(former) == fields(nve));
  CHECK(hardpack::scene_to_json(former) == hardpack::scene_to_json(nve));
  CHECK(hardpack::scene_to_json(nve)["protocol"]["type"] == "nve");
  // Up to 0.54 in 3D (below melting at 0.545) for NVE; the LS start stays at most 0.45.
  CHECK(hardpack::parse_scene(scene_with({{"protocol", {{"type", "nve"}, {"time", 1}, {"packing_fraction", 0.54}}}}))
            .nve.packing_fraction == 0.54);
  CHECK(rejection_message(scene_with({{"protocol", {{"initial_packing_fraction", 0.5}}}}))
            .starts_with("protocol.initial_packing_fraction: must be in (0, 0.45]"));
}

TEST_CASE("the JSON schema accepts and rejects the same scenes as the parser") {
  std::vector<json> accepted;
  for (const auto& file : scene_files()) accepted.push_back(json::parse(std::ifstream(file)));
  for (const Scene& scene : unusual_scenes()) accepted.push_back(hardpack::scene_to_json(scene));
  for (const auto& file : scene_files())
    accepted.push_back(hardpack::scene_to_json(hardpack::load_scene(file.string())));
  accepted.push_back(scene_with({{"dimension", 2.0}, {"particles", {{"count", 1e3}}}, {"seed", 7.0}}));
  accepted.push_back(
      scene_with({{"protocol", {{"growth_rate", 0}, {"stop", {{"time", 1}}}, {"equilibration_time", 0}}}}));
  accepted.push_back(scene_with(
      {{"protocol", {{"initial_packing_fraction", 0.54}, {"growth_rate", 0}, {"stop", {{"time", 1}}}}}}));
  std::vector<json> rejected;
  for (const Rejection& rejection : rejections())
    if (rejection.schema_can_tell) rejected.push_back(rejection.document);

  std::vector<json> documents = accepted;
  documents.insert(documents.end(), rejected.begin(), rejected.end());
  const std::vector<int> verdicts = schema_verdicts(documents);
  if (verdicts.empty()) {
    MESSAGE("python3 with jsonschema is not installed: schema check skipped");
    return;
  }
  for (std::size_t i = 0; i < documents.size(); ++i) {
    CAPTURE(documents[i].dump());
    const bool parser_accepts = rejection_message(documents[i]).empty();
    CHECK(parser_accepts == (i < accepted.size()));
    CHECK(verdicts[i] == (i < accepted.size() ? 1 : 0));
  }
}

TEST_CASE("load_scene names the file and the byte of a syntax error") {
  const auto directory = std::filesystem::temp_directory_path() / ("hardpack-scene-" + std::to_string(getpid()));
  std::filesystem::create_directories(directory);
  const auto message_for = [&](const std::string& name, const std::string& text) {
    const std::string path = (directory / name).string();
    std::ofstream(path) << text;
    try {
      hardpack::load_scene(path);
    } catch (const hardpack::ValidationError& error) {
      CHECK(std::string(error.what()).starts_with(path + ": "));
      return std::string(error.what());
    }
    FAIL("accepted " << text);
    return std::string();
  };
  // The 17th byte is the second comma.
  CHECK(message_for("syntax.json", R"({"dimension": 3,, "particles": {"count": 10}})").find("at byte 17") !=
        std::string::npos);
  CHECK(message_for("overflow.json", R"({"dimension": 3, "particles": {"count": 1e400}})").find("1e400") !=
        std::string::npos);
  CHECK(message_for("invalid.json", R"({"dimension": 3, "particles": {"count": 1}})")
            .ends_with("particles.count: must be an integer >= 2, got 1"));
  const std::string missing = (directory / "missing.json").string();
  CHECK_THROWS_WITH_AS(hardpack::load_scene(missing), (missing + ": cannot be read: No such file or directory").c_str(),
                       hardpack::ValidationError);
  CHECK_THROWS_AS(hardpack::load_scene(directory.string()), hardpack::ValidationError);
  std::filesystem::remove_all(directory);
}

TEST_CASE("monodisperse and list radii have number-mean diameter 1") {
  const auto radii = hardpack::make_relative_radii(hardpack::parse_scene(scene_with()));
  CHECK(radii == std::vector<double>(10, 0.5));
  const auto listed = hardpack::make_relative_radii(hardpack::parse_scene(
      scene_with({{"dimension", 2}, {"particles", {{"count", 3}, {"distribution", {{"type", "list"}, {"radii", {1, 2, 3}}}}}}})));
  REQUIRE(listed.size() == 3);
  CHECK(listed[0] == doctest::Approx(0.25).epsilon(1e-15));
  CHECK(listed[1] == doctest::Approx(0.5).epsilon(1e-15));
  CHECK(listed[2] == doctest::Approx(0.75).epsilon(1e-15));
}

TEST_CASE("bidisperse radii: small ones first, in the documented number") {
  struct Case {
    std::size_t count;
    double fraction_small;
    std::size_t small;
  };
  for (const Case c : {Case{6, 0.5, 3}, Case{7, 0.5, 4}, Case{1000, 0.5, 500}, Case{1001, 0.5, 501}, Case{10, 0.3, 3},
                       Case{6, 0.25, 2}, Case{1000, 0.8, 800}}) {
    CAPTURE(c.count);
    CAPTURE(c.fraction_small);
    const double ratio = 1.4;
    const auto radii = hardpack::make_relative_radii(bidisperse_scene(c.count, c.fraction_small, ratio));
    REQUIRE(radii.size() == c.count);
    // Mean diameter 1: n_s d + (N - n_s) ratio d = N.
    const double small_diameter = static_cast<double>(c.count) / (c.small + ratio * (c.count - c.small));
    for (std::size_t i = 0; i < c.count; ++i) {
      CAPTURE(i);
      CHECK(2 * radii[i] == doctest::Approx(i < c.small ? small_diameter : ratio * small_diameter).epsilon(1e-14));
    }
    CHECK(std::abs(mean_diameter(radii) - 1) < 1e-12);
  }
}

TEST_CASE("uniform radii follow the uniform distribution on [r_min, 3 r_min]") {
  const std::size_t count = 100000;
  const Scene scene = hardpack::parse_scene(scene_with(
      {{"particles", {{"count", count}, {"distribution", {{"type", "uniform"}, {"width", 3}}}}}, {"seed", 42}}));
  const auto radii = hardpack::make_relative_radii(scene);
  REQUIRE(radii.size() == count);
  CHECK(std::abs(mean_diameter(radii) - 1) < 1e-12);

  const auto [smallest, largest] = std::ranges::minmax(radii);
  // 1e5 draws come within ~2/N of both ends.
  CHECK(largest / smallest <= 3.0);
  CHECK(largest / smallest > 3.0 - 1e-3);
  // On the scale of r_min the draws are U[1, 3]: mean 2, variance 1/3, and the sample variance has variance
  // (mu4 - sigma^4) / N = (1/5 - 1/9) / N.
  const double n = static_cast<double>(count);
  double mean = 0, second_moment = 0;
  for (double r : radii) {
    mean += r / smallest / n;
    second_moment += (r / smallest) * (r / smallest) / n;
  }
  const double variance = (second_moment - mean * mean) * n / (n - 1);
  CHECK(std::abs(mean - 2.0) < 5 * std::sqrt(1.0 / 3.0 / n));
  CHECK(std::abs(variance - 1.0 / 3.0) < 5 * std::sqrt((1.0 / 5.0 - 1.0 / 9.0) / n));

  SUBCASE("the draws are Boost's uniform_real_distribution on the radii stream, rescaled") {
    auto engine = hardpack::make_engine(42, hardpack::RandomStream::radii);
    boost::random::uniform_real_distribution<double> draw(1.0, 3.0);
    std::vector<double> expected(count);
    std::ranges::generate(expected, [&] { return draw(engine); });
    const double scale = 1 / mean_diameter(expected);
    for (std::size_t i = 0; i < count; i += 997) CHECK(radii[i] == doctest::Approx(expected[i] * scale).epsilon(1e-14));
  }
  SUBCASE("the seed selects the draws") {
    Scene other = scene;
    CHECK(hardpack::make_relative_radii(other) == radii);
    other.seed = 43;
    CHECK(hardpack::make_relative_radii(other) != radii);
  }
  SUBCASE("width 1 is monodisperse") {
    Scene narrow = scene;
    narrow.distribution.width = 1;
    CHECK(hardpack::make_relative_radii(narrow) == std::vector<double>(count, 0.5));
  }
}

TEST_CASE("box_lengths give the requested packing fraction with the scene's aspect ratios") {
  SUBCASE("monodisperse cube: L^3 = N (pi / 6) / phi") {
    const Scene scene = hardpack::parse_scene(scene_with({{"particles", {{"count", 1000}}}}));
    const auto lengths = hardpack::box_lengths(scene, hardpack::make_relative_radii(scene), 0.3);
    REQUIRE(lengths.size() == 3);
    for (double length : lengths)
      CHECK(length == doctest::Approx(std::cbrt(1000 * std::numbers::pi / 6 / 0.3)).epsilon(1e-14));
  }
  struct Case {
    json patch;
    double packing_fraction;
  };
  for (const Case& c :
       {Case{{{"dimension", 2},
              {"box", {{"aspect", {1, 2}}}},
              {"particles", {{"distribution", {{"type", "bidisperse"}}}}}},
             0.84},
        Case{{{"box", {{"aspect", {1, 2, 3.5}}}},
              {"particles", {{"count", 500}, {"distribution", {{"type", "uniform"}}}}}},
             0.64},
        Case{{{"dimension", 2},
              {"particles", {{"count", 3}, {"distribution", {{"type", "list"}, {"radii", {1, 2, 3}}}}}}},
             0.1}}) {
    const Scene scene = hardpack::parse_scene(scene_with(c.patch));
    CAPTURE(c.patch.dump());
    const auto radii = hardpack::make_relative_radii(scene);
    const auto lengths = hardpack::box_lengths(scene, radii, c.packing_fraction);
    REQUIRE(lengths.size() == static_cast<std::size_t>(scene.dimension));
    double particle_volume = 0;
    for (double r : radii)
      particle_volume += scene.dimension == 2 ? std::numbers::pi * r * r : 4 * std::numbers::pi * r * r * r / 3;
    const double box_volume = std::accumulate(lengths.begin(), lengths.end(), 1.0, std::multiplies<>());
    CHECK(std::abs(particle_volume / box_volume / c.packing_fraction - 1) < 1e-12);
    for (int k = 1; k < scene.dimension; ++k)
      CHECK(lengths[k] / lengths[0] == doctest::Approx(scene.aspect[k] / scene.aspect[0]).epsilon(1e-14));
  }
}
