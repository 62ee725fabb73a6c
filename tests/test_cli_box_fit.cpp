// Particles against their periodic box, through the binary: a particle wider than a box length
// overlaps its own image, so scenes whose particles could grow that wide and packing files that hold
// one are refused (exit 2, naming the key or file); thin boxes that are legal give packings that
// overlap nobody, themselves included, and never beat the densest packing (Kepler pi/sqrt(18) in 3D,
// Thue pi/sqrt(12) in 2D); a particle touching its own images counts them as contacts (one disk of
// the square lattice: Z = 4); overlapping packings are not certified as hard-sphere packings.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "core/packing.hpp"
#include "io/packing_json.hpp"
#include "support/brute_force_overlap.hpp"
#include "support/lattices.hpp"
#include "support/temporary_directory.hpp"
#include "support/text_file.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using hardpack::Packing;
using hardpack::testing::TemporaryDirectory;

using hardpack::testing::read_text;

namespace {

// Every run is bounded: a hang fails the test (status 124) instead of stalling the suite.
constexpr int run_timeout_seconds = 120;

struct Outcome {
  int status = -1;
  std::string errors;
  double seconds = 0;
};

Outcome run_cli(const TemporaryDirectory& dir, const std::vector<std::string>& args) {
  std::string command = "timeout " + std::to_string(run_timeout_seconds) + " '" HARDPACK_CLI "'";
  for (const std::string& a : args) command += " '" + a + "'";
  const fs::path errors = dir / "stderr.txt";
  command += " > /dev/null 2> '" + errors.string() + "'";
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(errors), seconds};
}

fs::path write_json(const TemporaryDirectory& dir, const std::string& name, const json& document) {
  const fs::path path = dir / name;
  std::ofstream(path) << document.dump();
  return path;
}

fs::path write_packing(const TemporaryDirectory& dir, const std::string& name, const Packing& packing) {
  const fs::path path = dir / name;
  hardpack::save_json(path.string(), hardpack::packing_to_json(packing));
  return path;
}

json ls_scene(int dimension, int count, const std::vector<double>& aspect, const std::string& finish) {
  return {{"dimension", dimension},
          {"particles", {{"count", count}}},
          {"protocol", {{"type", "ls"}, {"stop", {{"reduced_pressure", 1e6}}}, {"finish", finish}}},
          {"box", {{"aspect", aspect}}},
          {"seed", 1}};
}

// The packing as written, read with nlohmann alone.
Packing read_written(const fs::path& path) {
  const json document = json::parse(read_text(path));
  Packing packing;
  packing.dimension = document.at("dimension").get<int>();
  packing.box = document.at("box").at("lengths").get<std::vector<double>>();
  packing.radii = document.at("particles").at("radii").get<std::vector<double>>();
  for (const json& x : document.at("particles").at("positions"))
    for (const json& component : x) packing.positions.push_back(component.get<double>());
  return packing;
}

double packing_fraction(const Packing& p) {
  double volume = 0, box = 1;
  for (double r : p.radii) volume += p.dimension == 2 ? std::numbers::pi * r * r : 4.0 / 3.0 * std::numbers::pi * r * r * r;
  for (double l : p.box) box *= l;
  return volume / box;
}

// A thin box whose shortest length is `margin` times the largest diameter a particle can reach,
// sigma_0 (1 / phi_0)^(1/d), for N monodisperse particles at phi_0 with aspect 1 along the other axes:
// L_short^d = a^(d-1) N v / phi_0, so a = (margin^d / (N v))^(1/(d-1)) (v = pi/6 or pi/4).
double thin_aspect(int dimension, int count, double margin) {
  const double v = dimension == 3 ? std::numbers::pi / 6 : std::numbers::pi / 4;
  return std::pow(std::pow(margin, dimension) / (count * v), 1.0 / (dimension - 1));
}

}  // namespace

TEST_CASE("generate refuses boxes in which particles would overlap their own images, naming box.aspect") {
  TemporaryDirectory dir("hardpack-box-fit");
  // The boxes: phi was 0.953, 2.79, 82,279 (3D) and 0.982 (2D), and [1, 1, 1e6] hung.
  for (const double z : {0.1, 0.03, 1e-6}) {
    CAPTURE(z);
    const fs::path scene = write_json(dir, "scene.json", ls_scene(3, 50, {1, 1, z}, "none"));
    const Outcome outcome = run_cli(dir, {"generate", scene.string(), "-o", (dir / "out.json").string(), "-q"});
    CHECK(outcome.status == 2);
    CHECK(outcome.errors.find("box.aspect") != std::string::npos);
    // The length needed: (1 / 0.3)^(1/3) = 1.4938 initial diameters (LS's phi_0 = 0.3).
    CHECK(outcome.errors.find("1.494") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "out.json"));
  }
  const fs::path long_box = write_json(dir, "long.json", ls_scene(3, 50, {1, 1, 1e6}, "none"));
  const Outcome hung = run_cli(dir, {"generate", long_box.string(), "-o", (dir / "out.json").string(), "-q"});
  CHECK(hung.status == 2);
  CHECK(hung.errors.find("box.aspect") != std::string::npos);
  CHECK(hung.seconds < 10);

  // 2D, both protocols: (1 / 0.5)^(1/2) = 1.4142.
  for (const std::string protocol : {"ls", "mc"}) {
    json scene = ls_scene(2, 50, {1, 0.02}, "none");
    if (protocol == "mc") scene["protocol"] = {{"type", "mc"}};
    const fs::path path = write_json(dir, "scene2.json", scene);
    const Outcome outcome = run_cli(dir, {"generate", path.string(), "-o", (dir / "out.json").string(), "-q"});
    CHECK(outcome.status == 2);
    CHECK(outcome.errors.find("box.aspect") != std::string::npos);
    CHECK(outcome.errors.find("1.414") != std::string::npos);
  }
}

