// Walls and containers through the converters: LAMMPS data and dump files carry the walled axes (f
// boundaries) and hardpack's data files the container, bit for bit; non-periodic dumps (ff, fm, ...)
// read as walled packings; what a format cannot hold is refused, and so is a particle through a wall.
#include <doctest/doctest.h>

#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "core/validation_error.hpp"
#include "interop/format_dispatch.hpp"
#include "interop/lammps_input.hpp"
#include "interop/text_lines.hpp"
#include "io/packing_json.hpp"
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
  // A centre 0.2 above zlo with radius 0.5 crosses the floor; a shrink-wrapped dump's bounds are the
  // centres': the refusal names the BOX BOUNDS line (line 5).
  write_text(dir / "through.dump", dump_with_flags("pp pp sm", -0.8));
  CHECK_THROWS_WITH_AS(hardpack::import_packing((dir / "through.dump").string(), PackingFormat::lammps_dump, {}),
                       doctest::Contains("crosses the wall z_low (relative gap -0.6) (line 5, BOX BOUNDS, is shrink-wrapped "
                                         "along z 'sm': such a bound follows the atoms' centres, not the walls"),
                       hardpack::ValidationError);
  // Within a soft relaxation's tolerance the same particle is read.
  hardpack::ReadOptions soft;
  soft.wall_overlap_tolerance = 0.7;
  CHECK(hardpack::import_packing((dir / "through.dump").string(), PackingFormat::lammps_dump, soft).packing.positions[2] == 1 - 0.8);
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

TEST_CASE("a dump's container comes from --container; a json packing overlapping its walls says how deeply and reads back") {
  const TemporaryDirectory dir("hardpack-interop-walls-container");
  // The can's three spheres as a dump (which cannot hold the container), then with it given.
  Packing walled = can();
  walled.boundary.container.reset();
  hardpack::export_packing((dir / "can.dump").string(), PackingFormat::lammps_dump, walled, {});
  hardpack::ReadOptions options;
  options.container = can().boundary.container;
  check_same(hardpack::import_packing((dir / "can.dump").string(), PackingFormat::lammps_dump, options).packing, can());
  options.container->radius = 3.5;  // wider than the box (6)
  CHECK_THROWS_WITH_AS(hardpack::import_packing((dir / "can.dump").string(), PackingFormat::lammps_dump, options),
                       doctest::Contains("can.dump: --container: the container (diameter 7) is larger than the box along x"),
                       hardpack::ValidationError);
  options.container->radius = 2.75;  // the spheres at x = 0.5 and 5.5 now cross it
  CHECK_THROWS_WITH_AS(hardpack::import_packing((dir / "can.dump").string(), PackingFormat::lammps_dump, options),
                       doctest::Contains("crosses the wall container (relative gap -0.5)"), hardpack::ValidationError);
  hardpack::ConversionRequest request;
  request.read.container = can().boundary.container;
  CHECK_THROWS_WITH_AS(hardpack::check_options_apply(PackingFormat::csv, PackingFormat::json, request),
                       doctest::Contains("--container: does not apply to csv input"), hardpack::ValidationError);
  // A hardpack data file's title gives the container; --container must then agree.
  hardpack::export_packing((dir / "can.data").string(), PackingFormat::lammps_data, can(), {});
  options.container = can().boundary.container;
  check_same(hardpack::import_packing((dir / "can.data").string(), PackingFormat::lammps_data, options).packing, can());
  options.container->radius = 2.9;
  CHECK_THROWS_WITH_AS(hardpack::import_packing((dir / "can.data").string(), PackingFormat::lammps_data, options),
                       doctest::Contains("can.data:1: --container disagrees with the container the title gives"),
                       hardpack::ValidationError);

  // The floor sphere pressed 0.01 of its radius into the floor, as a soft relaxation leaves it.
  Packing pressed = can();
  pressed.positions[2] = 0.495;
  const std::string json = (dir / "pressed.json").string();
  hardpack::export_packing(json, PackingFormat::json, pressed, {});
  const double depth = 1 - 0.495 / 0.5;
  CHECK(nlohmann::json::parse(read_text(json)).at("wall_overlap_tolerance").get<double>() == depth);
  check_same(hardpack::import_packing(json, PackingFormat::json, {}).packing, pressed);
  // Without it the file is refused, as a hard-particle packing through a wall.
  nlohmann::json document = nlohmann::json::parse(read_text(json));
  document.erase("wall_overlap_tolerance");
  CHECK_THROWS_WITH_AS(hardpack::packing_from_json(document), doctest::Contains("crosses the wall z_low"), hardpack::ValidationError);
  document["wall_overlap_tolerance"] = 1;
  CHECK_THROWS_WITH_AS(hardpack::packing_from_json(document), doctest::Contains("wall_overlap_tolerance: must lie in [0, 1), got 1"),
                       hardpack::ValidationError);
  // A hard packing's file has none.
  hardpack::export_packing(json, PackingFormat::json, can(), {});
  CHECK_FALSE(nlohmann::json::parse(read_text(json)).contains("wall_overlap_tolerance"));
}

