// Malformed input in every format: the error names the file, the line (or byte offset) and what was
// expected. Overlaps and particles outside the box are reported before anything is written, and the
// command exits with status 2.
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <sys/wait.h>

#include "interop/contact_forces.hpp"
#include "interop/format_dispatch.hpp"
#include "interop/text_lines.hpp"
#include "scene/scene.hpp"
#include "support/temporary_directory.hpp"
#include "support/text_file.hpp"

namespace fs = std::filesystem;
using hardpack::PackingFormat;

using hardpack::testing::read_text;

namespace {

using hardpack::testing::TemporaryDirectory;

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string import_error(const fs::path& path, const hardpack::ReadOptions& options = {}) {
  try {
    hardpack::import_packing(path.string(), hardpack::packing_format_of_path(path.string()), options);
  } catch (const hardpack::ValidationError& e) {
    return e.what();
  }
  return "(accepted)";
}

struct Malformed {
  std::string name;      // file name: its extension picks the format
  std::string contents;
  int line;              // the line the message must name
  std::string expected;  // what the message must say was expected
};

const std::string data_header = "title\n\n2 atoms\n1 atom types\n0 4 xlo xhi\n0 4 ylo yhi\n0 4 zlo zhi\n\nAtoms # sphere\n\n";
const std::string dump_header = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 4\n0 4\n0 4\n";
const std::string xyz_comment = "Lattice=\"4 0 0 0 4 0 0 0 4\" Properties=species:S:1:pos:R:3:radius:R:1 pbc=\"T T T\"\n";

}  // namespace