TEST_CASE("packings in thin but legal boxes overlap nobody, not even themselves, and stay below the densest packing") {
  TemporaryDirectory dir("hardpack-box-fit");
  struct Case {
    int dimension, count;
    double margin;
    std::string finish;
  };
  // Just above the refusal (margin 1.02) and a little wider; the LP finish jams exactly.
  const Case cases[] = {{3, 50, 1.02, "none"}, {3, 50, 1.02, "linear_programming"}, {3, 60, 1.3, "none"},
                        {2, 40, 1.02, "none"}, {2, 40, 1.02, "linear_programming"}, {2, 60, 1.5, "none"}};
  for (const Case& c : cases) {
    const double thin = thin_aspect(c.dimension, c.count, c.margin);
    CAPTURE(c.dimension);
    CAPTURE(c.count);
    CAPTURE(c.finish);
    CAPTURE(thin);
    std::vector<double> aspect(c.dimension, 1.0);
    aspect.back() = thin;
    const fs::path scene = write_json(dir, "scene.json", ls_scene(c.dimension, c.count, aspect, c.finish));
    const fs::path output = dir / "out.json";
    const Outcome outcome = run_cli(dir, {"generate", scene.string(), "-o", output.string(), "-q", "--no-certify"});
    REQUIRE(outcome.status == 0);
    const Packing packing = read_written(output);
    const double densest = c.dimension == 3 ? std::numbers::pi / std::sqrt(18.0) : std::numbers::pi / std::sqrt(12.0);
    const double phi = packing_fraction(packing);
    CHECK(phi < densest);
    CHECK(phi > 0.3);  // it did grow
    // No particle reaches its own image (distance: the shortest box length)...
    const double shortest = *std::min_element(packing.box.begin(), packing.box.end());
    for (double r : packing.radii) CHECK(2 * r <= shortest);
    // ...and no pair overlaps beyond round-off.
    CHECK(hardpack::testing::closest_pair(packing).gap > -1e-9);
  }
}

TEST_CASE("small systems in boxes below two diameters still generate") {
  TemporaryDirectory dir("hardpack-box-fit");
  for (const int dimension : {2, 3}) {
    for (const int count : {3, 4, 5, 6}) {
      for (const std::string protocol : {"ls", "mc"}) {
        CAPTURE(dimension);
        CAPTURE(count);
        CAPTURE(protocol);
        json scene = ls_scene(dimension, count, std::vector<double>(dimension, 1.0), "linear_programming");
        if (protocol == "mc") scene["protocol"] = {{"type", "mc"}, {"iterations", 300}};
        const fs::path path = write_json(dir, "small.json", scene);
        const fs::path output = dir / "small-out.json";
        const Outcome outcome = run_cli(dir, {"generate", path.string(), "-o", output.string(), "-q", "--no-certify"});
        REQUIRE(outcome.status == 0);
        const Packing packing = read_written(output);
        const double diameter = 2 * packing.radii[0];
        // The small boxes of enumerations, narrower than two diameters (all but 2D N = 5, 6).
        if (dimension == 3 || count <= 4) CHECK(packing.box[0] < 2 * diameter);
        CHECK(packing.box[0] >= diameter);
        CHECK(hardpack::testing::closest_pair(packing).gap > -1e-9);
      }
    }
  }
}

TEST_CASE("a particle touching its own images counts them as contacts; one wider than the box is refused") {
  TemporaryDirectory dir("hardpack-box-fit");
  // One disk of diameter 1 in the unit square: the square lattice, Z = 4 (its four images).
  const Packing one_disk = hardpack::testing::square(1);
  const fs::path touching = write_packing(dir, "touching.json", one_disk);
  const fs::path analysis = dir / "analysis.json";
  const Outcome outcome =
      run_cli(dir, {"analyze", touching.string(), "--only", "contacts", "-o", analysis.string(), "--quiet"});
  REQUIRE(outcome.status == 0);
  const json contacts = json::parse(read_text(analysis)).at("contacts");
  CHECK(contacts.at("contacts") == 2);  // the image pairs along x and along y
  CHECK(contacts.at("C_r").get<double>() == 4);
  CHECK(contacts.at("rattlers") == 0);

  Packing wider = one_disk;
  wider.radii[0] *= 1 + 1e-6;
  const fs::path refused = write_packing(dir, "wider.json", wider);
  const Outcome wide = run_cli(dir, {"analyze", refused.string(), "--quiet"});
  CHECK(wide.status == 2);
  CHECK(wide.errors.find("wider.json") != std::string::npos);
  CHECK(wide.errors.find("particles.radii[0]") != std::string::npos);
}

