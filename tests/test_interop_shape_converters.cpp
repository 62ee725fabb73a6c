// Shaped packings in other programs' formats. LAMMPS (the real lmp, atom_style ellipsoid) reads the
// data file of an ellipse packing and reports, through its own dump at 17 digits, the positions,
// diameters along the body axes and quaternions hardpack wrote; the body x axis those quaternions
// rotate (computed here) is the ellipse's angle. The extended XYZ columns follow OVITO's order
// (x, y, z, w) and rotate the body axes onto the particles' axes; dimers come out as their two spheres;
// formats without orientations refuse shapes. LAMMPS parts skip, saying so, when lmp is absent.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <boost/random/uniform_real_distribution.hpp>

#include "core/random.hpp"
#include "core/validation_error.hpp"
#include "interop/extended_xyz.hpp"
#include "interop/format_dispatch.hpp"
#include "interop/lammps_data.hpp"
#include "interop/lammps_dump.hpp"
#include "interop/text_lines.hpp"
#include "support/external_program.hpp"
#include "support/temporary_directory.hpp"
#include "support/text_file.hpp"

namespace fs = std::filesystem;
using namespace hardpack;

namespace {

using Vector = std::array<double, 3>;

// Non-overlapping particles on a square or cubic grid of spacing 4 (radii below 0.7, aspects below 2.5),
// with random angles or unit quaternions.
Packing grid_packing(int dimension, ParticleShape shape, int per_side, std::uint64_t seed) {
  RandomEngine engine = make_engine(seed, RandomStream::positions);
  boost::random::uniform_real_distribution<double> unit(0.0, 1.0);
  Packing packing;
  packing.dimension = dimension;
  packing.shape = shape;
  packing.box.assign(dimension, 4.0 * per_side);
  const int count = dimension == 2 ? per_side * per_side : per_side * per_side * per_side;
  for (int n = 0; n < count; ++n) {
    for (int a = 0, k = n; a < dimension; ++a, k /= per_side) packing.positions.push_back(4.0 * (k % per_side) + 2 + unit(engine));
    packing.radii.push_back(0.4 + 0.3 * unit(engine));
    if (dimension == 2) {
      packing.orientations.push_back(2 * std::numbers::pi * unit(engine));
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

// v rotated by the unit quaternion (w, x, y, z), by the rotation matrix written out here.
Vector rotate(double w, double x, double y, double z, const Vector& v) {
  return {(1 - 2 * (y * y + z * z)) * v[0] + 2 * (x * y - w * z) * v[1] + 2 * (x * z + w * y) * v[2],
          2 * (x * y + w * z) * v[0] + (1 - 2 * (x * x + z * z)) * v[1] + 2 * (y * z - w * x) * v[2],
          2 * (x * z - w * y) * v[0] + 2 * (y * z + w * x) * v[1] + (1 - 2 * (x * x + y * y)) * v[2]};
}

// The particle lines of an extended XYZ text, split into fields.
std::vector<std::vector<std::string>> xyz_rows(const std::string& text, std::string& comment) {
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  std::getline(lines, comment);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(lines, line)) {
    std::vector<std::string> fields;
    for (std::string_view f : split_fields(line)) fields.emplace_back(f);
    rows.push_back(fields);
  }
  return rows;
}

double number(const std::string& text) { return std::stod(text); }

}  // namespace

TEST_CASE("LAMMPS reads an ellipse packing's data file (atom_style ellipsoid) as written") {
  const auto lmp = testing::find_program("lmp");
  if (!lmp) {
    MESSAGE("lmp not installed: skipped");
    return;
  }
  const Packing packing = grid_packing(2, {ShapeKind::ellipse, 1.7}, 6, 3);
  testing::TemporaryDirectory dir("hardpack-shape-lammps");
  export_packing((dir / "ellipses.data").string(), PackingFormat::lammps_data, packing, {});
  {
    std::ofstream in(dir / "in.read");
    in << "dimension 2\nboundary p p p\natom_style ellipsoid\nread_data ellipses.data\n"
          "compute shape all property/atom shapex shapey shapez quatw quati quatj quatk\n"
          "dump d all custom 1 out.dump id x y z c_shape[1] c_shape[2] c_shape[3] c_shape[4] c_shape[5] c_shape[6] c_shape[7]\n"
          "dump_modify d format float %.17g sort id\nrun 0\n";
  }
  REQUIRE(testing::run_in(dir.path(), lmp->string() + " -in in.read -log none") == 0);
  std::istringstream dump(testing::read_text(dir / "out.dump"));
  std::string line;
  while (std::getline(dump, line) && !line.starts_with("ITEM: ATOMS")) {}
  std::size_t rows = 0;
  double worst_position = 0, worst_shape = 0, worst_axis = 0;
  while (std::getline(dump, line)) {
    std::vector<double> v;
    for (std::string_view f : split_fields(line)) v.push_back(number(std::string(f)));
    REQUIRE(v.size() == 11);
    const std::size_t i = static_cast<std::size_t>(v[0]) - 1;
    ++rows;
    for (int a = 0; a < 2; ++a) worst_position = std::max(worst_position, std::abs(v[1 + a] - packing.position(i)[a]));
    const double r = packing.radii[i];
    worst_shape = std::max({worst_shape, std::abs(v[4] - 2 * 1.7 * r), std::abs(v[5] - 2 * r), std::abs(v[6] - 2 * r)});
    // LAMMPS's quaternion rotates the body x axis onto the ellipse's long axis.
    const Vector axis = rotate(v[7], v[8], v[9], v[10], {1, 0, 0});
    const double angle = packing.orientations[i];
    worst_axis = std::max({worst_axis, std::abs(axis[0] - std::cos(angle)), std::abs(axis[1] - std::sin(angle)), std::abs(axis[2])});
  }
  CHECK(rows == packing.size());
  CHECK(worst_position < 1e-14);
  CHECK(worst_shape < 1e-14);
  CHECK(worst_axis < 1e-14);
}

TEST_CASE("extended XYZ: OVITO's quaternion order and aspherical_shape, rotating the body axes onto the particles'") {
  for (const auto& [dimension, shape] :
       {std::pair{2, ParticleShape{ShapeKind::ellipse, 2.0}}, std::pair{3, ParticleShape{ShapeKind::spherocylinder, 2.5}}}) {
    const Packing packing = grid_packing(dimension, shape, 4, 5);
    std::string comment;
    const auto rows = xyz_rows(extended_xyz_text(packing), comment);
    CHECK(comment.find("Properties=species:S:1:pos:R:3:radius:R:1:orientation:R:4:aspherical_shape:R:3") != std::string::npos);
    CHECK(comment.find(std::string("shape=") + shape_kind_name(shape.kind)) != std::string::npos);
    REQUIRE(rows.size() == packing.size());
    double worst = 0;
    for (std::size_t i = 0; i < packing.size(); ++i) {
      REQUIRE(rows[i].size() == 12);
      // Columns 5..8: x, y, z, w.
      const double x = number(rows[i][5]), y = number(rows[i][6]), z = number(rows[i][7]), w = number(rows[i][8]);
      const double r = packing.radii[i];
      if (dimension == 2) {
        const Vector axis = rotate(w, x, y, z, {1, 0, 0});
        worst = std::max({worst, std::abs(axis[0] - std::cos(packing.orientations[i])),
                          std::abs(axis[1] - std::sin(packing.orientations[i]))});
        worst = std::max({worst, std::abs(number(rows[i][9]) - 2.0 * r), std::abs(number(rows[i][10]) - r)});
      } else {
        const double* q = packing.orientations.data() + 4 * i;
        const Vector axis = rotate(w, x, y, z, {0, 0, 1}), expected = rotate(q[0], q[1], q[2], q[3], {0, 0, 1});
        for (int a = 0; a < 3; ++a) worst = std::max(worst, std::abs(axis[a] - expected[a]));
        // OVITO's spherocylinder: the radius and the cylinder's length, 2 r (aspect - 1).
        worst = std::max({worst, std::abs(number(rows[i][9]) - r), std::abs(number(rows[i][11]) - 2 * r * 1.5)});
      }
    }
    CHECK(worst < 1e-14);
  }
}

TEST_CASE("dimers: extended XYZ as their two spheres, 2 aspect r apart about the centre; the dump's quaternions") {
  const Packing packing = grid_packing(3, {ShapeKind::dimer, 0.8}, 3, 7);
  std::string comment;
  const auto rows = xyz_rows(extended_xyz_text(packing), comment);
  CHECK(comment.find("dimer:I:1") != std::string::npos);
  REQUIRE(rows.size() == 2 * packing.size());
  double worst = 0;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const auto& a = rows[2 * i];
    const auto& b = rows[2 * i + 1];
    CHECK(a[5] == std::to_string(i + 1));
    CHECK(b[5] == std::to_string(i + 1));
    double distance_squared = 0;
    for (int k = 0; k < 3; ++k) {
      double d = number(b[1 + k]) - number(a[1 + k]);
      d -= packing.box[k] * std::round(d / packing.box[k]);
      distance_squared += d * d;
      double mid = number(a[1 + k]) + d / 2 - packing.position(i)[k];
      mid -= packing.box[k] * std::round(mid / packing.box[k]);
      worst = std::max(worst, std::abs(mid));
    }
    worst = std::max(worst, std::abs(std::sqrt(distance_squared) - 2 * 0.8 * packing.radii[i]));
  }
  CHECK(worst < 1e-13);
  const std::string dump = lammps_dump_text(packing);
  CHECK(dump.find("ITEM: ATOMS id type x y z radius quatw quati quatj quatk\n") != std::string::npos);
}

TEST_CASE("formats without orientations refuse shaped packings, naming those that hold them") {
  const Packing rods = grid_packing(3, {ShapeKind::spherocylinder, 2}, 2, 1);
  const Packing ellipses = grid_packing(2, {ShapeKind::ellipse, 2}, 2, 1);
  testing::TemporaryDirectory dir("hardpack-shape-refusals");
  const auto message = [&](PackingFormat format, const Packing& packing) {
    try {
      export_packing((dir / "out").string(), format, packing, {});
    } catch (const ValidationError& e) {
      return std::string(e.what());
    }
    return std::string("(written)");
  };
  for (PackingFormat format : {PackingFormat::csv, PackingFormat::text, PackingFormat::xyzd})
    CHECK(message(format, rods).find("files cannot hold spherocylinder particles (their orientations): write json, extxyz or lammps-dump") !=
          std::string::npos);
  CHECK(message(PackingFormat::lammps_data, rods).find("lammps-data files cannot hold spherocylinder particles") != std::string::npos);
  CHECK(message(PackingFormat::csv, ellipses).find("write json, extxyz or lammps-dump, or lammps-data") != std::string::npos);
  CHECK(message(PackingFormat::lammps_data, ellipses) == "(written)");
  CHECK_FALSE(fs::exists(dir / "out.nfo"));
}
