// Malformed input in every format: the error names the file, the line (or byte offset) and what was
// expected. Overlaps and particles outside the box are reported before anything is written, and the
// command exits with status 2.
#include <doctest/doctest.h>

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include "interop/format_dispatch.hpp"
#include "scene/scene.hpp"
#include "support/temporary_directory.hpp"

namespace fs = std::filesystem;
using hardpack::PackingFormat;

namespace {

using hardpack::testing::TemporaryDirectory;

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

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
      {"fixed.dump", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n", 5, "expected 'pp'"},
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
