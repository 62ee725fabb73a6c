// Every interop format keeps a packing to the precision it holds: JSON -> format -> JSON is bit-exact
// for the text formats (17 significant digits) and the binary .xyzd positions; .xyzd radii come back
// through a porosity, to a few ulp. 2D packings survive the three-coordinate formats. PackingGeneration's
// own output (a real jammed packing made elsewhere) imports with the final diameters.
#include <doctest/doctest.h>

#include "support/bit_identical.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <boost/random/uniform_real_distribution.hpp>
#include <nlohmann/json.hpp>

#include "core/geometry.hpp"
#include "core/random.hpp"
#include "interop/format_dispatch.hpp"
#include "interop/text_lines.hpp"
#include "interop/xyzd.hpp"
#include "io/packing_json.hpp"
#include "scene/scene.hpp"
#include "support/brute_force_overlap.hpp"
#include "support/jittered_crystal.hpp"
#include "support/lattices.hpp"
#include "support/temporary_directory.hpp"

namespace fs = std::filesystem;
using hardpack::Packing;
using hardpack::PackingFormat;

namespace {

using hardpack::testing::jittered_crystal;

using hardpack::testing::bit_identical;

double largest_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double largest = 0;
  for (std::size_t k = 0; k < a.size(); ++k) largest = std::max(largest, std::abs(a[k] - b[k]) / std::abs(b[k]));
  return largest;
}

const fs::path example_dir = fs::path(HARDPACK_SOURCE_DIR) / "../shared/data/external/packing-generation-example";

}  // namespace

TEST_CASE("JSON -> format -> JSON keeps positions and radii bit for bit (text formats, 17 digits)") {
  const hardpack::testing::TemporaryDirectory dir("hardpack-interop-round-trip");
  const std::vector<std::pair<PackingFormat, std::string>> formats = {
      {PackingFormat::lammps_data, "packing.data"}, {PackingFormat::lammps_dump, "packing.dump"},
      {PackingFormat::extended_xyz, "packing.xyz"}, {PackingFormat::csv, "packing.csv"},
      {PackingFormat::text, "packing.txt"}};
  for (int dimension : {2, 3}) {
    const Packing original = jittered_crystal(dimension, 40 + dimension);
    const std::string json_path = (dir / ("original-" + std::to_string(dimension) + ".json")).string();
    hardpack::export_packing(json_path, PackingFormat::json, original, {});
    for (const auto& [format, name] : formats) {
      CAPTURE(dimension);
      CAPTURE(name);
      const std::string path = (dir / name).string();
      REQUIRE(hardpack::packing_format_of_path(path) == format);
      const Packing from_json = hardpack::import_packing(json_path, PackingFormat::json, {}).packing;
      hardpack::export_packing(path, format, from_json, {});
      const hardpack::ImportedPacking back = hardpack::import_packing(path, format, {});
      hardpack::export_packing(json_path + ".back.json", PackingFormat::json, back.packing, {});
      const Packing round = hardpack::import_packing(json_path + ".back.json", PackingFormat::json, {}).packing;
      CHECK(round.dimension == dimension);
      CHECK(bit_identical(round.box, original.box));
      CHECK(bit_identical(round.positions, original.positions));
      CHECK(bit_identical(round.radii, original.radii));
      CHECK(back.origins.size() == original.size());
    }
  }
}

TEST_CASE(".xyzd round trip: positions bit for bit, radii through the .nfo porosity to 1e-15") {
  const hardpack::testing::TemporaryDirectory dir("hardpack-interop-xyzd");
  const Packing original = jittered_crystal(3, 7);
  const std::string path = (dir / "packing.xyzd").string();
  hardpack::export_packing(path, PackingFormat::xyzd, original, {});
  CHECK(fs::file_size(path) == 32 * original.size());
  CHECK(fs::exists(dir / "packing.nfo"));
  const Packing back = hardpack::import_packing(path, PackingFormat::xyzd, {}).packing;
  CHECK(bit_identical(back.box, original.box));
  CHECK(bit_identical(back.positions, original.positions));
  CHECK(largest_relative_difference(back.radii, original.radii) < 1e-15);

  hardpack::ReadOptions stored;
  stored.xyzd_diameters = hardpack::XyzdDiameters::stored;
  CHECK(bit_identical(hardpack::import_packing(path, PackingFormat::xyzd, stored).packing.radii, original.radii));

  // The 2D packing has no .xyzd form: refused, nothing written.
  CHECK_THROWS_AS(hardpack::export_packing((dir / "flat.xyzd").string(), PackingFormat::xyzd, jittered_crystal(2, 1), {}),
                  hardpack::ValidationError);
  CHECK_FALSE(fs::exists(dir / "flat.xyzd"));
}

