// `hardpack generate` with the soft protocol: a small 2D bidisperse scene gives a packing file at its
// jamming onset (isostatic backbone, the bracket in its metrics); a bad potential exits with status 2
// naming the key, without an output.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "support/cli_child.hpp"
#include "support/temporary_directory.hpp"
#include "support/text_file.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

int run_cli(const hardpack::testing::TemporaryDirectory& dir, const std::string& scene, const fs::path& output, std::string& errors) {
  const fs::path scene_path = dir / "scene.json", errors_path = dir / "stderr.txt";
  std::ofstream(scene_path) << scene;
  const std::string command = "'" HARDPACK_CLI "' generate '" + scene_path.string() + "' -o '" + output.string() +
                              "' --quiet 2>'" + errors_path.string() + "'";
  const int status = std::system(command.c_str());
  errors = hardpack::testing::read_text(errors_path);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("generate: soft protocol, 2D bidisperse N = 100") {
  const hardpack::testing::TemporaryDirectory dir("hardpack-soft-test");
  const fs::path output = dir / "packing.json";
  std::string errors;
  const int status = run_cli(dir, R"({"dimension": 2, "seed": 3, "particles": {"count": 100,
      "distribution": {"type": "bidisperse", "ratio": 1.4}}, "protocol": {"type": "soft"}})", output, errors);
  INFO(errors);
  REQUIRE(status == 0);
  const json document = json::parse(hardpack::testing::read_text(output));
  const json& onset = document.at("metrics").at("soft_onset");
  MESSAGE(onset.dump());
  CHECK(onset.at("unjammed_packing_fraction").get<double>() < onset.at("jammed_packing_fraction").get<double>());
  CHECK(onset.at("jammed_packing_fraction").get<double>() > 0.8);
  CHECK(onset.at("jammed_packing_fraction").get<double>() < 0.87);
  CHECK(onset.at("energy_per_particle").get<double>() > 1e-16);
  CHECK(onset.at("energy_per_particle").get<double>() < 2e-16);
  const json& isostatic = document.at("metrics").at("isostatic");
  MESSAGE(isostatic.dump());
  CHECK(std::abs(isostatic.at("excess_contacts").get<long>()) <= 1);
  CHECK(document.at("scene").at("protocol").at("type") == "soft");
}

TEST_CASE("generate: a bad soft potential exits with status 2 naming the key, no output") {
  const hardpack::testing::TemporaryDirectory dir("hardpack-soft-test");
  const fs::path output = dir / "packing.json";
  std::string errors;
  const int status = run_cli(dir, R"({"dimension": 3, "particles": {"count": 50},
      "protocol": {"type": "soft", "potential": {"alpha": 0.5}}})", output, errors);
  CHECK(status == 2);
  CHECK(errors.find("protocol.potential.alpha") != std::string::npos);
  CHECK_FALSE(fs::exists(output));
}

TEST_CASE("generate: SIGINT during the soft onset exits 130 at once, nothing written") {
  const hardpack::testing::TemporaryDirectory dir("hardpack-soft-test");
  const fs::path scene = dir / "scene.json", output = dir / "packing.json";
  // 3D N = 4000: the onset takes minutes, so the signal comes during it.
  std::ofstream(scene) << R"({"dimension": 3, "particles": {"count": 4000}, "protocol": {"type": "soft"}})";
  hardpack::testing::CliChild child({"generate", scene.string(), "-o", output.string()}, dir / "stderr.txt");
  REQUIRE(child.started());
  REQUIRE(child.wait_for("soft onset phi", std::chrono::seconds(120)));
  const auto exit = child.interrupt(SIGINT, std::chrono::seconds(30));
  INFO(child.errors());
  CHECK(exit.status == 130);
  CHECK(child.errors().find("interrupted during the soft jamming onset") != std::string::npos);
  CHECK_FALSE(fs::exists(output));
}

TEST_CASE("generate: soft protocol in a walled 2D box, and a pile under gravity on its floor") {
  const hardpack::testing::TemporaryDirectory dir("hardpack-soft-test");
  const fs::path output = dir / "packing.json";
  std::string errors;
  SUBCASE("onset between walls") {
    const int status = run_cli(dir, R"({"dimension": 2, "seed": 4, "particles": {"count": 60,
        "distribution": {"type": "bidisperse", "ratio": 1.4}}, "box": {"periodic": false}, "protocol": {"type": "soft"}})",
                               output, errors);
    INFO(errors);
    REQUIRE(status == 0);
    const json document = json::parse(hardpack::testing::read_text(output));
    const json& onset = document.at("metrics").at("soft_onset");
    MESSAGE(onset.dump());
    const json& walls = onset.at("wall_pressures");
    CHECK(walls.size() == 4);
    // A static packing: P d V = sum_a L_a F_a, the virial pressure is the mean wall pressure.
    const double mean_wall = (walls.at("x_low").get<double>() + walls.at("y_low").get<double>()) / 2;
    CHECK(onset.at("pressure").get<double>() == doctest::Approx(mean_wall).epsilon(1e-7));
    CHECK(document.at("box").at("periodic") == json::array({false, false}));
  }
  SUBCASE("settled under gravity") {
    const int status = run_cli(dir, R"({"dimension": 2, "seed": 4, "particles": {"count": 30},
        "box": {"periodic": [true, false], "lengths": [6, 12]}, "protocol": {"type": "soft", "gravity": 0.01}})",
                               output, errors);
    INFO(errors);
    REQUIRE(status == 0);
    const json document = json::parse(hardpack::testing::read_text(output));
    const json& settled = document.at("metrics").at("soft_settled");
    MESSAGE(settled.dump());
    // The floor carries the weight 30 g over its length 6 (in <sigma> = 1).
    CHECK(settled.at("wall_pressures").at("y_low").get<double>() == doctest::Approx(30 * 0.01 / 6).epsilon(1e-9));
    CHECK(settled.at("wall_pressures").at("y_high").get<double>() == 0);
  }
}

TEST_CASE("generate: soft gravity along a periodic axis exits with status 2 naming protocol.gravity") {
  const hardpack::testing::TemporaryDirectory dir("hardpack-soft-test");
  const fs::path output = dir / "packing.json";
  std::string errors;
  const int status = run_cli(dir, R"({"dimension": 2, "particles": {"count": 30}, "box": {"periodic": [false, true]},
      "protocol": {"type": "soft", "gravity": 0.01}})", output, errors);
  CHECK(status == 2);
  CHECK(errors.find("protocol.gravity: acts along -y, which must be walled") != std::string::npos);
  CHECK_FALSE(fs::exists(output));
}
