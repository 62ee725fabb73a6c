// The soft-sphere benchmark: the same start minimised by hardpack's FIRE 2.0 and by LAMMPS's, both
// stopping when the largest force on a particle falls below the same tolerance, CPU time of each
// measured in this run (LAMMPS's as the child process's user + system time).
//
// The common problem: 3D monodisperse spheres (sigma = 1, mass 1) at random centres at phi = 0.70,
// harmonic V = (eps/2)(1 - r/sigma)^2. LAMMPS gets V and -dV/dr tabulated at 20000 points
// (pair_style table spline), the max norm (largest force vector on an atom), FIRE with semi-implicit
// Euler, dmax 0.1, neighbour skin 0.1 and dt_max = 10 dt = 0.4; hardpack (the same FIRE 2.0 steps, skin 0.2)
// runs twice, at its bound (0.8 * 2 / omega_max of the
// start) and at 0.4. A tabulated force
// is good to ~1e-10 of F_0 near contact, so the tolerance is 1e-10 F_0, not the onset's 1e-14.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/random/uniform_real_distribution.hpp>

#include "soft_benchmark.hpp"

#include "core/build_revision.hpp"
#include "core/cpu_time.hpp"
#include "core/number_format.hpp"
#include "core/random.hpp"
#include "interop/format_dispatch.hpp"
#include "markdown_rows.hpp"
#include "protocols/make_packing.hpp"
#include "scene/scene.hpp"
#include "soft/soft_minimisation.hpp"