TEST_CASE("PackingGeneration's packing.xyzd: 10000 spheres, final diameters from the .nfo, the closest pair touching") {
  const fs::path path = example_dir / "packing.xyzd";
  if (!fs::exists(path)) {
    MESSAGE("skipped: " << path.string() << " is absent (the shared reference data is not beside the checkout)");
    return;
  }
  const hardpack::ImportedPacking imported = hardpack::import_packing(path.string(), PackingFormat::xyzd, {});
  MESSAGE(imported.note);
  const Packing& packing = imported.packing;
  REQUIRE(packing.size() == 10000);
  CHECK(packing.dimension == 3);
  for (double length : packing.box) CHECK(length == 20.0823593086113);  // packing.nfo "Dimensions:"
  // The .nfo's final porosity, 0.353520964812133.
  CHECK(packing.packing_fraction() == doctest::Approx(1 - 0.353520964812133).epsilon(1e-13));
  // The contact method scales the diameters until the closest pair touches: an independent all-pairs
  // check finds it touching and none overlapping.
  hardpack::ReadOptions by_contact;
  by_contact.xyzd_diameters = hardpack::XyzdDiameters::contact;
  const Packing touching = hardpack::import_packing(path.string(), PackingFormat::xyzd, by_contact).packing;
  const hardpack::testing::PairGap closest = hardpack::testing::closest_pair(touching);
  MESSAGE("closest pair " << closest.i << ", " << closest.j << ": relative gap " << closest.gap);
  CHECK(std::abs(closest.gap) < 1e-12);
  // The .nfo's porosity (15 digits) is the run's: it sizes the spheres 1.7e-8 larger than touching.
  const double difference = largest_relative_difference(packing.radii, touching.radii);
  MESSAGE("porosity and contact diameters differ by " << difference);
  CHECK(difference < 1e-7);
  // The stored diameters are all 0.999191402262141 (before the final scaling).
  hardpack::ReadOptions stored;
  stored.xyzd_diameters = hardpack::XyzdDiameters::stored;
  CHECK(hardpack::import_packing(path.string(), PackingFormat::xyzd, stored).packing.radii[0] == 0.999191402262141 / 2);

  // The run's initial configuration has no .nfo: the box comes from generation.conf.
  const fs::path initial = example_dir / "packing_initial.xyzd";
  const Packing start = hardpack::import_packing(initial.string(), PackingFormat::xyzd, stored).packing;
  CHECK(start.size() == 10000);
  CHECK(start.box[2] == 20.0823593086113);
  CHECK(start.radii[0] == 0.5);
}

TEST_CASE("hardpack convert: JSON -> LAMMPS data -> JSON through the command, schema-valid, with provenance") {
  const hardpack::testing::TemporaryDirectory dir("hardpack-interop-convert");
  const Packing original = jittered_crystal(3, 9);
  const fs::path json_in = dir / "in.json", data = dir / "packing.data", json_out = dir / "out.json";
  hardpack::export_packing(json_in.string(), PackingFormat::json, original, {});
  auto convert = [&](const fs::path& from, const fs::path& to) {
    const std::string command = "'" HARDPACK_CLI "' convert '" + from.string() + "' '" + to.string() + "' 2>/dev/null";
    return std::system(command.c_str());
  };
  REQUIRE(convert(json_in, data) == 0);
  REQUIRE(convert(data, json_out) == 0);
  std::ifstream in(json_out);
  const nlohmann::json document = nlohmann::json::parse(in);
  CHECK(document.at("provenance").at("input_format") == "lammps-data");
  CHECK(document.at("provenance").at("inputs") == nlohmann::json({data.string()}));
  const Packing back = hardpack::packing_from_json(document);
  CHECK(bit_identical(back.positions, original.positions));
  CHECK(bit_identical(back.radii, original.radii));

  const fs::path schema = fs::path(HARDPACK_SOURCE_DIR) / "data/schema/packing.schema.json";
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  if (std::system((python + " -c 'import jsonschema' 2>/dev/null").c_str()) != 0) {
    MESSAGE("skipped the JSON Schema check: python3 cannot import jsonschema (Debian package python3-jsonschema)");
    return;
  }
  const std::string validate = python + " -c \"import json, sys, jsonschema; jsonschema.validate(json.load(open(sys.argv[1])), "
                               "json.load(open(sys.argv[2])))\" '" + json_out.string() + "' '" + schema.string() + "'";
  CHECK(std::system(validate.c_str()) == 0);
}

