// hardpack analyze on packings of non-spherical particles: touching lattices of ellipses and
// spherocylinders get the shapes section (contacts along the true surfaces, z against 2 d_f,
// rattlers, phi, nematic S and director, the per-particle table), every sphere section is skipped
// saying so, the options of those sections are refused, and sphere packings have no shapes section.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "io/packing_json.hpp"
#include "support/cli_analysis.hpp"
#include "support/csv_file.hpp"
#include "test_shapes_support.hpp"

using hardpack::testing::analysis_document;
using hardpack::testing::run_cli;
using hardpack::testing::TemporaryDirectory;

namespace {

// The lattice of tests/test_shapes_support.hpp as a packing file dir/name.
std::filesystem::path lattice_file(const TemporaryDirectory& dir, const std::string& name, int dimension,
                                   hardpack::ParticleShape shape, const std::vector<double>& spacing, int n,
                                   const std::vector<double>& orientation) {
  const std::filesystem::path path = dir / name;
  hardpack::save_json(path.string(),
                      hardpack::packing_to_json(hardpack::testing::aligned_lattice(dimension, shape, spacing, n, orientation)));
  return path;
}

}  // namespace

TEST_CASE("analyze: touching ellipses on a lattice: the shapes section, the sphere sections skipped") {
  const TemporaryDirectory dir("analyze-shapes");
  const double aspect = 1.8;
  const auto path = lattice_file(dir, "ellipses.json", 2, {hardpack::ShapeKind::ellipse, aspect}, {2 * aspect, 2}, 6, {0});
  const std::filesystem::path csv = dir / "csv";
  const nlohmann::json a = analysis_document(dir, path, {"--gap-tolerance", "1e-9", "--csv", csv.string()});
  const nlohmann::json& s = a.at("shapes");
  CHECK(s.at("shape").at("type") == "ellipse");
  CHECK(s.at("degrees_of_freedom") == 3);
  CHECK(s.at("isostatic_coordination") == 6);
  CHECK(s.at("contacts") == 72);  // end to end along x and side by side along y
  CHECK(s.at("rattlers") == 0);   // 4 contacts = d_f + 1
  CHECK(s.at("backbone_coordination").get<double>() == doctest::Approx(4));
  CHECK(s.at("isostatic").at("required") == 3 * 36 - 2 + 1);
  CHECK(s.at("isostatic").at("backbone") == "hypostatic");
  CHECK(s.at("packing_fraction").get<double>() == doctest::Approx(std::numbers::pi / 4));
  CHECK(a.at("packing_fraction").get<double>() == doctest::Approx(std::numbers::pi / 4));
  CHECK(s.at("nematic").at("S").get<double>() == doctest::Approx(1));
  CHECK(s.at("nematic").at("director").at(0).get<double>() == doctest::Approx(1));
  CHECK(s.at("P_z").at("all").at(4).get<double>() == doctest::Approx(1));
  for (const char* name : {"contacts", "fabric", "radial", "order", "voronoi", "eos", "certify", "forces"}) {
    CAPTURE(name);
    CHECK(a.at("skipped").at(name).get<std::string>().find("assumes spheres") != std::string::npos);
    CHECK_FALSE(a.contains(name));
  }
  CHECK(a.at("overlaps").at("pairs") == 0);
  auto table = hardpack::testing::read_csv_columns(csv / "shapes.csv");
  CHECK(table["axis_x"].size() == 36);
  CHECK(table["axis_x"].at(7) == doctest::Approx(1));
  CHECK(table["contacts"].at(7) == 4);

  // Turned by 90 degrees the ellipses overlap along y: the overlap warning counts them along the surfaces.
  const auto turned = lattice_file(dir, "turned.json", 2, {hardpack::ShapeKind::ellipse, aspect}, {2 * aspect, 2}, 6,
                                   {std::numbers::pi / 2});
  const nlohmann::json t = analysis_document(dir, turned, {"--gap-tolerance", "1e-9"});
  CHECK(t.at("overlaps").at("pairs") == 36);
  CHECK(t.at("shapes").at("nematic").at("director").at(1).get<double>() == doctest::Approx(1));
}

TEST_CASE("analyze: spherocylinders on a lattice, 6 contacts each against 2 d_f = 10; --only and refused options") {
  const TemporaryDirectory dir("analyze-shapes");
  const double aspect = 2.5;
  const auto path =
      lattice_file(dir, "rods.json", 3, {hardpack::ShapeKind::spherocylinder, aspect}, {2, 2, 2 * aspect}, 4, {1, 0, 0, 0});
  const nlohmann::json a = analysis_document(dir, path, {"--gap-tolerance", "1e-9"});
  const nlohmann::json& s = a.at("shapes");
  CHECK(s.at("isostatic_coordination") == 10);
  CHECK(s.at("backbone_coordination").get<double>() == doctest::Approx(6));
  CHECK(s.at("rattlers") == 0);
  CHECK(s.at("nematic").at("S").get<double>() == doctest::Approx(1));
  CHECK(s.at("nematic").at("director").at(2).get<double>() == doctest::Approx(1));
  CHECK(s.at("packing_fraction").get<double>() ==
        doctest::Approx((4 * std::numbers::pi / 3 + std::numbers::pi * 2 * (aspect - 1)) / (2 * 2 * 2 * aspect)));

  // --only a sphere section: it is skipped saying why, exit 0, and no shapes section runs.
  const nlohmann::json only = analysis_document(dir, path, {"--only", "contacts"});
  CHECK(only.at("skipped").at("contacts").get<std::string>().find("spherocylinder") != std::string::npos);
  CHECK_FALSE(only.contains("shapes"));

  // The options of the sphere sections do not apply.
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"--nearest", "6"}, {"--rattlers", "iterative"}}) {
    std::vector<std::string> args{"analyze", path.string(), "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto outcome = run_cli(dir, args);
    CHECK(outcome.status == 2);
    CHECK(outcome.errors.find(extra[0] + ": do not apply") != std::string::npos);
    CHECK(outcome.errors.find("spherocylinder") != std::string::npos);
  }
}

TEST_CASE("analyze: a sphere packing has no shapes section; --only shapes says why") {
  const TemporaryDirectory dir("analyze-shapes");
  const auto path = lattice_file(dir, "disks.json", 2, {}, {2, 2}, 4, {});
  const nlohmann::json a = analysis_document(dir, path, {"--only", "contacts"});
  CHECK(a.contains("contacts"));
  CHECK_FALSE(a.contains("shapes"));
  CHECK(a.at("skipped").empty());
  const nlohmann::json only = analysis_document(dir, path, {"--only", "shapes"});
  CHECK(only.at("skipped").at("shapes").get<std::string>().find("spheres") != std::string::npos);
}
