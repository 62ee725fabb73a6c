// The real programs read what hardpack writes. LAMMPS and LIGGGHTS read_data a hardpack packing,
// run 0 steps with a granular pair style, and report through their own log (atom count, box at 17
// digits) and dump (radii, positions) exactly the packing hardpack wrote; the LAMMPS dump reads back
// into hardpack bit for bit. 2D runs use "dimension 2", z = 0 and z bounds -0.5 0.5, with enforce2d.
// The round trip as recipes: a packing with overlapping (inflated) radii relaxes for 200 steps without
// damping or friction (LAMMPS gran/hooke in LJ units; LIGGGHTS Hertz in SI, through --scale 0.001),
// is dumped at 17 digits with its contact forces (compute pair/local, pair/gran/local) and read back
// by `hardpack convert`; energy conservation, the contact law and the box tie the result to the run.
// ASE reads the extended XYZ file, and hardpack reads what ASE writes. Each part skips, saying so,
// when its program is absent.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include <boost/random/uniform_real_distribution.hpp>
#include <nlohmann/json.hpp>

#include "core/geometry.hpp"
#include "core/random.hpp"
#include "interop/format_dispatch.hpp"
#include "interop/text_lines.hpp"
#include "io/packing_json.hpp"
#include "support/brute_force_overlap.hpp"
#include "support/external_program.hpp"
#include "support/jittered_crystal.hpp"
#include "support/lattices.hpp"
#include "support/temporary_directory.hpp"
#include "support/text_file.hpp"

namespace fs = std::filesystem;
using hardpack::Packing;
using hardpack::PackingFormat;

using hardpack::testing::read_text;

namespace {

using hardpack::testing::find_program;
using hardpack::testing::run_in;
using hardpack::testing::TemporaryDirectory;

using hardpack::testing::jittered_crystal;

// The atom count LAMMPS prints while reading the data file ("  108 atoms").
std::optional<std::size_t> atoms_read(const std::string& log) {
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    const auto fields = hardpack::split_fields(line);
    if (fields.size() == 2 && fields[1] == "atoms") return std::stoul(std::string(fields[0]));
  }
  return std::nullopt;
}

// The thermo line after the header "Step Atoms Xlo Xhi Ylo Yhi Zlo Zhi".
std::vector<double> thermo_values(const std::string& log) {
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    const auto fields = hardpack::split_fields(line);
    if (fields.size() == 8 && fields[0] == "Step" && std::getline(lines, line)) {
      std::vector<double> values;
      for (std::string_view field : hardpack::split_fields(line)) values.push_back(hardpack::parse_finite(field).value_or(NAN));
      return values;
    }
  }
  return {};
}

// The rows of the dump's last snapshot ("id type x y z radius ..."), read here without the library's reader.
std::vector<std::vector<double>> dump_rows(const fs::path& path) {
  std::istringstream lines(read_text(path));
  std::vector<std::vector<double>> rows;
  bool atoms = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("ITEM:", 0) == 0) {
      atoms = line.rfind("ITEM: ATOMS", 0) == 0;
      if (atoms) rows.clear();
    } else if (atoms) {
      std::vector<double> row;
      for (std::string_view field : hardpack::split_fields(line)) row.push_back(hardpack::parse_finite(field).value_or(NAN));
      rows.push_back(row);
    }
  }
  return rows;
}

struct Client {
  std::string program;
  std::string setup;      // everything before read_data
  std::string physics;    // the granular pair style and what it needs
  std::string dump_format;
};

const Client lammps{"lmp", "units lj\natom_style sphere\nboundary p p p\ncomm_modify vel yes\n",
                    "pair_style gran/hooke 1000.0 NULL 0.0 NULL 0.5 0\npair_coeff * *\nneighbor 0.2 bin\n",
                    "dump_modify out format float %.17g sort id\n"};
const Client liggghts{"liggghts", "atom_style sphere\natom_modify map array\nboundary p p p\nnewton off\ncommunicate single vel yes\nunits si\n",
                      "neighbor 0.2 bin\nneigh_modify delay 0\n"
                      "fix m1 all property/global youngsModulus peratomtype 5.e6\n"
                      "fix m2 all property/global poissonsRatio peratomtype 0.45\n"
                      "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.9\n"
                      "fix m4 all property/global coefficientFriction peratomtypepair 1 0.5\n"
                      "pair_style gran model hertz tangential history\npair_coeff * *\ntimestep 1e-6\n",
                      "dump_modify out format \"%d %d %.17g %.17g %.17g %.17g\" sort id\n"};