TEST_CASE("malformed files: the message names the file, the line and what was expected") {
  const TemporaryDirectory dir("hardpack-interop-malformed");
  const std::vector<Malformed> cases = {
      {"short-atom.data", data_header + "1 1 1.0 1.0 0.5 0.5 0.5\n2 1 1.0 1.0 2.5 0.5\n", 12,
       "expected 'atom-ID atom-type diameter density x y z'"},
      {"bad-number.data", data_header + "1 1 1.0 1.0 0.5 0.5 0.5\n2 1 one 1.0 2.5 0.5 0.5\n", 12, "expected diameter"},
      {"truncated.data", data_header + "1 1 1.0 1.0 0.5 0.5 0.5\n", 12, "got the end of the file"},
      {"atomic.data", "title\n\n2 atoms\n0 4 xlo xhi\n0 4 ylo yhi\n0 4 zlo zhi\n\nAtoms # atomic\n", 8, "expected atom_style sphere"},
      {"no-z.data", "title\n\n2 atoms\n0 4 xlo xhi\n0 4 ylo yhi\n\nAtoms\n", 7, "z box bounds"},
      {"tilted.data", "title\n\n2 atoms\n0 4 xlo xhi\n0 4 ylo yhi\n0 4 zlo zhi\n0.5 0 0 xy xz yz\n", 7, "triclinic"},
      {"bonds.data", data_header + "1 1 1.0 1.0 0.5 0.5 0.5\n2 1 1.0 1.0 2.5 0.5 0.5\n\nBonds\n", 14, "section 'Bonds' is not supported"},
      {"outside.data", data_header + "1 1 1.0 1.0 0.5 0.5 0.5\n2 1 1.0 1.0 4.5 0.5 0.5\n", 12, "lies outside the periodic box"},
      {"twice.data", data_header + "1 1 1.0 1.0 0.5 0.5 0.5\n1 1 1.0 1.0 2.5 0.5 0.5\n", 12, "atom-ID 1 appears twice"},
      {"half-periodic.dump", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pf\n", 5,
       "expected 'pp' (periodic) or two of f, s, m (walls at the bounds)"},
      {"no-radius.dump", dump_header + "ITEM: ATOMS id type x y z\n", 9, "expected columns x y z (or xu yu zu) and radius"},
      {"short.dump", dump_header + "ITEM: ATOMS id type x y z radius\n1 1 0.5 0.5 0.5 0.5\n2 1 2.5 0.5 0.5\n", 11, "expected 6 columns"},
      {"garbage.dump", "ITEM: TIMESTEP\n0\nhello\n", 3, "expected an 'ITEM:' line"},
      {"box.dump", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 4\n4 0\n", 7, "yhi must be greater than ylo"},
      {"count.xyz", "two\n", 1, "expected the number of particles"},
      {"few.xyz", "3\n" + xyz_comment + "X 0.5 0.5 0.5 0.5\nX 2.5 0.5 0.5 0.5\n", 5, "got the end of the file"},
      {"tilted.xyz", "1\nLattice=\"4 0.1 0 0 4 0 0 0 4\" Properties=species:S:1:pos:R:3:radius:R:1\nX 1 1 1 0.5\n", 2,
       "the Lattice must be diagonal"},
      {"no-radius.xyz", "1\nLattice=\"4 0 0 0 4 0 0 0 4\" Properties=species:S:1:pos:R:3\nX 1 1 1\n", 2, "radius:R:1"},
      {"bad-x.xyz", "1\n" + xyz_comment + "X 1,0 1 1 0.5\n", 3, "expected x (a finite number), got '1,0'"},
      {"frames.xyz", "1\n" + xyz_comment + "X 1 1 1 0.5\n1\n", 4, "files of several frames are not supported"},
      {"open.xyz", "1\nLattice=\"4 0 0 0 4 0 0 0 4\" Properties=species:S:1:pos:R:3:radius:R:1 pbc=\"F T T\"\nX 1 1 1 0.5\n", 2,
       "pbc must be T along x and y"},
      {"no-box.csv", "x,y,z,r\n1,1,1,0.5\n", 2, "the box is not known"},
      {"columns.csv", "# box: 4 4 4\nx,y,z,r\n1,1,1,0.5\n2,2,0.5\n", 4, "expected 'x y z r' (4 columns for the 3D box)"},
      {"header.csv", "# box: 4 4\nx,y,size\n", 2, "expected a header naming the columns"},
      {"radius.txt", "# box: 4 4\n1 1 0.5\n2 2 -0.5\n", 3, "radius must be > 0"},
      {"number.txt", "# box: 4 4\n1 1 0.5\n2 2e 0.5\n", 3, "expected y (a finite number), got '2e'"},
      {"outside.txt", "# box: 4 4\n1 1 0.5\n2 -0.1 0.5\n", 3, "y = -0.10000000000000001 lies outside the periodic box [0, 4)"},
  };
  for (const Malformed& bad : cases) {
    CAPTURE(bad.name);
    const fs::path path = dir / bad.name;
    write_text(path, bad.contents);
    const std::string message = import_error(path);
    CAPTURE(message);
    CHECK(message.find(path.string() + ":" + std::to_string(bad.line) + ": ") == 0);
    CHECK(message.find(bad.expected) != std::string::npos);
  }
}

TEST_CASE("wrapping folds positions outside the box back in, when asked") {
  const TemporaryDirectory dir("hardpack-interop-wrap");
  const fs::path path = dir / "outside.txt";
  write_text(path, "# box: 4 4\n1 1 0.5\n2 -0.5 0.5\n");
  hardpack::ReadOptions wrap;
  wrap.wrap = true;
  const auto imported = hardpack::import_packing(path.string(), PackingFormat::text, wrap);
  CHECK(imported.packing.positions[3] == 3.5);
  CHECK(imported.where(1) == "line 3");
}

TEST_CASE("malformed .xyzd: the byte offset, or the .nfo line") {
  const TemporaryDirectory dir("hardpack-interop-xyzd-malformed");
  auto doubles = [](std::initializer_list<double> values) {
    std::string bytes;
    for (double v : values) {
      auto bits = std::bit_cast<std::uint64_t>(v);
      for (int b = 0; b < 8; ++b, bits >>= 8) bytes.push_back(static_cast<char>(bits & 0xff));
    }
    return bytes;
  };
  const fs::path path = dir / "packing.xyzd", nfo = dir / "packing.nfo";
  write_text(nfo, "N: 2\n Dimensions: 4 4 4\nTheoretical Porosity: 0.9\nFinal Porosity: 0.9\n");

  write_text(path, doubles({1, 1, 1, 1, 3, 3, 3}));  // 56 bytes
  std::string message = import_error(path);
  CHECK(message.find(path.string() + ": 56 bytes is not a positive multiple of 32") == 0);

  write_text(path, doubles({1, 1, 1, 1, 3, std::numeric_limits<double>::quiet_NaN(), 3, 1}));
  message = import_error(path);
  CAPTURE(message);
  CHECK(message.find(path.string() + ": byte 40: expected a finite y") == 0);

  write_text(path, doubles({1, 1, 1, 1, 3, 3, 3, 1, 2, 2, 2, 1}));  // three particles, the .nfo says two
  message = import_error(path);
  CAPTURE(message);
  CHECK(message.find(nfo.string() + ":1: N is 2 but") == 0);

  fs::remove(nfo);
  write_text(path, doubles({1, 1, 1, 1}));
  message = import_error(path);
  CAPTURE(message);
  CHECK(message.find("the box is not known") != std::string::npos);
}

TEST_CASE("hardpack convert: overlaps and particles outside the box are reported, nothing is written, exit 2") {
  const TemporaryDirectory dir("hardpack-interop-convert-bad");
  const fs::path overlapping = dir / "overlapping.csv", outside = dir / "outside.csv", output = dir / "out.json";
  write_text(overlapping, "# box: 10 10 10\nx,y,z,r\n1,1,1,0.5\n5,5,5,0.5\n1.9,1,1,0.5\n");
  write_text(outside, "# box: 10 10 10\nx,y,z,r\n1,1,1,0.5\n5,11,5,0.5\n");
  const fs::path errors = dir / "stderr.txt";
  auto convert = [&](const fs::path& input, const std::string& extra) {
    const std::string command = "'" HARDPACK_CLI "' convert '" + input.string() + "' '" + output.string() + "' " + extra +
                                " 2> '" + errors.string() + "'";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };

  CHECK(convert(overlapping, "") == 2);
  std::string message = read_text(errors);
  CAPTURE(message);
  CHECK(message.find(overlapping.string() + ": 1 overlapping pair(s)") != std::string::npos);
  CHECK(message.find("particles 0 (line 3) and 2 (line 5)") != std::string::npos);
  CHECK_FALSE(fs::exists(output));
  // The overlap is 10 % of the diameter: a tolerance above it lets the file through.
  CHECK(convert(overlapping, "--overlap-tolerance 0.2") == 0);
  CHECK(fs::exists(output));
  fs::remove(output);

  CHECK(convert(outside, "") == 2);
  message = read_text(errors);
  CAPTURE(message);
  CHECK(message.find(outside.string() + ":4: y = 11 lies outside the periodic box [0, 10)") != std::string::npos);
  CHECK_FALSE(fs::exists(output));

  CHECK(convert(outside, "--to lammps-dumpp") == 2);
  CHECK(read_text(errors).find("unknown format 'lammps-dumpp'") != std::string::npos);
  // A missing input is bad input, as for every command.
  CHECK(convert(dir / "missing.xyz", "") == 2);
  CHECK(read_text(errors).find("missing.xyz: cannot be read: No such file or directory") != std::string::npos);
}

TEST_CASE("written precision: the half-unit of the last digit, and whether a double's 17 digits were kept") {
  const auto six = hardpack::written_precision("8.15443");  // LIGGGHTS's %g
  CHECK(six.half_unit == doctest::Approx(5e-6).epsilon(1e-12));
  CHECK_FALSE(six.full_precision);
  const auto lammps = hardpack::written_precision("8.1544312300000001e-03");  // LAMMPS's %-1.16e of 0.00815443123
  CHECK(lammps.half_unit == doctest::Approx(5e-20).epsilon(1e-12));
  CHECK(lammps.full_precision);
  CHECK(hardpack::written_precision("1.0000000000000000e+01").full_precision);  // trailing zeros are not digits lost
  CHECK(hardpack::written_precision("-0.5").full_precision);                    // exactly a double
  CHECK(hardpack::written_precision("0").full_precision);
  CHECK(hardpack::written_precision("10").half_unit == doctest::Approx(5e-5).epsilon(1e-12));  // %g of 10.00004
  CHECK(hardpack::written_precision("0").half_unit == 0);
  CHECK_FALSE(hardpack::written_precision("0.1").full_precision);  // the double 0.1 is 0.10000000000000001
  CHECK(hardpack::written_precision("0.10000000000000001").full_precision);
}

TEST_CASE("--box restores LAMMPS box bounds written at low precision, and must agree with them to the written digits") {
  const TemporaryDirectory dir("hardpack-interop-box-precision");
  const std::string atoms = "ITEM: ATOMS id x y z radius\n1 1 1 1 0.5\n2 5 5 5 0.5\n";
  auto dump = [&](const std::string& name, const std::string& hi) {
    const fs::path path = dir / name;
    write_text(path, "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 " + hi + "\n0 " + hi + "\n0 " + hi +
                         "\n" + atoms);
    return path;
  };
  const fs::path liggghts = dump("liggghts.dump", "8.15443");  // 8.15443123 at 6 significant digits
  const auto as_written = hardpack::import_packing(liggghts.string(), PackingFormat::lammps_dump, {});
  CHECK(as_written.packing.box == std::vector<double>{8.15443, 8.15443, 8.15443});
  REQUIRE(as_written.warnings.size() == 1);
  CAPTURE(as_written.warnings[0]);
  CHECK(as_written.warnings[0].find("x '0 8.15443', y '0 8.15443', z '0 8.15443'") != std::string::npos);
  CHECK(as_written.warnings[0].find("pass the exact lengths with --box") != std::string::npos);

  hardpack::ReadOptions exact;
  exact.box = {8.15443123, 8.15443123, 8.15443123};
  const auto restored = hardpack::import_packing(liggghts.string(), PackingFormat::lammps_dump, exact);
  CHECK(restored.packing.box == exact.box);
  CHECK(restored.warnings.empty());

  hardpack::ReadOptions wrong = exact;
  wrong.box[1] = 8.15444;  // 1e-5 away: outside the +-5e-6 of the written "8.15443"
  std::string message = import_error(liggghts, wrong);
  CAPTURE(message);
  CHECK(message.find(liggghts.string() + ":7: --box length 8.1544399999999992 along y disagrees with the file's bounds '0 8.15443'") == 0);
  wrong.box = {8.15443123, 8.15443123};
  CHECK(import_error(liggghts, wrong).find("--box gives 2 lengths for a 3D packing") != std::string::npos);

  // Bounds at full precision (hardpack's %.17g, LAMMPS's %.16e): no warning.
  for (const std::string& hi : {std::string("8.1544312300000001"), std::string("8.1544312300000001e+00")}) {
    const auto full = hardpack::import_packing(dump("full.dump", hi).string(), PackingFormat::lammps_dump, {});
    CHECK(full.warnings.empty());
    CHECK(full.packing.box[0] == 8.15443123);
  }

  // A data file's bounds are checked the same way.
  const fs::path data = dir / "rounded.data";
  write_text(data, "title\n\n2 atoms\n1 atom types\n0 8.15443 xlo xhi\n0 8.15443 ylo yhi\n0 8.15443 zlo zhi\n\nAtoms\n\n"
                   "1 1 1 1 1 1 1\n2 1 1 1 5 5 5\n");
  CHECK(hardpack::import_packing(data.string(), PackingFormat::lammps_data, {}).warnings.size() == 1);
  CHECK(hardpack::import_packing(data.string(), PackingFormat::lammps_data, exact).packing.box == exact.box);

  // Extended XYZ keeps no bound text to check --box against: refused, not ignored.
  const fs::path xyz = dir / "packing.xyz";
  write_text(xyz, "1\n" + xyz_comment + "X 1 1 1 0.5\n");
  hardpack::ReadOptions four;
  four.box = {4, 4, 4};
  CHECK(import_error(xyz, four).find(xyz.string() + ": --box does not apply") == 0);
}

TEST_CASE("hardpack convert: an option that does not apply to the input or output format is an error, exit 2") {
  const TemporaryDirectory dir("hardpack-interop-options");
  const fs::path json = dir / "packing.json", dump = dir / "packing.dump", xyz = dir / "packing.xyz", forces = dir / "forces.dump";
  const fs::path errors = dir / "stderr.txt";
  write_text(dump, dump_header + "ITEM: ATOMS id x y z radius\n1 1 1 1 0.5\n2 3 3 3 0.5\n");
  write_text(forces, "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ENTRIES\n0\nITEM: BOX BOUNDS pp pp pp\n0 4\n0 4\n0 4\n"
                     "ITEM: ENTRIES c_1[1] c_1[2] c_2[1] c_2[2] c_2[3]\n");
  auto convert = [&](const fs::path& input, const fs::path& output, const std::string& extra) {
    const std::string command = "'" HARDPACK_CLI "' convert '" + input.string() + "' '" + output.string() + "' " + extra +
                                " 2> '" + errors.string() + "'";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  REQUIRE(convert(dump, json, "") == 0);
  REQUIRE(convert(dump, xyz, "") == 0);
  const fs::path out_json = dir / "out.json", out_data = dir / "out.data";
  struct Refused {
    fs::path input, output;
    std::string options, message;
  };
  const std::vector<Refused> refused = {
      {json, out_data, "--wrap", "--wrap: does not apply to json input"},
      {json, out_data, "--box 4,4,4", "--box: does not apply to json input"},
      {xyz, out_json, "--box 4,4,4", "--box: does not apply to extxyz input"},
      {dump, out_json, "--xyzd-diameters stored", "--xyzd-diameters: does not apply to lammps-dump input"},
      {dump, out_json, "--density 2500", "--density: does not apply to json output"},
      {xyz, out_json, "--contact-forces '" + forces.string() + "'", "--contact-forces: does not apply to extxyz input"},
      {dump, out_data, "--contact-forces '" + forces.string() + "'", "--contact-forces: does not apply to lammps-data output"},
  };
  for (const Refused& r : refused) {
    CAPTURE(r.options);
    CHECK(convert(r.input, r.output, r.options) == 2);
    const std::string message = read_text(errors);
    CAPTURE(message);
    CHECK(message.find(r.message) != std::string::npos);
    CHECK_FALSE(fs::exists(r.output));
  }
  // The same options where they apply.
  CHECK(convert(dump, out_data, "--density 2500 --wrap --box 4,4,4") == 0);
  CHECK(convert(dump, out_json, "--contact-forces '" + forces.string() + "'") == 0);
}

TEST_CASE("contact forces: a dump local file's entries, checked against the packing") {
  const TemporaryDirectory dir("hardpack-interop-forces");
  const fs::path packing_path = dir / "packing.dump", forces = dir / "forces.dump";
  write_text(packing_path, "ITEM: TIMESTEP\n7\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp pp\n0 4\n0 4\n0 4\n"
                           "ITEM: ATOMS id x y z radius\n30 1 1 1 0.5\n10 1.9 1 1 0.5\n20 3.9 1 1 0.5\n");
  const auto packing = hardpack::import_packing(packing_path.string(), PackingFormat::lammps_dump, {});
  auto entries = [&](std::uint64_t timestep, const std::string& header, const std::string& rows) {
    const auto count = std::count(rows.begin(), rows.end(), '\n');
    write_text(forces, "ITEM: TIMESTEP\n" + std::to_string(timestep) + "\nITEM: NUMBER OF ENTRIES\n" + std::to_string(count) +
                           "\nITEM: BOX BOUNDS pp pp pp\n0 4\n0 4\n0 4\nITEM: ENTRIES " + header + "\n" + rows);
  };
  auto error = [&]() -> std::string {
    try {
      hardpack::read_contact_forces(forces.string(), packing, packing_path.string());
    } catch (const hardpack::ValidationError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  const std::string liggghts = "c[1] c[2] c[3] c[4] c[5] c[6]";  // id1 id2 periodic fx fy fz

  // IDs 10, 20, 30 are particles 0, 1, 2 (the packing is ordered by ID). The periodic pair 20-30 is
  // listed from both sides (newton off); the 10-20 neighbour entry has no force.
  entries(7, liggghts, "30 10 0 3 4 12\n20 30 1 -1 0 0\n30 20 1 1 0 0\n10 20 0 0 0 0\n");
  const auto read = hardpack::read_contact_forces(forces.string(), packing, packing_path.string());
  REQUIRE(read.contacts.size() == 2);
  CHECK((read.contacts[0].i == 0 && read.contacts[0].j == 2 && read.contacts[0].magnitude == 13));
  CHECK((read.contacts[1].i == 1 && read.contacts[1].j == 2 && read.contacts[1].magnitude == 1));
  CHECK(read.duplicates == 1);
  CHECK(read.timestep == 7);
  CHECK(hardpack::contact_forces_json(read.contacts).dump() == "[[0,2,13.0],[1,2,1.0]]");

  const std::vector<std::tuple<std::uint64_t, std::string, std::string, std::string>> bad = {
      {8, liggghts, "30 10 0 3 4 12\n", ": the forces are of timestep 8, the packing " + packing_path.string() + " of timestep 7"},
      {7, liggghts, "30 11 0 3 4 12\n", ":10: atom ID 11 is not a particle of the packing"},
      {7, liggghts, "30 30 1 3 4 12\n", ":10: atom ID 30 is in contact with its own periodic image"},
      {7, liggghts, "30 10 1 3 4 12\n10 30 1 3 4 11\n", ":11: the pair of atom IDs 10 and 30 is listed again (line 10) with another force"},
      {7, "c[1] c[2] c[3] c[4]", "30 10 3 4\n", ":9: expected at least 5 columns"},
      {7, liggghts, "30 10.5 0 3 4 12\n", ":10: expected an atom ID in column 2, got '10.5'"},
      {7, liggghts, "30 10 0 3 4\n", ":10: expected 6 columns as ITEM: ENTRIES names, got 5"},
  };
  for (const auto& [timestep, header, rows, expected] : bad) {
    entries(timestep, header, rows);
    const std::string message = error();
    CAPTURE(message);
    CHECK(message.find(forces.string() + expected) == 0);
  }
  // The per-atom dump in place of the local one.
  fs::copy_file(packing_path, forces, fs::copy_options::overwrite_existing);
  CHECK(error().find(":3: expected a dump local file") != std::string::npos);
}
