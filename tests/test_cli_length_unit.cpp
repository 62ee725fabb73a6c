// The length unit of `hardpack generate`'s packing file (scene key output.length_unit). The run is
// the same in both units: the final-diameter file is the initial-diameter one with every length
// divided by its mean diameter, so a jammed monodisperse packing has d = 1 exactly as users expect,
// the dimensionless metrics (phi, contacts, rattlers) are the same, and `convert --scale` with the
// recorded factor takes the file back to the initial unit.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/geometry.hpp"
#include "core/packing.hpp"
#include "io/packing_json.hpp"
#include "support/brute_force_overlap.hpp"
#include "support/cli_process.hpp"
#include "support/temporary_directory.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using hardpack::testing::run_cli;
using hardpack::testing::TemporaryDirectory;

namespace {

json read_json(const fs::path& path) { return json::parse(hardpack::testing::read_text(path)); }

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

double mean_diameter(const hardpack::Packing& packing) {
  double sum = 0;
  for (double r : packing.radii) sum += 2 * r;
  return sum / static_cast<double>(packing.size());
}

// Largest |a - b| / max(1, |b|) over box, radii and positions, positions compared through the
// periodic image (a coordinate that rounds to L is written as 0).
double largest_relative_difference(const hardpack::Packing& a, const hardpack::Packing& b) {
  double largest = 0;
  const auto compare = [&](double x, double y) { largest = std::max(largest, std::abs(x - y) / std::max(1.0, std::abs(y))); };
  for (std::size_t k = 0; k < b.box.size(); ++k) compare(a.box[k], b.box[k]);
  for (std::size_t i = 0; i < b.radii.size(); ++i) compare(a.radii[i], b.radii[i]);
  for (std::size_t k = 0; k < b.positions.size(); ++k) {
    const double length = b.box[k % b.dimension];
    compare(b.positions[k] + hardpack::testing::nearest_separation(a.positions[k] - b.positions[k], length), b.positions[k]);
  }
  return largest;
}

}  // namespace

TEST_CASE("a jammed monodisperse 3D packing in final mean diameters: d = 1, same phi, contacts and rattlers") {
  const TemporaryDirectory dir("hardpack-length-unit-test");
  const std::string scene_text = R"("dimension": 3, "seed": 4, "particles": {"count": 64})";
  write_text(dir / "final.scene.json", "{" + scene_text + "}");  // the default unit
  write_text(dir / "initial.scene.json", "{" + scene_text + R"(, "output": {"length_unit": "initial_mean_diameter"}})");
  for (const char* name : {"final", "initial"}) {
    const auto outcome = run_cli(dir, {"generate", (dir / (std::string(name) + ".scene.json")).string(), "-o",
                                       (dir / (std::string(name) + ".json")).string(), "--quiet"}, 300);
    INFO(outcome.errors);
    REQUIRE(outcome.status == 0);
  }
  const json final_document = read_json(dir / "final.json"), initial_document = read_json(dir / "initial.json");
  const hardpack::Packing final_packing = hardpack::packing_from_json(final_document), initial_packing = hardpack::packing_from_json(initial_document);
  REQUIRE(final_packing.size() == 64);
  REQUIRE(initial_packing.size() == 64);

  // The file says its unit, and the scene as run says which was asked for.
  CHECK(final_document.at("scene").at("output").at("length_unit") == "final_mean_diameter");
  CHECK(initial_document.at("scene").at("output").at("length_unit") == "initial_mean_diameter");
  const json& final_units = final_document.at("units");
  const json& initial_units = initial_document.at("units");
  CHECK(final_units.at("length") == "final_mean_diameter");
  CHECK(initial_units.at("length") == "initial_mean_diameter");
  CHECK(initial_units.at("initial_mean_diameter").get<double>() == 1.0);
  CHECK(initial_units.at("to_initial_mean_diameter").get<double>() == 1.0);

  // Same run: the initial-unit file's mean diameter is the factor the final-unit file records, and
  // the recorded initial diameter is its inverse. A jammed monodisperse packing from phi = 0.3
  // grows its diameter by (0.64 / 0.3)^(1/3) = 1.29.
  const double grown = mean_diameter(initial_packing);
  CHECK(grown == doctest::Approx(std::cbrt(0.64 / 0.3)).epsilon(0.02));
  const double factor = final_units.at("to_initial_mean_diameter").get<double>();
  CHECK(factor == doctest::Approx(grown).epsilon(1e-15));
  CHECK(final_units.at("initial_mean_diameter").get<double>() * factor == doctest::Approx(1).epsilon(1e-15));

  // d = 1 to round-off, every particle; the box holds N (pi / 6) / phi of volume, phi as recorded.
  CHECK(mean_diameter(final_packing) == doctest::Approx(1).epsilon(1e-15));
  for (double r : final_packing.radii) CHECK(std::abs(2 * r - 1) <= 4e-16);
  const double phi = final_document.at("metrics").at("packing_fraction").get<double>();
  double volume = 1;
  for (double length : final_packing.box) volume *= length;
  CHECK(64 * hardpack::ball_volume(3, 0.5) / volume == doctest::Approx(phi).epsilon(1e-14));
  CHECK(phi == doctest::Approx(0.64).epsilon(0.03));
  CHECK(hardpack::testing::smallest_relative_gap(final_packing) >= -1e-12);

  // Dimensionless results: identical in both units.
  CHECK(final_document.at("metrics").at("packing_fraction") == initial_document.at("metrics").at("packing_fraction"));
  CHECK(final_document.at("metrics").at("rattlers") == initial_document.at("metrics").at("rattlers"));
  CHECK(final_document.at("metrics").at("contacts") == initial_document.at("metrics").at("contacts"));
  CHECK(final_document.at("contacts") == initial_document.at("contacts"));
  CHECK(final_document.at("metrics").at("reduced_pressure") == initial_document.at("metrics").at("reduced_pressure"));

  // Every length divided by one factor: the final-unit packing times the factor is the initial one.
  CHECK(largest_relative_difference(final_packing, initial_packing) > 0.1);  // the units do differ
  const auto converted = run_cli(dir, {"convert", (dir / "final.json").string(), (dir / "back.json").string(),
                                       "--scale", json(factor).dump()}, 60);
  INFO(converted.errors);
  REQUIRE(converted.status == 0);
  CHECK(largest_relative_difference(hardpack::packing_from_json(read_json(dir / "back.json")), initial_packing) <= 1e-15);
}