// Runs `setup` (which reads packing.data) for 0 steps with the thermo line of the box and a dump of
// every atom (out.dump); checks that the log read `atoms` atoms and kept them. Returns the thermo line
// (step atoms xlo xhi ylo yhi zlo zhi).
std::vector<double> run_zero_steps(const fs::path& program, const Client& client, const TemporaryDirectory& dir,
                                   const std::string& setup, std::size_t atoms) {
  const std::string script = setup + "thermo_style custom step atoms xlo xhi ylo yhi zlo zhi\nthermo_modify format float %.17g\n"
                             "dump out all custom 1 out.dump id type x y z radius\n" + client.dump_format + "run 0\n";
  std::ofstream(dir / "in.run") << script;
  REQUIRE_MESSAGE(run_in(dir.path(), "'" + program.string() + "' -in in.run -log log.txt -screen none") == 0,
                  read_text(dir / "log.txt"));
  const std::string log = read_text(dir / "log.txt");
  CHECK(atoms_read(log) == atoms);
  const std::vector<double> thermo = thermo_values(log);
  REQUIRE(thermo.size() == 8);
  CHECK(thermo[1] == atoms);
  return thermo;
}

// Runs the client on a hardpack data file and checks its log and dump against the packing.
void check_client_reads(const Client& client, int dimension) {
  const auto program = find_program(client.program);
  if (!program) {
    MESSAGE("skipped: " << client.program << " is not installed (Debian package " << client.program << ")");
    return;
  }
  CAPTURE(client.program);
  CAPTURE(dimension);
  const TemporaryDirectory dir("hardpack-interop-" + client.program + "-" + std::to_string(dimension));
  const Packing packing = jittered_crystal(dimension, 100 + dimension, 8, 5);
  hardpack::export_packing((dir / "packing.data").string(), PackingFormat::lammps_data, packing, {});
  std::string setup = (dimension == 2 ? "dimension 2\n" : "") + client.setup + "read_data packing.data\n" + client.physics;
  if (dimension == 2) setup += "fix flat all enforce2d\n";
  const std::vector<double> thermo = run_zero_steps(*program, client, dir, setup, packing.size());
  const std::vector<double> expected_box = {0, packing.box[0], 0, packing.box[1],
                                            dimension == 2 ? -0.5 : 0, dimension == 2 ? 0.5 : packing.box[2]};
  for (int k = 0; k < 6; ++k) CHECK(thermo[2 + k] == expected_box[k]);

  const auto rows = dump_rows(dir / "out.dump");
  REQUIRE(rows.size() == packing.size());
  std::size_t mismatched = 0;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    REQUIRE(rows[i].size() == 6);
    mismatched += rows[i][0] != static_cast<double>(i + 1) || rows[i][5] != packing.radii[i];
    for (int a = 0; a < 3; ++a) mismatched += rows[i][2 + a] != (a < dimension ? packing.position(i)[a] : 0.0);
  }
  CHECK(mismatched == 0);

  if (client.program == "lmp") {  // LAMMPS writes the dump's box bounds at full precision: the dump reads back exactly
    const Packing back = hardpack::import_packing((dir / "out.dump").string(), PackingFormat::lammps_dump, {}).packing;
    CHECK(back.dimension == dimension);
    CHECK(back.box == packing.box);
    CHECK(back.positions == packing.positions);
    CHECK(back.radii == packing.radii);
  }
}