TEST_CASE("--scale multiplies every length, rounded once: a power of two is exact both ways, 1e-3 then 1e3 within 2 ulp") {
  const hardpack::testing::TemporaryDirectory dir("hardpack-interop-scale");
  const Packing original = jittered_crystal(3, 60);
  const std::string path = (dir / "scaled.data").string();
  auto scaled = [&](const Packing& packing, double scale) {
    hardpack::export_packing(path, PackingFormat::lammps_data, packing, {});
    hardpack::ReadOptions options;
    options.scale = scale;
    return hardpack::import_packing(path, PackingFormat::lammps_data, options).packing;
  };
  auto within_ulps = [](const std::vector<double>& a, const std::vector<double>& b, double ulps) {
    std::size_t outside = 0;
    for (std::size_t k = 0; k < a.size(); ++k) outside += std::abs(a[k] - b[k]) > ulps * (std::nextafter(std::abs(b[k]), 1e300) - std::abs(b[k]));
    return outside;
  };

  const Packing metres = scaled(original, 1e-3);
  // Each length is the product, rounded once (a position in [0, L) stays in [0, L)).
  std::size_t not_products = 0;
  for (std::size_t k = 0; k < original.positions.size(); ++k) not_products += metres.positions[k] != original.positions[k] * 1e-3;
  for (std::size_t i = 0; i < original.size(); ++i) not_products += metres.radii[i] != original.radii[i] * 1e-3;
  for (int a = 0; a < 3; ++a) not_products += metres.box[a] != original.box[a] * 1e-3;
  CHECK(not_products == 0);
  // Relative gaps, the physics of a hard-particle packing, do not depend on the unit (to rounding).
  double worst_gap = 0;
  for (std::size_t j = 1; j < original.size(); ++j)
    worst_gap = std::max(worst_gap, std::abs(hardpack::testing::relative_gap(metres, 0, j) - hardpack::testing::relative_gap(original, 0, j)));
  CHECK(worst_gap < 1e-14);

  const Packing back = scaled(metres, 1e3);
  CHECK(within_ulps(back.positions, original.positions, 2) == 0);
  CHECK(within_ulps(back.radii, original.radii, 2) == 0);
  CHECK(within_ulps(back.box, original.box, 2) == 0);

  const Packing eighth = scaled(scaled(original, 0.125), 8);
  CHECK(bit_identical(eighth.positions, original.positions));
  CHECK(bit_identical(eighth.radii, original.radii));
  CHECK(eighth.box == original.box);
}

TEST_CASE("--scale: a position whose product rounds up to the scaled box length is the periodic point 0") {
  const hardpack::testing::TemporaryDirectory dir("hardpack-interop-scale-edge");
  // x is the double just below L, and x * S rounds to the same double as L * S.
  const double length = 3.0208659064716081, x = std::nextafter(length, 0.0), scale = 1.897;
  REQUIRE(x * scale == length * scale);
  const std::string path = (dir / "edge.txt").string();
  std::ofstream(path) << "# box: " << hardpack::format_double(length) << " 1\n" << hardpack::format_double(x) << " 0.5 0.1\n";
  hardpack::ReadOptions options;
  options.scale = scale;
  const Packing scaled = hardpack::import_packing(path, PackingFormat::text, options).packing;
  CHECK(scaled.box[0] == length * scale);
  CHECK(scaled.positions[0] == 0);
  CHECK(scaled.positions[1] == 0.5 * scale);
  CHECK(scaled.radii[0] == 0.1 * scale);
}