namespace hardpack::bench {

namespace {

namespace fs = std::filesystem;

constexpr double start_packing_fraction = 0.70;
constexpr double force_tolerance = 1e-10;  // in F_0 = eps / sigma
constexpr int table_points = 20000;
constexpr double lammps_timestep = 0.04, lammps_tmax = 10;  // dt_max = tmax dt
constexpr double lammps_max_time_step = lammps_timestep * lammps_tmax;

Packing random_start(std::size_t count, std::uint64_t seed) {
  Packing packing;
  packing.dimension = 3;
  packing.radii.assign(count, 0.5);
  const double length = std::cbrt(static_cast<double>(count) * M_PI / 6 / start_packing_fraction);
  packing.box.assign(3, length);
  RandomEngine random = make_engine(seed, RandomStream::positions, 0);
  packing.positions.resize(3 * count);
  for (double& x : packing.positions) x = boost::random::uniform_real_distribution<double>(0.0, length)(random);
  return packing;
}

struct LammpsRun {
  bool ran = false;
  std::string failure;
  double cpu = 0, energy_per_particle = 0, max_force = 0;
  long iterations = 0;
};

double children_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

void write_inputs(const fs::path& dir, const Packing& start) {
  WriteOptions options;
  options.lammps_density = 6 / M_PI;  // mass 1 for sigma = 1, as hardpack's
  export_packing((dir / "start.data").string(), PackingFormat::lammps_data, start, options);
  std::ofstream table(dir / "harmonic.table");
  table.precision(17);
  table << "HARMONIC\nN " << table_points << " R 1e-4 1.0\n\n";
  for (int k = 0; k < table_points; ++k) {
    const double r = 1e-4 + (1.0 - 1e-4) * k / (table_points - 1);
    table << k + 1 << ' ' << r << ' ' << 0.5 * (1 - r) * (1 - r) << ' ' << 1 - r << '\n';
  }
  std::ofstream input(dir / "in.minimise");
  input << "units lj\natom_style sphere\nboundary p p p\nread_data start.data\n"
           "pair_style table spline " << table_points << "\npair_coeff * * harmonic.table HARMONIC 1.0\n"
           "neighbor 0.1 bin\nneigh_modify every 1 delay 0 check yes\ntimestep " << lammps_timestep << "\n"
           "min_style fire\nmin_modify norm max dmax 0.1 tmax " << lammps_tmax << " integrator eulerimplicit\n"
           "thermo_style custom step pe fmax\nthermo 100000\n"
           "minimize 0.0 " << force_tolerance << " 10000000 100000000\n";
}

LammpsRun run_lammps(const Packing& start) {
  LammpsRun run;
  if (std::system("command -v lmp >/dev/null 2>&1") != 0) {
    run.failure = "lmp not found (Debian package lammps)";
    return run;
  }
  const fs::path dir = fs::temp_directory_path() / ("hardpack-bench-soft-" + std::to_string(getpid()));
  fs::create_directories(dir);
  write_inputs(dir, start);
  const double before = children_cpu_seconds();
  const std::string command = "cd '" + dir.string() + "' && lmp -in in.minimise -log log.lammps -screen none";
  const int status = std::system(command.c_str());
  run.cpu = children_cpu_seconds() - before;
  std::ifstream log(dir / "log.lammps");
  std::stringstream text;
  text << log.rdbuf();
  const std::string out = text.str();
  std::smatch m;
  if (status != 0 || !std::regex_search(out, m, std::regex(R"(Iterations, force evaluations = (\d+))"))) {
    run.failure = "lmp failed (status " + std::to_string(status) + "), its log in " + dir.string();
    return run;
  }
  run.iterations = std::stol(m[1]);
  // The energy per atom (lj units normalise it) and the largest atom force after the minimisation.
  if (std::regex_search(out, m, std::regex(R"(Energy initial, next-to-last, final = \s*\S+\s+\S+\s+(\S+))")))
    run.energy_per_particle = std::stod(m[1]);
  if (std::regex_search(out, m, std::regex(R"(Force max component initial, final = \s*\S+\s+(\S+))")))
    run.max_force = std::stod(m[1]);
  run.ran = true;
  fs::remove_all(dir);
  return run;
}

// Two hardpack rows against one LAMMPS run: dt_max from the start's Gershgorin bound (hardpack's
// rule), and LAMMPS's dt_max = 0.4 (the same FIRE settings on both sides).
void print_minimisation_rows(std::size_t count) {
  const Packing start = random_start(count, 1);
  const LammpsRun lammps = run_lammps(start);
  for (const double max_time_step : {0.0, lammps_max_time_step}) {
    Packing packing = start;
    soft::SoftMinimisationOptions options;
    options.force_tolerance = force_tolerance;
    options.max_time_step = max_time_step;
    const soft::SoftMinimisation ours = soft::minimise_soft(packing, {1.0, 2.0}, options);
    const std::string dt_max = max_time_step > 0 ? format_number("%.2g", max_time_step) : "bound";
    if (!lammps.ran) {
      print_row({std::to_string(count), dt_max, std::to_string(ours.iterations), std::to_string(ours.list_builds),
                 format_number("%.2f", ours.seconds), format_number("%.6e", ours.energy_per_particle), lammps.failure, "", "", "", "", ""});
      continue;
    }
    print_row({std::to_string(count), dt_max, std::to_string(ours.iterations), std::to_string(ours.list_builds),
               format_number("%.2f", ours.seconds), format_number("%.6e", ours.energy_per_particle), std::to_string(lammps.iterations),
               format_number("%.2f", lammps.cpu), format_number("%.6e", lammps.energy_per_particle),
               format_number("%.2g", lammps.max_force), format_number("%.2f", lammps.cpu / ours.seconds),
               format_number("%.2f", (lammps.cpu / static_cast<double>(lammps.iterations)) /
                                         (ours.seconds / static_cast<double>(ours.iterations)))});
  }
}

void print_onset_row(std::size_t count) {
  const nlohmann::json scene = {{"dimension", 3}, {"particles", {{"count", count}}}, {"seed", 1}, {"protocol", {{"type", "soft"}}}};
  const double start = thread_cpu_seconds();
  const PackingRun run = make_packing(parse_scene(scene));
  const double seconds = thread_cpu_seconds() - start;
  const SoftResult& onset = std::get<SoftResult>(run.result);
  print_row({std::to_string(count), format_number("%.8f", onset.unjammed_packing_fraction) + " – " +
                                        format_number("%.8f", onset.jammed_packing_fraction),
             format_number("%.3g", onset.energy_per_particle), std::to_string(onset.minimisations),
             std::to_string(onset.iterations), format_number("%.1f", seconds)});
}

}  // namespace

void print_soft_benchmark(bool quick, bool large) {
  std::printf("hardpack %s (%s) bench soft%s%s\n\n", HARDPACK_VERSION, build_git_revision(), quick ? " --quick" : "",
              large ? " --large" : "");
  std::printf("FIRE from random centres at phi = %.2f, 3D monodisperse, harmonic, to the largest force below %.0e eps/sigma; "
              "LAMMPS: min_style fire on pair_style table (%d points), the same start. CPU seconds.\n\n",
              start_packing_fraction, force_tolerance, table_points);
  print_header({"N", "hardpack dt_max", "hardpack iterations", "hardpack list builds", "hardpack s", "hardpack E/N", "LAMMPS iterations", "LAMMPS s", "LAMMPS E/N",
                "LAMMPS max force", "LAMMPS / hardpack time", "LAMMPS / hardpack time per iteration"});
  print_minimisation_rows(1000);
  if (!quick) print_minimisation_rows(10000);
  std::printf("\nJamming onset by bisection (the soft protocol's defaults: harmonic, V/N window 1e-16, force "
              "tolerance 1e-14), 3D monodisperse from random centres at phi = 0.66, seed 1. CPU seconds.\n\n");
  print_header({"N", "phi_J bracket", "E/N", "minimisations", "FIRE iterations", "CPU s"});
  print_onset_row(quick ? 256 : 1000);
  if (large) print_onset_row(10000);
}

}  // namespace hardpack::bench