std::string python() { return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3"; }

// A relaxation of overlapping particles in the real program, as the documentation's recipe runs it.
struct Relaxation {
  std::string program;
  std::string script;       // reads packing.data; writes relaxed.dump and forces.dump at the last step
  double scale;             // the program's length per hardpack length
  double density;           // mass per volume, (4/3) pi r^3 in 3D for both programs
  double duration;          // simulated time of the run
  double (*force)(double overlap, double ri, double rj);   // the normal contact force (the only one:
  double (*energy)(double overlap, double ri, double rj);  // no friction, no damping) and its energy
};

constexpr double hooke_kn = 1000.0;
constexpr double hertz_young = 5e6, hertz_poisson = 0.45;
double hertz_effective_modulus() { return hertz_young / (2 * (1 - hertz_poisson * hertz_poisson)); }

const Relaxation lammps_relaxation{
    "lmp",
    "units lj\natom_style sphere\nboundary p p p\ncomm_modify vel yes\nread_data packing.data\n"
    "pair_style gran/hooke 1000.0 NULL 0.0 NULL 0.0 0\npair_coeff * *\nneighbor 0.2 bin\n"
    "timestep 0.0005\nfix integrate all nve/sphere\n"
    "thermo_style custom step atoms xlo xhi ylo yhi zlo zhi\nthermo_modify format float %.17g\n"
    "compute ids all property/local patom1 patom2\ncompute pair all pair/local fx fy fz\n"
    "dump forces all local 200 forces.dump c_ids[1] c_ids[2] c_pair[1] c_pair[2] c_pair[3]\n"
    "dump_modify forces format float %.17g\n"
    "dump atoms all custom 200 relaxed.dump id type x y z radius vx vy vz\n"
    "dump_modify atoms format float %.17g sort id\nrun 200\n",
    1.0, 1.0, 200 * 0.0005,
    [](double overlap, double, double) { return hooke_kn * overlap; },
    [](double overlap, double, double) { return hooke_kn * overlap * overlap / 2; }};

const Relaxation liggghts_relaxation{
    "liggghts",
    "atom_style sphere\natom_modify map array\nboundary p p p\nnewton off\ncommunicate single vel yes\nunits si\n"
    "read_data packing.data\nneighbor 0.0002 bin\nneigh_modify delay 0\n"
    "fix m1 all property/global youngsModulus peratomtype 5.e6\n"
    "fix m2 all property/global poissonsRatio peratomtype 0.45\n"
    "fix m3 all property/global coefficientRestitution peratomtypepair 1 1.0\n"
    "fix m4 all property/global coefficientFriction peratomtypepair 1 0.0\n"
    "pair_style gran model hertz tangential history\npair_coeff * *\n"
    "timestep 1e-6\nfix integrate all nve/sphere\n"
    "thermo_style custom step atoms xlo xhi ylo yhi zlo zhi\nthermo_modify format float %.17g\n"
    "compute pair all pair/gran/local id force\n"
    "dump forces all local 200 forces.dump c_pair[1] c_pair[2] c_pair[3] c_pair[4] c_pair[5] c_pair[6]\n"
    "dump_modify forces format \"%.17g %.17g %.17g %.17g %.17g %.17g\"\n"
    "dump atoms all custom 200 relaxed.dump id type x y z radius vx vy vz\n"
    "dump_modify atoms format \"%d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g\" sort id\nrun 200\n",
    1e-3, 2500.0, 200 * 1e-6,
    [](double overlap, double ri, double rj) {
      return 4.0 / 3 * hertz_effective_modulus() * std::sqrt(ri * rj / (ri + rj)) * std::pow(overlap, 1.5);
    },
    [](double overlap, double ri, double rj) {
      return 8.0 / 15 * hertz_effective_modulus() * std::sqrt(ri * rj / (ri + rj)) * std::pow(overlap, 2.5);
    }};

int run_cli(const fs::path& directory, const std::string& arguments, const std::string& errors) {
  const std::string line = "cd '" + directory.string() + "' && '" HARDPACK_CLI "' " + arguments + " 2> " + errors;
  const int status = std::system(line.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Elastic energy of every overlapping pair (brute force), in the program's units; the packing in hardpack's.
double elastic_energy(const Packing& packing, const Relaxation& run) {
  double total = 0;
  for (std::size_t i = 0; i < packing.size(); ++i)
    for (std::size_t j = i + 1; j < packing.size(); ++j) {
      const double gap = hardpack::testing::relative_gap(packing, i, j);
      if (gap < 0) {
        const double ri = packing.radii[i] * run.scale, rj = packing.radii[j] * run.scale;
        total += run.energy(-gap * (ri + rj), ri, rj);
      }
    }
  return total;
}

double mass_of(double radius, const Relaxation& run) { return run.density * 4.0 / 3 * M_PI * radius * radius * radius; }

// hardpack -> program (convert), the relaxation, program -> hardpack (convert, with the contact forces).
void check_relaxation_round_trip(const Relaxation& run) {
  const auto program = find_program(run.program);
  if (!program) {
    MESSAGE("skipped: " << run.program << " is not installed (Debian package " << run.program << ")");
    return;
  }
  CAPTURE(run.program);
  const TemporaryDirectory dir("hardpack-interop-relax-" + run.program);
  // Radii 10 % above the jittered crystal's, which leave every particle touching: overlaps of a few %.
  Packing packing = jittered_crystal(3, 300, 8, 5);
  for (double& r : packing.radii) r *= 1.1;
  hardpack::export_packing((dir / "packing.json").string(), PackingFormat::json, packing, {});
  const double initial_energy = elastic_energy(packing, run);
  REQUIRE(initial_energy > 0);

  const std::string scale = hardpack::format_double(run.scale), back_scale = hardpack::format_double(1 / run.scale);
  REQUIRE(run_cli(dir.path(), "convert packing.json packing.data --overlap-tolerance 0.2 --scale " + scale + " --density " +
                                  hardpack::format_double(run.density), "to.err") == 0);
  std::ofstream(dir / "in.relax") << run.script;
  REQUIRE_MESSAGE(run_in(dir.path(), "'" + program->string() + "' -in in.relax -log log.txt -screen none") == 0,
                  read_text(dir / "log.txt"));
  const std::string log = read_text(dir / "log.txt");
  const std::vector<double> thermo = thermo_values(log);
  REQUIRE(thermo.size() == 8);
  CHECK(thermo[1] == packing.size());
  std::string box;
  for (int a = 0; a < 3; ++a) {
    CHECK(thermo[3 + 2 * a] - thermo[2 + 2 * a] == packing.box[a] * run.scale);  // the program kept the data file's box
    box += (a ? "," : "") + hardpack::format_double(thermo[3 + 2 * a] - thermo[2 + 2 * a]);
  }

  // Between re-neighbourings the programs let atoms stray outside the box: the recipe needs --wrap.
  const std::string back = "convert relaxed.dump back.json --overlap-tolerance 0.2 --contact-forces forces.dump --scale " + back_scale;
  REQUIRE(run_cli(dir.path(), back + " --box " + box + " --wrap", "back.err") == 0);
  const std::string converted = read_text(dir / "back.err");
  MESSAGE(converted);
  CHECK(converted.find("warning") == std::string::npos);
  CHECK(run_cli(dir.path(), back, "unwrapped.err") == 2);
  const std::string unwrapped = read_text(dir / "unwrapped.err");
  CAPTURE(unwrapped);
  CHECK(unwrapped.find("--wrap folds it back in") != std::string::npos);
  REQUIRE(run_cli(dir.path(), "convert relaxed.dump boxless.json --wrap --overlap-tolerance 0.2 --scale " + back_scale, "boxless.err") == 0);
  const std::string boxless = read_text(dir / "boxless.err");
  CAPTURE(boxless);
  // LAMMPS writes the dump's bounds at 17 digits, LIGGGHTS at 6: only LIGGGHTS's leave the warning.
  CHECK((boxless.find("pass the exact lengths with --box") != std::string::npos) == (run.program == "liggghts"));

  const nlohmann::json document = hardpack::load_json((dir / "back.json").string());
  const Packing relaxed = hardpack::packing_from_json(document);
  REQUIRE(relaxed.size() == packing.size());
  REQUIRE(relaxed.dimension == 3);
  std::size_t radii_changed = 0;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    // The radius travels as r * scale (17 digits) and back times 1 / scale: each product rounded once.
    radii_changed += relaxed.radii[i] != packing.radii[i] * run.scale * (1 / run.scale);
    CHECK(std::abs(relaxed.radii[i] - packing.radii[i]) <= 2 * (std::nextafter(packing.radii[i], 1e300) - packing.radii[i]));
  }
  CHECK(radii_changed == 0);
  for (int a = 0; a < 3; ++a) CHECK(relaxed.box[a] == packing.box[a] * run.scale * (1 / run.scale));

  // Energy: the run conserves it (velocity Verlet, no damping), so the kinetic energy of the dumped
  // velocities and the elastic energy of the read-back overlaps add up to the initial elastic energy.
  const auto rows = dump_rows(dir / "relaxed.dump");
  REQUIRE(rows.size() == packing.size());
  double kinetic = 0, largest_displacement = 0, allowed_displacement = 1e300;
  std::size_t too_far = 0;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const std::vector<double>& row = rows[i];
    REQUIRE(row.size() == 9);
    const double mass = mass_of(row[5], run);
    kinetic += mass * (row[6] * row[6] + row[7] * row[7] + row[8] * row[8]) / 2;
    double squared = 0;
    for (int a = 0; a < 3; ++a) {
      const double dx = hardpack::testing::nearest_separation(relaxed.position(i)[a] - packing.position(i)[a], packing.box[a]);
      squared += dx * dx;
    }
    // No particle can be faster than all the initial energy as its kinetic energy allows.
    const double displacement = std::sqrt(squared) * run.scale, bound = run.duration * std::sqrt(2 * initial_energy / mass);
    largest_displacement = std::max(largest_displacement, displacement / (2 * row[5]));
    allowed_displacement = std::min(allowed_displacement, bound / (2 * row[5]));
    too_far += displacement > bound;
  }
  const double final_energy = kinetic + elastic_energy(relaxed, run);
  MESSAGE(run.program << ": initial elastic energy " << initial_energy << ", final kinetic " << kinetic << " + elastic "
                      << final_energy - kinetic << "; largest displacement " << largest_displacement << " diameters");
  CHECK(final_energy == doctest::Approx(initial_energy).epsilon(2e-3));  // measured: 2e-4 (LAMMPS), 8e-5 (LIGGGHTS)
  CHECK(kinetic > 0.05 * initial_energy);  // the particles did move apart
  CHECK(too_far == 0);
  CHECK(largest_displacement > 1e-4);

  // Contact forces: exactly the overlapping pairs of the read-back packing, each with the contact law's force.
  REQUIRE(document.contains("contact_forces"));
  std::map<std::pair<std::size_t, std::size_t>, double> forces;
  for (const auto& entry : document.at("contact_forces")) forces[{entry[0].get<std::size_t>(), entry[1].get<std::size_t>()}] = entry[2];
  std::size_t overlapping = 0, mismatched = 0;
  double worst = 0;
  for (std::size_t i = 0; i < relaxed.size(); ++i)
    for (std::size_t j = i + 1; j < relaxed.size(); ++j) {
      const double gap = hardpack::testing::relative_gap(relaxed, i, j);
      const auto found = forces.find({i, j});
      if (gap >= 0) {
        mismatched += found != forces.end();
        continue;
      }
      ++overlapping;
      if (found == forces.end()) {
        ++mismatched;
        continue;
      }
      const double ri = relaxed.radii[i] * run.scale, rj = relaxed.radii[j] * run.scale;
      const double expected = run.force(-gap * (ri + rj), ri, rj);
      worst = std::max(worst, std::abs(found->second - expected) / expected);
    }
  MESSAGE(run.program << ": " << overlapping << " overlapping pairs, largest relative force error " << worst);
  CHECK(overlapping > 0);
  CHECK(forces.size() == overlapping);
  CHECK(mismatched == 0);
  CHECK(worst < 1e-9);

  if (run.scale != 1) CHECK(document.at("provenance").at("length_scale") == 1 / run.scale);
  CHECK(document.at("provenance").at("inputs") == nlohmann::json({"relaxed.dump", "forces.dump"}));
  if (std::system((python() + " -c 'import jsonschema' 2>/dev/null").c_str()) != 0) {
    MESSAGE("skipped the JSON Schema check: python3 cannot import jsonschema (Debian package python3-jsonschema)");
    return;
  }
  const fs::path schema = fs::path(HARDPACK_SOURCE_DIR) / "data/schema/packing.schema.json";
  for (const char* name : {"back.json", "boxless.json"})
    CHECK(run_in(dir.path(), python() + " -c \"import json, sys, jsonschema; jsonschema.validate(json.load(open(sys.argv[1])), "
                                        "json.load(open(sys.argv[2])))\" " + name + " '" + schema.string() + "'") == 0);
}

}  // namespace