TEST_CASE("bad output.length_unit: exit 2 naming the key, no output") {
  const TemporaryDirectory dir("hardpack-length-unit-test");
  struct Bad {
    std::string output, named;
  };
  for (const Bad& bad : {Bad{R"({"length_unit": "metre"})", "output.length_unit"},
                         Bad{R"({"length_unit": 1})", "output.length_unit"},
                         Bad{R"({"length": "final_mean_diameter"})", "output.length"},
                         Bad{R"("final_mean_diameter")", "output"}}) {
    CAPTURE(bad.output);
    write_text(dir / "scene.json", R"({"dimension": 2, "particles": {"count": 10}, "output": )" + bad.output + "}");
    const auto outcome = run_cli(dir, {"generate", (dir / "scene.json").string(), "-o", (dir / "out.json").string(), "--quiet"}, 60);
    CAPTURE(outcome.errors);
    CHECK(outcome.status == 2);
    CHECK(outcome.errors.find(bad.named) != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "out.json"));
  }
}

TEST_CASE("enumerate writes its representatives in the scene's unit; the classes do not depend on it") {
  const TemporaryDirectory dir("hardpack-length-unit-test");
  const std::string scene_text = R"("dimension": 2, "seed": 3,
    "particles": {"count": 6, "distribution": {"type": "bidisperse", "ratio": 1.4}},
    "protocol": {"type": "ls", "stop": {"reduced_pressure": 1e8}})";
  write_text(dir / "final.scene.json", "{" + scene_text + "}");
  write_text(dir / "initial.scene.json", "{" + scene_text + R"(, "output": {"length_unit": "initial_mean_diameter"}})");
  for (const char* name : {"final", "initial"}) {
    const auto outcome = run_cli(dir, {"enumerate", (dir / (std::string(name) + ".scene.json")).string(), "--trials", "12",
                                       "-o", (dir / (std::string(name) + ".json")).string(), "--quiet"}, 300);
    INFO(outcome.errors);
    REQUIRE(outcome.status == 0);
  }
  const json final_result = read_json(dir / "final.json"), initial_result = read_json(dir / "initial.json");
  REQUIRE(final_result["classes"].size() == initial_result["classes"].size());
  for (std::size_t c = 0; c < final_result["classes"].size(); ++c) {
    const json& f = final_result["classes"][c];
    const json& i = initial_result["classes"][c];
    CHECK(f["packing_fraction"] == i["packing_fraction"]);
    CHECK(f["count"] == i["count"]);
    const hardpack::Packing final_packing = hardpack::packing_from_json(f["representative"]);
    const hardpack::Packing initial_packing = hardpack::packing_from_json(i["representative"]);
    CHECK(mean_diameter(final_packing) == doctest::Approx(1.0).epsilon(1e-14));
    CHECK(f["representative"]["units"]["length"] == "final_mean_diameter");
    const double back = f["representative"]["units"]["to_initial_mean_diameter"];
    CHECK(back == doctest::Approx(mean_diameter(initial_packing)).epsilon(1e-14));
  }
}
