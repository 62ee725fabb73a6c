// Walls and containers through the converters: LAMMPS data and dump files carry the walled axes (f
// boundaries) and hardpack's data files the container, bit for bit; non-periodic dumps (ff, fm, ...)
// read as walled packings; what a format cannot hold is refused, and so is a particle through a wall.
#include <doctest/doctest.h>

#include <cstdlib>
#include <string>

#include "core/validation_error.hpp"
#include "interop/format_dispatch.hpp"
#include "support/temporary_directory.hpp"
#include "support/text_file.hpp"

using hardpack::Packing;
using hardpack::PackingFormat;
using hardpack::testing::read_text;
using hardpack::testing::TemporaryDirectory;
using hardpack::testing::write_text;

namespace {

// Three spheres in a can (walled along z too), each touching a wall: exact touching positions.
Packing can() {
  Packing p;
  p.dimension = 3;
  p.box = {6, 6, 10};
  p.boundary.periodic = {false, false, false};
  p.boundary.container = hardpack::Container{hardpack::Container::Shape::cylinder, 2, 3};
  p.positions = {3, 3, 0.5, 5.5, 3, 9.5, 0.5, 3, 5.125};
  p.radii = {0.5, 0.5, 0.5};
  return p;
}

// Disks in a box walled along y, periodic along x.
Packing walled_disks() {
  Packing p;
  p.dimension = 2;
  p.box = {4, 3};
  p.boundary.periodic = {true, false, true};
  p.positions = {0.1, 0.5, 2.0, 2.5, 3.9, 1.5};
  p.radii = {0.5, 0.5, 0.4};
  return p;
}

void check_same(const Packing& back, const Packing& original) {
  CHECK(back.dimension == original.dimension);
  CHECK(back.box == original.box);
  CHECK(back.positions == original.positions);
  CHECK(back.radii == original.radii);
  CHECK(back.boundary == original.boundary);
}

std::string dump_with_flags(const std::string& flags, double z) {
  return "ITEM: TIMESTEP\n7\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS " + flags +
         "\n0 4\n0 4\n-1 3\nITEM: ATOMS id type x y z radius\n1 1 1 1 " + std::to_string(z) + " 0.5\n2 1 3 3 1 0.5\n";
}

}  // namespace

TEST_CASE("LAMMPS data files carry walls and hardpack's title the container, bit for bit") {
  const TemporaryDirectory dir("hardpack-interop-walls-data");
  for (const Packing& original : {can(), walled_disks()}) {
    const std::string path = (dir / "walled.data").string();
    hardpack::export_packing(path, PackingFormat::lammps_data, original, {});
    const std::string title = read_text(path).substr(0, read_text(path).find('\n'));
    CAPTURE(title);
    CHECK(title.find(original.dimension == 3 ? "(boundary f f f, container cylinder z 3)" : "(boundary p f p, dimension 2)") !=
          std::string::npos);
    check_same(hardpack::import_packing(path, PackingFormat::lammps_data, {}).packing, original);
  }
  // A data file from another program says nothing of walls: read as periodic.
  const std::string other = (dir / "other.data").string();
  write_text(other, "made elsewhere\n\n1 atoms\n1 atom types\n0 4 xlo xhi\n0 4 ylo yhi\n0 4 zlo zhi\n\nAtoms # sphere\n\n1 1 1 1 2 2 2\n");
  CHECK(hardpack::import_packing(other, PackingFormat::lammps_data, {}).packing.boundary.fully_periodic(3));
}

TEST_CASE("LAMMPS dumps carry walled axes; non-periodic dumps read as walled packings") {
  const TemporaryDirectory dir("hardpack-interop-walls-dump");
  Packing slab = walled_disks();
  const std::string path = (dir / "walled.dump").string();
  hardpack::export_packing(path, PackingFormat::lammps_dump, slab, {});
  CHECK(read_text(path).find("ITEM: BOX BOUNDS pp ff pp\n") != std::string::npos);
  check_same(hardpack::import_packing(path, PackingFormat::lammps_dump, {}).packing, slab);

  for (const std::string flags : {"pp pp ff", "pp pp fm", "pp pp sm", "pp pp fs"}) {
    CAPTURE(flags);
    write_text(dir / "in.dump", dump_with_flags(flags, 0.5));
    const Packing read = hardpack::import_packing((dir / "in.dump").string(), PackingFormat::lammps_dump, {}).packing;
    CHECK(read.boundary.periodic == std::array<bool, 3>{true, true, false});
    CHECK(read.positions[2] == 1.5);  // relative to zlo = -1
  }
  write_text(dir / "bad.dump", dump_with_flags("pp pp pf", 0.5));
  CHECK_THROWS_WITH_AS(hardpack::import_packing((dir / "bad.dump").string(), PackingFormat::lammps_dump, {}),
                       doctest::Contains("boundary 'pf' along z: expected 'pp' (periodic) or two of f, s, m"),
                       hardpack::ValidationError);
  // A centre 0.2 above zlo with radius 0.5 crosses the floor; a shrink-wrapped dump's bounds are the centres'.
  write_text(dir / "through.dump", dump_with_flags("pp pp sm", -0.8));
  CHECK_THROWS_WITH_AS(hardpack::import_packing((dir / "through.dump").string(), PackingFormat::lammps_dump, {}),
                       doctest::Contains("crosses the wall z_low (relative gap -0.6) (a shrink-wrapped boundary"),
                       hardpack::ValidationError);
  // --wrap folds periodic axes only: a centre below a wall stays an error.
  write_text(dir / "below.dump", dump_with_flags("pp pp ff", -1.5));
  hardpack::ReadOptions wrap;
  wrap.wrap = true;
  CHECK_THROWS_WITH_AS(hardpack::import_packing((dir / "below.dump").string(), PackingFormat::lammps_dump, wrap),
                       doctest::Contains("lies outside the walls at 0 and 4"), hardpack::ValidationError);
}

TEST_CASE("formats that cannot hold walls or the container refuse them") {
  const TemporaryDirectory dir("hardpack-interop-walls-refuse");
  for (const PackingFormat format : {PackingFormat::extended_xyz, PackingFormat::csv, PackingFormat::text, PackingFormat::xyzd})
    CHECK_THROWS_WITH_AS(hardpack::export_packing((dir / "out").string(), format, walled_disks(), {}),
                         doctest::Contains("hold periodic packings only"), hardpack::ValidationError);
  CHECK_THROWS_WITH_AS(hardpack::export_packing((dir / "out.dump").string(), PackingFormat::lammps_dump, can(), {}),
                       doctest::Contains("cannot hold the packing's container"), hardpack::ValidationError);
  const std::string json = (dir / "can.json").string();
  hardpack::export_packing(json, PackingFormat::json, can(), {});
  check_same(hardpack::import_packing(json, PackingFormat::json, {}).packing, can());
  // The written file is valid against data/schema/packing.schema.json (python3's jsonschema, independent).
  if (std::system("python3 -c 'import jsonschema' 2>/dev/null") != 0) {
    MESSAGE("skipped the JSON Schema check: python3 cannot import jsonschema");
    return;
  }
  const std::string schema = std::string(HARDPACK_SOURCE_DIR) + "/data/schema/packing.schema.json";
  const std::string validate = "python3 -c \"import json, sys, jsonschema; jsonschema.validate(json.load(open(sys.argv[1])), "
                               "json.load(open(sys.argv[2])))\" '" + json + "' '" + schema + "'";
  CHECK(std::system(validate.c_str()) == 0);
}