TEST_CASE("the LIGGGHTS and LAMMPS input snippets: boundary, read_data and one granular wall per wall") {
  const hardpack::LammpsInputContext context{"can.data", "the unit"};
  // The commands, without the comment lines.
  const auto commands = [](const std::string& text) {
    std::string kept;
    for (std::string_view line : hardpack::split_fields(text, "\n"))
      if (!line.starts_with("#")) kept += std::string(line) + "\n";
    return kept;
  };
  const std::string liggghts = hardpack::liggghts_walls_input(can(), context);
  CHECK(liggghts.find("# Lengths: the unit.\n") != std::string::npos);
  CHECK(liggghts.find("# Material properties are yours") != std::string::npos);
  const std::string wall = " all wall/gran model hertz tangential history primitive type 1 ";
  CHECK(commands(liggghts) == "boundary f f f\nread_data can.data\n"
                              "fix hardpack_wall_z_low" + wall + "zplane 0\nfix hardpack_wall_z_high" + wall + "zplane 10\n"
                              "fix hardpack_container" + wall + "zcylinder 3 3 3\n");
  CHECK(commands(hardpack::lammps_walls_input(can(), context)) ==
        "boundary f f f\nread_data can.data\nfix hardpack_walls_z all wall/gran ${hardpack_wall_model} zplane 0 10\n"
        "region hardpack_container cylinder z 3 3 3 INF INF side in open 1 open 2 units box\n"
        "fix hardpack_container all wall/gran/region ${hardpack_wall_model} region hardpack_container\n");

  // A cylinder along y in a box 6 x 10 x 8, periodic along y: LIGGGHTS's ycylinder takes the centre's
  // z then x (the cyclic order, checked with LIGGGHTS), LAMMPS's x then z.
  Packing tube = can();
  tube.box = {6, 10, 8};
  tube.boundary.periodic = {false, true, false};
  tube.boundary.container->axis = 1;
  tube.positions = {3, 1, 4, 3, 5, 4, 3, 9, 4};
  CHECK(commands(hardpack::liggghts_walls_input(tube, context)) ==
        "boundary f p f\nread_data can.data\nfix hardpack_container" + wall + "ycylinder 3 4 3\n");
  CHECK(commands(hardpack::lammps_walls_input(tube, context)).find("region hardpack_container cylinder y 3 4 3 INF INF") !=
        std::string::npos);

  // Disks walled along y: dimension 2, y planes; a disk container is a zcylinder.
  CHECK(commands(hardpack::liggghts_walls_input(walled_disks(), context)) ==
        "dimension 2\nboundary p f p\nread_data can.data\nfix hardpack_wall_y_low" + wall +
            "yplane 0\nfix hardpack_wall_y_high" + wall + "yplane 3\n");
  Packing disk = walled_disks();
  disk.box = {4, 4};
  disk.boundary.periodic = {false, false, true};
  disk.boundary.container = hardpack::Container{hardpack::Container::Shape::sphere, 2, 2};
  disk.positions = {2, 2, 1.5, 3, 2.5, 1};
  CHECK(commands(hardpack::liggghts_walls_input(disk, context)).ends_with("fix hardpack_container" + wall + "zcylinder 2 2 2\n"));

  // LIGGGHTS has no sphere primitive; LAMMPS's region sphere serves.
  Packing ball = can();
  ball.box = {6, 6, 6};
  ball.boundary.container = hardpack::Container{hardpack::Container::Shape::sphere, 2, 3};
  ball.positions = {3, 3, 3, 3, 3, 4.5, 3, 3, 1.5};
  CHECK_THROWS_WITH_AS(hardpack::liggghts_walls_input(ball, context),
                       doctest::Contains("--liggghts-input: LIGGGHTS's wall/gran primitives are planes and cylinders"),
                       hardpack::ValidationError);
  CHECK(commands(hardpack::lammps_walls_input(ball, context)) ==
        "boundary f f f\nread_data can.data\nregion hardpack_container sphere 3 3 3 3 side in units box\n"
        "fix hardpack_container all wall/gran/region ${hardpack_wall_model} region hardpack_container\n");
  // A periodic packing: the boundary and read_data only.
  Packing periodic = walled_disks();
  periodic.boundary.periodic = {true, true, true};
  CHECK(commands(hardpack::lammps_walls_input(periodic, context)) == "dimension 2\nboundary p p p\nread_data can.data\n");
}
