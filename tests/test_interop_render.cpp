// hardpack render draws PNG pictures: a 2D packing made by hardpack generate, a 3D packing (read from
// extended XYZ, so through the format dispatch), and the contact sheet of an enumeration result.
// A smoke test: the file is a PNG (signature, a header of a sensible size); the pictures themselves
// were looked at when the drawing was written. Skips, saying so, without matplotlib.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>

#include "interop/format_dispatch.hpp"
#include "support/lattices.hpp"
#include "support/matplotlib.hpp"
#include "support/temporary_directory.hpp"

namespace fs = std::filesystem;

namespace {

using hardpack::testing::matplotlib_available;
using hardpack::testing::TemporaryDirectory;

int run_cli(const TemporaryDirectory& dir, const std::string& arguments) {
  const std::string command = "'" HARDPACK_CLI "' " + arguments + " 2>> '" + (dir / "stderr.txt").string() + "'";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Width and height from the PNG's IHDR chunk, or 0 x 0 when the file is not a PNG.
std::pair<std::uint32_t, std::uint32_t> png_size(const fs::path& path) {
  const std::string bytes = read_bytes(path);
  const std::string signature = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 24 || bytes.compare(0, 8, signature) != 0 || bytes.compare(12, 4, "IHDR") != 0) return {0, 0};
  auto big_endian = [&](std::size_t at) {
    std::uint32_t value = 0;
    for (std::size_t k = 0; k < 4; ++k) value = (value << 8) | static_cast<unsigned char>(bytes[at + k]);
    return value;
  };
  return {big_endian(16), big_endian(20)};
}

void check_png(const fs::path& path) {
  CAPTURE(path.string());
  REQUIRE(fs::exists(path));
  CHECK(fs::file_size(path) > 10000);
  const auto [width, height] = png_size(path);
  CHECK(width >= 400);
  CHECK(height >= 400);
}


}  // namespace

TEST_CASE("render: PNG pictures of a 2D packing, a 3D packing and an enumeration's distinct packings") {
  if (!matplotlib_available()) {
    MESSAGE("skipped: python3 cannot import matplotlib (Debian package python3-matplotlib)");
    return;
  }
  const TemporaryDirectory dir("hardpack-interop-render");
  auto errors = [&] { return read_bytes(dir / "stderr.txt"); };

  // 2D: a jammed bidisperse packing.
  std::ofstream(dir / "scene-2d.json")
      << R"({"dimension": 2, "seed": 3, "particles": {"count": 64, "distribution": {"type": "bidisperse", "ratio": 1.4, "fraction_small": 0.5}}})";
  REQUIRE_MESSAGE(run_cli(dir, "generate '" + (dir / "scene-2d.json").string() + "' -o '" + (dir / "packing-2d.json").string() + "' --quiet") == 0, errors());
  REQUIRE_MESSAGE(run_cli(dir, "render '" + (dir / "packing-2d.json").string() + "' -o '" + (dir / "packing-2d.png").string() + "'") == 0, errors());
  check_png(dir / "packing-2d.png");

  // 3D: touching fcc spheres, two of them shrunk into rattlers, as extended XYZ.
  hardpack::Packing fcc = hardpack::testing::face_centred_cubic(3);
  fcc.radii[0] *= 0.8;
  fcc.radii[53] *= 0.8;
  hardpack::export_packing((dir / "fcc.xyz").string(), hardpack::PackingFormat::extended_xyz, fcc, {});
  REQUIRE_MESSAGE(run_cli(dir, "render '" + (dir / "fcc.xyz").string() + "' -o '" + (dir / "fcc.png").string() + "'") == 0, errors());
  check_png(dir / "fcc.png");

  // An enumeration of 6 disks: a contact sheet of its distinct packings.
  std::ofstream(dir / "scene-6.json")
      << R"({"dimension": 2, "seed": 1, "particles": {"count": 6, "distribution": {"type": "bidisperse", "ratio": 1.4, "fraction_small": 0.5}}})";
  REQUIRE_MESSAGE(run_cli(dir, "enumerate '" + (dir / "scene-6.json").string() + "' --trials 12 -o '" + (dir / "enumeration.json").string() + "' --quiet") == 0, errors());
  REQUIRE_MESSAGE(run_cli(dir, "render '" + (dir / "enumeration.json").string() + "' -o '" + (dir / "sheet.png").string() + "'") == 0, errors());
  check_png(dir / "sheet.png");
  CHECK(errors().find("panel(s) drawn") != std::string::npos);

  // Bad input: exit 2, the file named, no picture.
  std::ofstream(dir / "broken.csv") << "# box: 4 4\n1 1\n";
  CHECK(run_cli(dir, "render '" + (dir / "broken.csv").string() + "' -o '" + (dir / "broken.png").string() + "'") == 2);
  CHECK(errors().find((dir / "broken.csv").string() + ":2: expected 'x y r'") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "broken.png"));
}
