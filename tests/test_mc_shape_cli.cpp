// Shapes through the CLI: the example scene runs, twice to the same packing (its extended XYZ byte for
// byte, its document but for the timings equal), with the shape, orientations and rotation acceptance
// in the file; protocols and commands that take spheres only refuse shapes with exit 2 naming
// particles.shape; render draws the shapes.
#include <doctest/doctest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_process.hpp"

namespace {

using hardpack::testing::read_text;
using hardpack::testing::run_cli;
using hardpack::testing::TemporaryDirectory;
using hardpack::testing::write_text;
using nlohmann::json;

const std::string example = HARDPACK_SOURCE_DIR "/data/scenes/mc-ellipses-2d.json";

json without_timings(json document) {
  document.erase("provenance");
  return document;
}

}  // namespace

TEST_CASE("the example ellipse scene: same seed, same packing; the file holds the shape and orientations") {
  TemporaryDirectory dir("hardpack-mc-shape-cli");
  const std::string first = (dir / "first.json").string(), second = (dir / "second.json").string();
  REQUIRE(run_cli(dir, {"generate", example, "-o", first, "-q"}, 300).status == 0);
  REQUIRE(run_cli(dir, {"generate", example, "-o", second, "-q"}, 300).status == 0);
  const json a = json::parse(read_text(first)), b = json::parse(read_text(second));
  CHECK(without_timings(a) == without_timings(b));
  CHECK(a.at("shape") == json{{"type", "ellipse"}, {"aspect", 1.5}});
  CHECK(a.at("scene").at("particles").at("shape") == a.at("shape"));
  CHECK(a.at("particles").at("orientations").size() == 200);
  CHECK(a.at("metrics").contains("rotation_acceptance"));
  CHECK_FALSE(a.at("metrics").contains("jamming_certificate"));
  // Ellipses have d_f = 3 (two translations, one rotation): isostatic at z = 2 d_f = 6, not 2 d.
  CHECK(a.at("metrics").at("coordination").at("isostatic_value").get<double>() == 6.0);
  // Bidisperse 1:1.4 ellipses of aspect 1.5 after 2000 iterations: a dense disordered packing.
  CHECK(a.at("metrics").at("packing_fraction").get<double>() > 0.7);
  CHECK(a.at("metrics").at("packing_fraction").get<double>() < 0.92);
  REQUIRE(run_cli(dir, {"convert", first, (dir / "first.xyz").string()}).status == 0);
  REQUIRE(run_cli(dir, {"convert", second, (dir / "second.xyz").string()}).status == 0);
  CHECK(read_text(dir / "first.xyz") == read_text(dir / "second.xyz"));
  const auto render = run_cli(dir, {"render", first, "-o", (dir / "ellipses.png").string()}, 300);
  if (render.errors.find("matplotlib") == std::string::npos) {
    CHECK(render.status == 0);
    CHECK(std::filesystem::file_size(dir / "ellipses.png") > 1000);
  }
}

TEST_CASE("protocols and commands for spheres refuse shapes with exit 2, naming particles.shape") {
  TemporaryDirectory dir("hardpack-mc-shape-refusals");
  const json shape = {{"type", "spherocylinder"}, {"aspect", 1.4}};
  for (const char* protocol : {"ls", "soft"}) {
    json scene = {{"dimension", 3}, {"particles", {{"count", 20}, {"shape", shape}}}, {"protocol", {{"type", protocol}}}};
    write_text(dir / "scene.json", scene.dump());
    const auto outcome = run_cli(dir, {"generate", (dir / "scene.json").string(), "-o", (dir / "out.json").string()});
    CHECK(outcome.status == 2);
    CHECK(outcome.errors.find("particles.shape: \"spherocylinder\" particles are grown by the mc protocol only") !=
          std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "out.json"));
  }
  json mc = {{"dimension", 3}, {"particles", {{"count", 20}, {"shape", shape}}}, {"protocol", {{"type", "mc"}, {"iterations", 10}}}};
  write_text(dir / "mc.json", mc.dump());
  const auto enumerate = run_cli(dir, {"enumerate", (dir / "mc.json").string(), "--trials", "2", "-o", (dir / "e.json").string()});
  CHECK(enumerate.status == 2);
  CHECK(enumerate.errors.find("particles.shape: enumeration classifies packings of spheres") != std::string::npos);
  const auto certify = run_cli(dir, {"generate", (dir / "mc.json").string(), "-o", (dir / "out.json").string(), "--certify"});
  CHECK(certify.status == 2);
  CHECK(certify.errors.find("--certify:") != std::string::npos);
  REQUIRE(run_cli(dir, {"generate", (dir / "mc.json").string(), "-o", (dir / "out.json").string(), "-q"}).status == 0);
  const auto csv = run_cli(dir, {"convert", (dir / "out.json").string(), (dir / "out.csv").string()});
  CHECK(csv.status == 2);
  CHECK(csv.errors.find("csv files cannot hold spherocylinder particles") != std::string::npos);
  const auto slice = run_cli(dir, {"render", (dir / "out.json").string(), "-o", (dir / "p.png").string(), "--view", "slice"});
  CHECK(slice.status == 2);
  CHECK(slice.errors.find("--view slice: spherocylinder particles are drawn as seen along z only") != std::string::npos);
}
