// hardpack analyze on packings with walls: a simple cubic crystal in a box walled along z gets its
// walls section (exact wall contacts, share of the isostatic count, inner region, height profile in
// the CSV), the radical cells bounded by the walls (unit cubes; the statistics on the inner region),
// the sections that assume a periodic box are skipped saying so, the certificate runs with the walls
// as fixed bodies (not jammed: the rows still slide), and the wall options are refused where they do
// not apply; a sphere container's cells overhang it.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "io/packing_json.hpp"
#include "support/cli_analysis.hpp"
#include "support/csv_file.hpp"

using hardpack::testing::analysis_document;
using hardpack::testing::run_cli;
using hardpack::testing::TemporaryDirectory;

namespace {

// 6 x 6 x 6 touching spheres of diameter 1 in a box of side 6, walled along z (the bottom and top
// layers touch the walls).
std::filesystem::path walled_crystal(const TemporaryDirectory& dir, bool walled) {
  hardpack::Packing p;
  p.dimension = 3;
  p.box = {6, 6, 6};
  p.boundary.periodic = {true, true, !walled};
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) {
        p.positions.insert(p.positions.end(), {i + 0.5, j + 0.5, k + 0.5});
        p.radii.push_back(0.5);
      }
  const std::filesystem::path path = dir / (walled ? "walled.json" : "periodic.json");
  hardpack::save_json(path.string(), hardpack::packing_to_json(p));
  return path;
}

}  // namespace

TEST_CASE("analyze: a crystal walled along z: walls section, inner-region order and cells, periodic-only sections skipped, the certificate run") {
  const TemporaryDirectory dir("hardpack-cli-analyze-walls");
  const auto packing = walled_crystal(dir, true);
  const nlohmann::json a = analysis_document(dir, packing, {"--csv", (dir / "csv").string(), "--margin", "2"});
  const nlohmann::json& walls = a.at("walls");
  CHECK(walls.at("wall_contacts").at("total") == 72);
  CHECK(walls.at("wall_contacts").at("by_wall") == nlohmann::json({{"z_low", 36}, {"z_high", 36}}));
  // 3N - 2 + 1 required (x and y translations free); 72 of them are wall contacts.
  CHECK(walls.at("wall_contacts").at("isostatic_required") == 3 * 216 - 1);
  CHECK(walls.at("wall_contacts").at("share_of_isostatic").get<double>() == doctest::Approx(72.0 / 647).epsilon(1e-14));
  CHECK(a.at("contacts").at("contacts") == 3 * 216 - 36);
  CHECK(a.at("contacts").at("isostatic").at("backbone_wall_contacts") == 72);
  // At least 2 diameters from each wall: the layers at z = 2.5 and 3.5.
  CHECK(walls.at("inner_region").at("particles") == 72);
  CHECK(walls.at("inner_region").at("packing_fraction").get<double>() == doctest::Approx(std::numbers::pi / 6).epsilon(1e-14));
  CHECK(a.at("order").at("inner_region").at("particles") == 72);
  // The cells are the unit cubes, cut by the walls: they tile the box; the inner region's 72 cells
  // touch no wall and their phi is pi/6.
  const nlohmann::json& voronoi = a.at("voronoi");
  CHECK(voronoi.at("total_cell_volume").get<double>() == doctest::Approx(216).epsilon(1e-12));
  CHECK(std::abs(voronoi.at("volume_identity").at("relative_difference").get<double>()) < 1e-12);
  CHECK(voronoi.at("cells_used").at("cells") == 72);
  CHECK(voronoi.at("cells_used").at("cells_with_wall_faces") == 0);
  CHECK(voronoi.at("cells_used").at("packing_fraction").get<double>() == doctest::Approx(std::numbers::pi / 6).epsilon(1e-12));
  CHECK(voronoi.at("mean_faces").get<double>() == doctest::Approx(6).epsilon(1e-14));
  CHECK(voronoi.at("k_gamma_fit").at("k").is_null());  // equal cells
  CHECK(a.at("triclinic").at("cells_used").at("particles") == 72);
  const auto cells = hardpack::testing::read_csv_columns(dir / "csv" / "voronoi.csv");
  for (std::size_t i = 0; i < 216; ++i) {
    CAPTURE(i);
    CHECK(cells.at("cell_volume")[i] == doctest::Approx(1).epsilon(1e-12));
    CHECK(cells.at("faces")[i] == 6);
  }
  for (const char* name : {"fabric", "radial", "eos"}) {
    CAPTURE(name);
    CHECK(a.at("skipped").at(name).get<std::string>().find("periodic box") != std::string::npos);
  }
  // The certificate treats the walls as fixed: they stop the columns along z, not the rows' slides
  // along x and y, so the crystal is not jammed and has no jamming forces.
  CHECK(a.at("certify").at("verdict") == "not jammed");
  CHECK(a.at("certify").at("counts").at("backbone_wall_contacts") == 72);
  CHECK(a.at("skipped").at("forces").get<std::string>().find("do not balance") != std::string::npos);
  // The profile's CSV: 60 bins of 0.1 from 0 to 6, integrating to the particles' volume.
  const auto table = hardpack::testing::read_csv_columns(dir / "csv" / "wall_profile_z.csv");
  const std::vector<double>& phi = table.at("packing_fraction");
  REQUIRE(phi.size() == 60);
  double volume = 0;
  for (double x : phi) volume += x * 36 * 0.1;
  CHECK(volume == doctest::Approx(216 * std::numbers::pi / 6).epsilon(1e-12));
}

