// `hardpack generate --series`: a 3D N = 256 soft scene with a dphi grid writes the series document,
// its CSV (read back: the same columns and values as the JSON, bit for bit), the packings at the
// chosen steps (their packing fraction is the step's phi_J + dphi) and, with matplotlib, four PNGs.
// The physics checked on the CSV: dphi is the grid asked for, phi - dphi is the onset's phi_J, and
// p ~ dphi^(alpha - 1) (O'Hern et al. 2003). Bad series input exits with status 2 naming the key.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "support/csv_file.hpp"
#include "support/matplotlib.hpp"
#include "support/temporary_directory.hpp"
#include "support/text_file.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using hardpack::testing::TemporaryDirectory;

namespace {

int run_generate(const TemporaryDirectory& dir, const std::string& scene, const std::string& options, std::string& errors) {
  std::ofstream(dir / "scene.json") << scene;
  const std::string command = "'" HARDPACK_CLI "' generate '" + (dir / "scene.json").string() + "' -o '" +
                              (dir / "packing.json").string() + "' " + options + " 2>'" + (dir / "stderr.txt").string() + "'";
  const int status = std::system(command.c_str());
  errors = hardpack::testing::read_text(dir / "stderr.txt");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string scene_with(const std::string& series) {
  return R"({"dimension": 3, "seed": 4, "particles": {"count": 256}, "protocol": {"type": "soft", "series": )" + series + "}}";
}

}  // namespace

TEST_CASE("generate --series: 3D N = 256, dphi 1e-5 ... 1e-1, two per decade") {
  const TemporaryDirectory dir("hardpack-soft-series-test");
  std::string errors;
  const fs::path series = dir / "series.json";
  const int status = run_generate(dir, scene_with(R"({"dphi": {"first": 1e-5, "last": 1e-1, "per_decade": 2},
      "packings_at": [0, 8]})"), "--series '" + series.string() + "' --plots '" + (dir / "plots").string() + "'", errors);
  INFO(errors);
  REQUIRE(status == 0);
  CHECK(errors.find("series: 9 steps") != std::string::npos);
  const json document = json::parse(hardpack::testing::read_text(series));
  CHECK(document.at("format") == "hardpack-soft-series");
  const double phi_j = document.at("onset").at("jammed_packing_fraction").get<double>();
  CHECK(phi_j == json::parse(hardpack::testing::read_text(dir / "packing.json"))["metrics"]["soft_onset"]["jammed_packing_fraction"]);

  // The CSV, read back: every JSON column, each value the same double.
  const auto csv = hardpack::testing::read_csv_columns(dir / "series.csv");
  const json& steps = document.at("steps");
  REQUIRE(steps.size() == 9);
  for (const std::string name : document.at("columns")) {
    REQUIRE_MESSAGE(csv.count(name), name);
    REQUIRE(csv.at(name).size() == steps.size());
    for (std::size_t k = 0; k < steps.size(); ++k) {
      if (steps[k][name].is_null())
        CHECK_MESSAGE(std::isnan(csv.at(name)[k]), name << " " << k);
      else
        CHECK_MESSAGE(csv.at(name)[k] == steps[k][name].get<double>(), name << " " << k);
    }
  }
  std::vector<double> dphi, pressure;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    CHECK(csv.at("dphi")[k] == doctest::Approx(1e-5 * std::pow(10.0, k / 2.0)).epsilon(1e-12));
    CHECK(csv.at("phi")[k] - csv.at("dphi")[k] == doctest::Approx(phi_j).epsilon(1e-12));
    dphi.push_back(csv.at("dphi")[k]);
    pressure.push_back(csv.at("pressure")[k]);
  }
  // Harmonic: p ~ dphi^1 (the slope of log p over the lower six steps, to dphi = 3e-3).
  const double slope = std::log(pressure[6] / pressure[0]) / std::log(dphi[6] / dphi[0]);
  MESSAGE("p slope over 1e-5 ... 3e-3: " << slope << "; fits " << document.at("fits").dump());
  CHECK(std::abs(slope - 1) < 0.1);
  CHECK(document.at("fits").at("pressure").at("b").at("value").get<double>() == doctest::Approx(1).epsilon(0.1));
  // C* - 6 ~ dphi^(1/2): one N = 256 packing gives 0.69 (a few contacts decide C* near the onset), so
  // only the exponent's range here; test_soft_series_fits checks 0.5 +- 0.15 averaged over seeds.
  const double a = document.at("fits").at("C_star_excess").at("a").at("value").get<double>();
  CHECK(a > 0.3);
  CHECK(a < 0.9);
  // Eq. 4 with C_0 free on the grid: C_0 = 6 (isostatic at the onset) within 0.1, nu_c = phi_J within 1e-4.
  const json& eq4 = document.at("fits").at("C_star");
  CHECK(std::abs(eq4.at("C_0").at("value").get<double>() - 6) < 0.1);
  CHECK(std::abs(eq4.at("nu_c").at("value").get<double>() - phi_j) < 1e-4);

