// The JSON packing file: exact round trips, validation messages that name the field, files on disk.
#include <doctest/doctest.h>

#include "support/bit_identical.hpp"

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <unistd.h>

#include <boost/random/uniform_real_distribution.hpp>

#include "core/random.hpp"
#include "io/packing_json.hpp"
#include "scene/scene.hpp"

using hardpack::Packing;
using nlohmann::json;

namespace {

// Doubles drawn over many binades, so that the round trip is tested on every kind of mantissa.
Packing random_packing(int dimension, std::size_t count, std::uint64_t seed) {
  auto engine = hardpack::make_engine(seed, hardpack::RandomStream::positions);
  boost::random::uniform_real_distribution<double> unit(0.0, 1.0);
  Packing packing;
  packing.dimension = dimension;
  for (int a = 0; a < dimension; ++a) packing.box.push_back(1 + 99 * unit(engine));
  for (std::size_t i = 0; i < count; ++i) {
    for (int a = 0; a < dimension; ++a) packing.positions.push_back(packing.box[a] * unit(engine));
    packing.radii.push_back(std::ldexp(0.5 + 0.5 * unit(engine), -static_cast<int>(40 * unit(engine))));
  }
  return packing;
}

using hardpack::testing::bit_identical;

std::string temporary_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("hardpack-test-" + std::to_string(::getpid()) + "-" + name)).string();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

json valid_document() {
  return json::parse(R"({
    "format": "hardpack-packing", "version": 1, "dimension": 3,
    "box": {"lengths": [10, 10, 8], "periodic": [true, true, true]},
    "particles": {"positions": [[1, 2, 3], [4, 5, 6], [9.5, 0, 7.9]], "radii": [0.5, 0.5, 0.7]}
  })");
}