TEST_CASE("a packing file with a particle larger than the box is refused by every command, within seconds") {
  TemporaryDirectory dir("hardpack-box-fit");
  // 100 particles in a box of 5.6, one of them given radius 1e3 (87 s and 16.8 GB in analyze) or 1e6 (hung).
  Packing packing = hardpack::testing::random_packing(3, 100, 5.6, 0.2, 0.2, 7);
  for (const double radius : {1e3, 1e6}) {
    CAPTURE(radius);
    packing.radii[42] = radius;
    const fs::path path = write_packing(dir, "huge.json", packing);
    // The same packing as CSV columns, for the importers.
    const fs::path csv = dir / "huge.csv";
    {
      std::ofstream out(csv);
      out << "# box: 5.6 5.6 5.6\nx,y,z,r\n";
      out.precision(17);
      for (std::size_t i = 0; i < packing.size(); ++i)
        out << packing.positions[3 * i] << ',' << packing.positions[3 * i + 1] << ',' << packing.positions[3 * i + 2]
            << ',' << packing.radii[i] << '\n';
    }
    const std::vector<std::vector<std::string>> commands = {
        {"analyze", path.string(), "--quiet"},
        {"convert", path.string(), (dir / "out.xyz").string()},
        {"convert", csv.string(), (dir / "out.json").string()},
        {"render", path.string(), "-o", (dir / "out.png").string()},
        {"render", csv.string(), "-o", (dir / "out.png").string()},
        {"certify", path.string(), "--contact-tolerance", "1e-9", "--quiet"}};
    for (const auto& command : commands) {
      CAPTURE(command[0]);
      CAPTURE(command[1]);
      const Outcome outcome = run_cli(dir, command);
      CHECK(outcome.status == 2);
      CHECK(outcome.seconds < 20);
      CHECK(outcome.errors.find(fs::path(command[1]).filename().string()) != std::string::npos);
      CHECK(outcome.errors.find("particle 42") != std::string::npos);
      CHECK(outcome.errors.find("5.6") != std::string::npos);
    }
    CHECK_FALSE(fs::exists(dir / "out.xyz"));
    CHECK_FALSE(fs::exists(dir / "out.json"));
  }
}

TEST_CASE("certify refuses overlapping packings and analyze skips its certificate for them") {
  TemporaryDirectory dir("hardpack-box-fit");
  const fs::path scene = write_json(dir, "scene.json", ls_scene(3, 100, {1, 1, 1}, "linear_programming"));
  const fs::path jammed = dir / "jammed.json";
  REQUIRE(run_cli(dir, {"generate", scene.string(), "-o", jammed.string(), "-q", "--no-certify"}).status == 0);
  const json document = json::parse(read_text(jammed));
  // The jammed packing itself is certified (so that a refusal below is the overlaps' doing).
  REQUIRE(run_cli(dir, {"certify", jammed.string(), "--quiet"}).status == 0);

  // Box and positions scaled by 0.2 (the issue: 32,244 pairs overlapping by up to 80 %): the box is
  // then narrower than a diameter, refused before any certificate.
  // Scaled by 0.97: every contact overlaps by 3 % of r_i + r_j, far beyond the contact tolerance.
  for (const double scale : {0.2, 0.97}) {
    CAPTURE(scale);
    json scaled = document;
    for (json& length : scaled["box"]["lengths"]) length = length.get<double>() * scale;
    for (json& x : scaled["particles"]["positions"])
      for (json& component : x) component = component.get<double>() * scale;
    const fs::path path = write_json(dir, "scaled.json", scaled);
    const Outcome certified = run_cli(dir, {"certify", path.string(), "--quiet"});
    CHECK(certified.status == 2);
    CHECK(certified.errors.find("scaled.json") != std::string::npos);
    CHECK(certified.errors.find(scale < 0.5 ? "wider than the box" : "does not apply") != std::string::npos);
    if (scale < 0.5) continue;
    const fs::path analysis = dir / "analysis.json";
    for (const std::vector<std::string>& only : {std::vector<std::string>{}, {"--only", "certify"}}) {
      std::vector<std::string> args{"analyze", path.string(), "-o", analysis.string(), "--quiet"};
      args.insert(args.end(), only.begin(), only.end());
      REQUIRE(run_cli(dir, args).status == 0);
      const json result = json::parse(read_text(analysis));
      CHECK_FALSE(result.contains("certify"));
      REQUIRE(result.at("skipped").contains("certify"));
      CHECK(result.at("skipped").at("certify").get<std::string>().find("does not apply") != std::string::npos);
    }
  }
}