TEST_CASE("LAMMPS reads hardpack's data file: N atoms, the box and the radii; its dump reads back exactly") {
  for (int dimension : {2, 3}) check_client_reads(lammps, dimension);
}

TEST_CASE("LAMMPS reads a walled data file (boundary p p f): every atom kept, its ff dump reads back as the walled packing") {
  const auto program = find_program(lammps.program);
  if (!program) {
    MESSAGE("skipped: lmp is not installed (Debian package lammps)");
    return;
  }
  // A simple cubic crystal of touching spheres whose bottom and top layers touch the walls at z = 0 and 4.
  Packing packing;
  packing.dimension = 3;
  packing.box = {4, 4, 4};
  packing.boundary.periodic = {true, true, false};
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        packing.positions.insert(packing.positions.end(), {i + 0.5, j + 0.5, k + 0.5});
        packing.radii.push_back(0.5);
      }
  const TemporaryDirectory dir("hardpack-interop-lammps-walls");
  hardpack::export_packing((dir / "packing.data").string(), PackingFormat::lammps_data, packing, {});
  CHECK(read_text(dir / "packing.data").find("(boundary p p f)") != std::string::npos);
  std::string setup = lammps.setup;
  setup.replace(setup.find("boundary p p p"), 14, "boundary p p f");
  // No atom lost through the fixed boundary.
  const std::vector<double> thermo = run_zero_steps(*program, lammps, dir, setup + "read_data packing.data\n" + lammps.physics,
                                                    packing.size());
  CHECK(thermo[6] == 0);
  CHECK(thermo[7] == 4);
  CHECK(read_text(dir / "out.dump").find("ITEM: BOX BOUNDS pp pp ff") != std::string::npos);
  const Packing back = hardpack::import_packing((dir / "out.dump").string(), PackingFormat::lammps_dump, {}).packing;
  CHECK(back.boundary == packing.boundary);
  CHECK(back.box == packing.box);
  CHECK(back.positions == packing.positions);
  CHECK(back.radii == packing.radii);
}