std::string validation_message(const json& document) {
  try {
    hardpack::packing_from_json(document);
  } catch (const hardpack::ValidationError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("packing JSON round trip is bit-exact") {
  for (int dimension : {2, 3}) {
    Packing packing = random_packing(dimension, 500, 17 + dimension);
    // Extremes of the representable range round-trip too.
    packing.radii[0] = std::numeric_limits<double>::denorm_min();
    packing.radii[1] = std::numeric_limits<double>::min();
    packing.radii[2] = std::nextafter(1.0, 2.0);
    packing.positions[0] = std::nextafter(packing.box[0], 0.0);
    packing.positions[1] = 0.0;

    const Packing through_text = hardpack::packing_from_json(json::parse(hardpack::packing_to_json(packing).dump()));
    CHECK(through_text.dimension == dimension);
    CHECK(bit_identical(through_text.box, packing.box));
    CHECK(bit_identical(through_text.positions, packing.positions));
    CHECK(bit_identical(through_text.radii, packing.radii));

    const std::string path = temporary_path("roundtrip-" + std::to_string(dimension) + ".json");
    hardpack::save_json(path, hardpack::packing_to_json(packing));
    const Packing through_file = hardpack::load_packing(path);
    CHECK(bit_identical(through_file.box, packing.box));
    CHECK(bit_identical(through_file.positions, packing.positions));
    CHECK(bit_identical(through_file.radii, packing.radii));
    std::filesystem::remove(path);
  }
}

TEST_CASE("walls and containers round-trip; a file from before walls reads as fully periodic") {
  Packing can;
  can.dimension = 3;
  can.box = {6, 6, 10};
  can.boundary.periodic = {false, false, false};
  can.boundary.container = hardpack::Container{hardpack::Container::Shape::cylinder, 2, 3};
  can.positions = {3, 3, 0.5, 5.5, 3, 9.5, 0.1 + 0.4, 3, 5};
  can.radii = {0.5, 0.5, 0.5};
  const json written = hardpack::packing_to_json(can);
  CHECK(written["box"]["periodic"] == json({false, false, false}));
  CHECK(written["container"] == json({{"type", "cylinder"}, {"axis", "z"}, {"radius", 3}}));
  const Packing read = hardpack::packing_from_json(json::parse(written.dump()));
  CHECK(read.boundary == can.boundary);
  CHECK(bit_identical(read.positions, can.positions));
  CHECK(read.packing_fraction() == doctest::Approx(3 * (4.0 / 3 * 0.125) / (9 * 10)).epsilon(1e-14));
  // Positions exactly on the walls' contact (the floor at 0, the lid at 10, the cylinder at radius 3) are accepted.
  const Packing periodic = hardpack::packing_from_json(valid_document());
  CHECK(periodic.boundary.fully_periodic(3));
  CHECK_FALSE(written.contains("scene"));
  CHECK_FALSE(hardpack::packing_to_json(periodic).contains("container"));
}

TEST_CASE("saved file is readable: one position per line, members callers add are kept and ignored") {
  Packing packing;
  packing.dimension = 2;
  packing.box = {4.0, 3.0};
  packing.positions = {0.5, 1.25, 3.75, 0.0};
  packing.radii = {0.5, 0.25};
  json document = hardpack::packing_to_json(packing);
  document["metrics"] = {{"packing_fraction", packing.packing_fraction()}};
  document["contacts"] = json::array({json::array({0, 1, -1e-12})});
  document["provenance"] = {{"version", "0.1.0"}};
  document["interrupted"] = false;

  const std::string path = temporary_path("readable.json");
  hardpack::save_json(path, document);
  const std::string text = read_text(path);
  MESSAGE("saved file:\n" << text);
  CHECK(text.find("\n      [0.5, 1.25],\n") != std::string::npos);
  CHECK(text.find("\"lengths\": [4.0, 3.0]") != std::string::npos);
  CHECK(json::parse(text) == document);
  CHECK(!std::filesystem::exists(path + ".tmp." + std::to_string(::getpid())));

  const Packing loaded = hardpack::load_packing(path);
  CHECK(loaded.positions == packing.positions);
  CHECK(loaded.radii == packing.radii);
  std::filesystem::remove(path);
}

TEST_CASE("validation errors name the field, the requirement and the value") {
  CHECK(validation_message(valid_document()) == "(accepted)");

  const std::vector<std::pair<std::function<void(json&)>, std::string>> cases = {
      {[](json& d) { d["format"] = "xyz"; }, R"(format: must be "hardpack-packing", got "xyz")"},
      {[](json& d) { d.erase("format"); }, "format: is required"},
      {[](json& d) { d["version"] = 2; }, "version: must be 1, got 2"},
      {[](json& d) { d["dimension"] = 4; }, "dimension: must be 2 or 3, got 4"},
      {[](json& d) { d["dimension"] = "3"; }, R"(dimension: must be 2 or 3, got "3")"},
      {[](json& d) { d.erase("box"); }, "box: is required"},
      {[](json& d) { d["box"]["lengths"] = {10, 10}; }, "box.lengths: must have 3 entries, got 2"},
      {[](json& d) { d["box"]["lengths"][1] = 0; }, "box.lengths[1]: must be > 0, got 0"},
      {[](json& d) { d["box"]["lengths"][2] = std::numeric_limits<double>::infinity(); },
       "box.lengths[2]: must be finite, got inf"},
      {[](json& d) { d["box"]["periodic"][2] = false; },
       "particles.positions[2]: particle 2, radius 0.7, crosses the wall z_high (relative gap -0.857143)"},
      {[](json& d) { d["box"]["periodic"][2] = false, d["particles"]["positions"][2][2] = 8; },
       "particles.positions[2]: particle 2, radius 0.7, crosses the wall z_high (relative gap -1)"},
      {[](json& d) { d["box"]["periodic"][2] = false, d["particles"]["positions"][2][2] = 8.5; },
       "particles.positions[2][2]: must lie in [0, L] (walled) with L = 8.0, got 8.5"},
      {[](json& d) { d["container"] = {{"type", "cylinder"}, {"radius", 4}}; },
       "container: the container bounds the box along x, which must then be walled"},
      {[](json& d) { d["container"] = {{"type", "cone"}, {"radius", 4}}; },
       R"(container.type: must be one of "cylinder", "sphere", got "cone")"},
      {[](json& d) {
         d["box"]["periodic"] = {false, false, true};
         d["container"] = {{"type", "cylinder"}, {"radius", 4.5}};
       },
       "particles.positions[0]: particle 0, radius 0.5, crosses the wall container (relative gap -2)"},
      {[](json& d) {
         d["box"]["periodic"] = {false, false, true};
         d["container"] = {{"type", "cylinder"}, {"radius", 5.5}};
       },
       "container: the container (diameter 11) is larger than the box along x (length 10)"},
      {[](json& d) { d["box"]["periodic"][0] = 1; }, "box.periodic[0]: must be a boolean, got 1"},
      {[](json& d) { d["particles"]["radii"] = json::array(); }, "particles.radii: must not be empty"},
      {[](json& d) { d["particles"]["radii"][2] = -0.5; }, "particles.radii[2]: must be > 0, got -0.5"},
      {[](json& d) { d["particles"]["radii"][1] = "big"; }, R"(particles.radii[1]: must be a number, got "big")"},
      {[](json& d) { d["particles"]["radii"][0] = std::numeric_limits<double>::quiet_NaN(); },
       "particles.radii[0]: must be finite, got nan"},
      {[](json& d) { d["particles"]["radii"].push_back(0.5); },
       "particles.positions: must have 4 entries (one per radius), got 3"},
      {[](json& d) { d["particles"]["positions"][1] = {4, 5}; }, "particles.positions[1]: must have 3 entries, got 2"},
      {[](json& d) { d["particles"]["positions"][2][2] = 8; },
       "particles.positions[2][2]: must lie in [0, L) with L = 8.0, got 8"},
      {[](json& d) { d["particles"]["positions"][0][1] = -1e-300; },
       "particles.positions[0][1]: must lie in [0, L) with L = 10.0, got -1e-300"},
      {[](json& d) { d["particles"]["positions"][2][0] = nullptr; },
       "particles.positions[2][0]: must be a number, got null"},
      {[](json& d) { d["particles"] = 5; }, "particles: must be an object, got 5"},
  };
  for (const auto& [mutate, expected] : cases) {
    json document = valid_document();
    mutate(document);
    CHECK(validation_message(document) == expected);
  }
}

TEST_CASE("loading reports the file and what is wrong with it") {
  CHECK_THROWS_AS(hardpack::load_packing(temporary_path("does-not-exist.json")), std::runtime_error);

  const std::string path = temporary_path("broken.json");
  hardpack::save_json(path, json::parse(R"({"format": "hardpack-packing"})"));
  CHECK_THROWS_WITH_AS(hardpack::load_packing(path), (path + ": version: is required").c_str(),
                       hardpack::ValidationError);
  std::ofstream(path) << "{\"format\": ";
  CHECK_THROWS_AS(hardpack::load_packing(path), hardpack::ValidationError);
  std::filesystem::remove(path);
}