TEST_CASE("analyze: cells in a sphere container are cut by its tangent planes and overhang it") {
  const TemporaryDirectory dir("hardpack-cli-analyze-walls-sphere");
  // 4 x 4 x 4 spheres of diameter 1, spacing 1.5, in a sphere container of radius 4.5 in a box of side 9.
  hardpack::Packing p;
  p.dimension = 3;
  p.box = {9, 9, 9};
  p.boundary.periodic = {false, false, false};
  p.boundary.container = hardpack::Container{hardpack::Container::Shape::sphere, 2, 4.5};
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        p.positions.insert(p.positions.end(), {2.25 + 1.5 * i, 2.25 + 1.5 * j, 2.25 + 1.5 * k});
        p.radii.push_back(0.5);
      }
  const std::filesystem::path path = dir / "sphere.json";
  hardpack::save_json(path.string(), hardpack::packing_to_json(p));
  const nlohmann::json a = analysis_document(dir, path, {"--only", "voronoi", "--margin", "0"});
  const nlohmann::json& identity = a.at("voronoi").at("volume_identity");
  const double container = 4 * std::numbers::pi * 4.5 * 4.5 * 4.5 / 3;
  const double total = a.at("voronoi").at("total_cell_volume").get<double>();
  CHECK(identity.at("container_volume").get<double>() == doctest::Approx(container).epsilon(1e-14));
  CHECK(identity.at("overhang").get<double>() == doctest::Approx(total - container).epsilon(1e-12));
  CHECK(total > container);
  // The 8 inner spheres' cells are the cubes of side 1.5 around them; the 56 others reach the container.
  CHECK(a.at("voronoi").at("cells_used").at("cells") == 64);
  CHECK(a.at("voronoi").at("cells_used").at("cells_with_wall_faces") == 56);
}

TEST_CASE("analyze: wall options for a periodic packing are errors; its analysis has no walls section") {
  const TemporaryDirectory dir("hardpack-cli-analyze-walls-periodic");
  const auto packing = walled_crystal(dir, false);
  const auto refused = run_cli(dir, {"analyze", packing.string(), "--margin", "3", "--quiet"});
  CHECK(refused.status == 2);
  CHECK(refused.errors.find("--margin, --profile-bin: do not apply: the packing has no walls") != std::string::npos);
  const nlohmann::json a = analysis_document(dir, packing, {"--only", "contacts,order"});
  CHECK_FALSE(a.contains("walls"));
  CHECK(a.at("skipped").empty());
  CHECK_FALSE(a.at("contacts").at("isostatic").contains("backbone_wall_contacts"));
}