TEST_CASE("LIGGGHTS reads hardpack's data file: N atoms, the box and the radii") {
  for (int dimension : {2, 3}) check_client_reads(liggghts, dimension);
}

TEST_CASE("LAMMPS round trip: a soft relaxation read back with its contact forces; energy and the contact law check it") {
  check_relaxation_round_trip(lammps_relaxation);
}

TEST_CASE("LIGGGHTS round trip in SI units (--scale): a soft relaxation read back with its contact forces and --box") {
  check_relaxation_round_trip(liggghts_relaxation);
}

TEST_CASE("ASE reads hardpack's extended XYZ, and hardpack reads ASE's") {
  if (std::system((python() + " -c 'import ase.io' 2>/dev/null").c_str()) != 0) {
    MESSAGE("skipped: python3 cannot import ase (Debian package python3-ase)");
    return;
  }
  const TemporaryDirectory dir("hardpack-interop-ase");
  const char* script =
      "import json, sys, ase.io\n"
      "a = ase.io.read(sys.argv[1], format='extxyz')\n"
      "json.dump({'n': len(a), 'cell': a.cell.array.tolist(), 'pbc': a.pbc.tolist(), 'positions': a.positions.tolist(),\n"
      "           'radius': a.arrays['radius'].tolist()}, open(sys.argv[2], 'w'))\n"
      "ase.io.write(sys.argv[3], a, format='extxyz')\n";
  std::ofstream(dir / "ase_check.py") << script;
  for (int dimension : {2, 3}) {
    CAPTURE(dimension);
    const Packing packing = jittered_crystal(dimension, 200 + dimension, 8, 5);
    hardpack::export_packing((dir / "packing.xyz").string(), PackingFormat::extended_xyz, packing, {});
    REQUIRE(run_in(dir.path(), python() + " ase_check.py packing.xyz seen.json written.xyz") == 0);
    const nlohmann::json seen = nlohmann::json::parse(read_text(dir / "seen.json"));
    CHECK(seen.at("n") == packing.size());
    for (int a = 0; a < dimension; ++a) CHECK(seen.at("cell")[a][a].get<double>() == packing.box[a]);
    CHECK(seen.at("pbc") == nlohmann::json({true, true, dimension == 3}));
    std::size_t mismatched = 0;
    for (std::size_t i = 0; i < packing.size(); ++i) {
      mismatched += seen.at("radius")[i].get<double>() != packing.radii[i];
      for (int a = 0; a < 3; ++a)
        mismatched += seen.at("positions")[i][a].get<double>() != (a < dimension ? packing.position(i)[a] : 0.0);
    }
    CHECK(mismatched == 0);

    // ASE writes 8 decimals.
    const Packing back = hardpack::import_packing((dir / "written.xyz").string(), PackingFormat::extended_xyz, {}).packing;
    CHECK(back.dimension == dimension);
    REQUIRE(back.size() == packing.size());
    double largest = 0;
    for (std::size_t k = 0; k < back.positions.size(); ++k) largest = std::max(largest, std::abs(back.positions[k] - packing.positions[k]));
    for (std::size_t i = 0; i < back.size(); ++i) largest = std::max(largest, std::abs(back.radii[i] - packing.radii[i]));
    CHECK(largest < 1e-8);
  }
}