  // The packings at steps 0 and 8: their packing fraction is the step's phi.
  REQUIRE(document.at("packings").size() == 2);
  for (const json& entry : document.at("packings")) {
    const std::size_t step = entry.at("step");
    const json packing = json::parse(hardpack::testing::read_text(dir / entry.at("file").get<std::string>()));
    CHECK(packing.at("metrics").at("packing_fraction").get<double>() == doctest::Approx(csv.at("phi")[step]).epsilon(1e-12));
    CHECK(packing.at("metrics").at("soft_series_step").at("step") == step);
  }
  if (!hardpack::testing::matplotlib_available()) {
    MESSAGE("skipped the PNG checks: the Python the CLI uses has no matplotlib");
    return;
  }
  for (const char* name : {"C_star.png", "phi_r.png", "pressure.png", "trace_F_V.png"}) {
    CHECK_MESSAGE(fs::exists(dir / "plots" / name), name);
    CHECK(fs::file_size(dir / "plots" / name) > 10000);
  }
}

TEST_CASE("generate --series: bad series input exits with status 2 naming the key, nothing written") {
  const TemporaryDirectory dir("hardpack-soft-series-test");
  const std::string series_option = "--series '" + (dir / "series.json").string() + "'";
  struct Case {
    std::string scene, options, named;
  };
  const std::vector<Case> cases = {
      {scene_with(R"({"dphi": {"per_decade": 0}})"), series_option, "protocol.series.dphi.per_decade"},
      {scene_with(R"({"dphi": {"first": 1e-2, "last": 1e-3}})"), series_option, "protocol.series.dphi.last"},
      {scene_with(R"({"dphi": {}, "packing_fractions": {}})"), series_option, "exactly one of"},
      {scene_with(R"({"packing_fractions": {"turn": 0.4}})"), series_option, "protocol.series.packing_fractions.turn"},
      {scene_with(R"({"dphi": {"per_decade": 1}, "packings_at": [9]})"), series_option, "protocol.series.packings_at[0]"},
      {scene_with(R"({"dphi": {}, "steps": 3})"), series_option, "protocol.series.steps"},
      {scene_with(R"({"dphi": {}})"), "", "needs --series"},
      {R"({"dimension": 3, "particles": {"count": 50}, "protocol": {"type": "soft"}})", series_option, "--series"},
      {scene_with(R"({"dphi": {}})"), "--plots '" + (dir / "plots").string() + "'", "--plots"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.scene);
    std::string errors;
    CHECK(run_generate(dir, c.scene, c.options, errors) == 2);
    CHECK_MESSAGE(errors.find(c.named) != std::string::npos, errors);
    CHECK_FALSE(fs::exists(dir / "packing.json"));
    CHECK_FALSE(fs::exists(dir / "series.json"));
  }
}
