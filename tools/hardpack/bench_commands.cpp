// hardpack bench engine|enumeration|accuracy|certify|finish|soft|deposition|shapes: the options, then the benchmark in bench/; bench
// accuracy also writes its JSON report and plots.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "accuracy_benchmark.hpp"
#include "certify_benchmark.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "deposition_benchmark.hpp"
#include "engine_benchmark.hpp"
#include "enumeration_benchmark.hpp"
#include "finish_benchmark.hpp"
#include "io/output_claim.hpp"
#include "io/packing_json.hpp"
#include "provenance.hpp"
#include "shape_benchmark.hpp"
#include "soft_benchmark.hpp"
#include "python_scripts.hpp"

namespace hardpack::cli {

int bench_engine(const Arguments& args) {
  bool quick = false, large = false;
  CommandLine line("bench engine");
  line.describe("A benchmark, not a test: every figure is measured in this run, baselines included. The table goes to stdout.");
  line.option({.name = "--quick", .help = "smaller systems, one round", .set = set_to(quick, true)});
  line.option({.name = "--large", .help = "also jam N = 1e6 (about 2 CPU hours, 1.2 GB at the peak)", .set = set_to(large, true)});
  line.parse(args);
  bench::print_engine_benchmark(quick, large);
  return 0;
}

int bench_enumeration(const Arguments& args) {
  bool quick = false;
  CommandLine line("bench enumeration");
  line.describe("MC against the number of iterations, LS against the stop pressure, trials/s against the targets; "
                "Markdown tables on stdout. A benchmark, not a test.");
  line.option({.name = "--quick", .help = "fewer trials", .set = set_to(quick, true)});
  line.parse(args);
  bench::print_enumeration_benchmark(quick);
  return 0;
}

int bench_certify(const Arguments& args) {
  bool quick = false;
  std::vector<std::string> files;
  CommandLine line("bench certify");
  line.describe("On LS packings made in this run and on the packing files given; the verdicts of both ways side by side "
                "(Markdown on stdout). A benchmark, not a test.");
  line.option({.name = "--quick", .help = "N = 250 instead of 1000, and no N = 1e4 packing", .set = set_to(quick, true)});
  line.option({.name = "--packing", .value = "FILE", .help = "also certify this packing file", .repeatable = true,
               .set = [&](const std::string& path) { files.push_back(path); }});
  line.parse(args);
  bench::print_certify_benchmark(quick, files);
  return 0;
}

int bench_finish(const Arguments& args) {
  bool quick = false, large = false;
  CommandLine line("bench finish");
  line.describe("The compression's CPU time beside the linear-programming finish's and the certificate's, one run per "
                "size (Markdown on stdout). A benchmark, not a test.");
  line.option({.name = "--quick", .help = "N = 250 and 500 instead of 1000 and 2000", .set = set_to(quick, true)});
  line.option({.name = "--large", .help = "also N = 1e4 (many CPU minutes)", .set = set_to(large, true)});
  line.parse(args);
  bench::print_finish_benchmark(quick, large);
  return 0;
}

int bench_soft(const Arguments& args) {
  bool quick = false, large = false;
  CommandLine line("bench soft");
  line.describe("FIRE minimisations side by side with LAMMPS (lmp) on the same start, then the jamming onset by "
                "bisection (Markdown on stdout). A benchmark, not a test.");
  line.option({.name = "--quick", .help = "N = 1000 only, and the onset at N = 256", .set = set_to(quick, true)});
  line.option({.name = "--large", .help = "also the N = 1e4 onset (CPU minutes)", .set = set_to(large, true)});
  line.parse(args);
  bench::print_soft_benchmark(quick, large);
  return 0;
}

int bench_deposition(const Arguments& args) {
  std::size_t particles = 10000;
  CommandLine line("bench deposition");
  line.describe("N spheres poured with e = 0.5 until settled, 0.05 <d>^2 of floor per particle, 70 <d> high, periodic "
                "sides; beside it the engine's periodic NVE row at the same N, same run (Markdown on stdout, progress "
                "on stderr). A benchmark, not a test.");
  line.option({.name = "--particles", .value = "N", .help = "the number of spheres", .default_shown = "10000",
               .set = [&](const std::string& v) { particles = static_cast<std::size_t>(integer_value(v, 100, 10000000)); }});
  line.parse(args);
  bench::print_deposition_benchmark(particles);
  return 0;
}

int bench_shapes(const Arguments& args) {
  bench::ShapeBenchmarkSettings settings;
  std::string output, plots;
  CommandLine line("bench shapes");
  line.describe("MC growth packings of 2D bidisperse ellipses, 3D spherocylinders and 3D dimers: phi and <z> against the "
                "aspect ratio from 1 to 3, with the CPU time of each point (Markdown on stdout). A benchmark, not a test.");
  line.option({.name = "--quick", .help = "N = 100, four aspect ratios, two seeds, 5000 iterations", .set = set_to(settings.quick, true)});
  line.option({.name = "--output", .alias = "-o", .value = "FILE", .help = "the JSON report", .set = store(output)});
  line.option({.name = "--plots", .value = "DIR", .help = "shapes.png, phi and <z> against alpha (needs python3-matplotlib)",
               .set = store(plots)});
  line.parse(args);
  const OutputClaim claim({}, {output}, {plots});
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  nlohmann::json report = bench::run_shape_benchmark(settings);
  report["provenance"] = provenance("bench shapes", seconds_since(wall_start), cpu_seconds() - cpu_start);
  if (!output.empty()) save_json(output, report);
  if (!plots.empty()) {
    const std::filesystem::path script = find_python_script("plot_shapes.py", "HARDPACK_PLOT_SHAPES");
    std::filesystem::create_directories(plots);
    if (run_python_script(script, report, {plots}) != 0)
      throw std::runtime_error("the plotting script failed: " + python_interpreter() + " " + script.string());
  }
  return 0;
}

int bench_accuracy(const Arguments& args) {
  bench::AccuracySettings settings;
  std::string output, plots;
  settings.threads = std::clamp(std::thread::hardware_concurrency(), 1u, 2u);
  CommandLine line("bench accuracy");
  line.describe("Sweeps of the LS stop pressure and growth rate, MC iterations, event queue, Voronoi kernel and contact "
                "tolerance; Markdown tables on stdout as they finish. Exits 1 when the two event queues give different "
                "packings.");
  line.option({.name = "--quick", .help = "two seeds instead of three, and the sweeps' quick sizes", .set = set_to(settings.quick, true)});
  line.option({.name = "--output", .alias = "-o", .value = "FILE", .help = "the JSON report", .set = store(output)});
  line.option({.name = "--plots", .value = "DIR", .help = "PNG plots (needs python3-matplotlib)", .set = store(plots)});
  line.option({.name = "--threads", .value = "T", .help = "worker threads",
               .default_shown = "the cores, at most 2 (here " + std::to_string(settings.threads) + ")",
               .set = [&](const std::string& v) { settings.threads = static_cast<unsigned>(integer_value(v, 1, 256)); }});
  line.parse(args);
  settings.seeds.resize(settings.quick ? 2 : 3);
  std::iota(settings.seeds.begin(), settings.seeds.end(), 1);

  const OutputClaim claim({}, {output}, {plots});
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  bench::AccuracyReport result = bench::run_accuracy_benchmark(settings);
  const double wall = seconds_since(wall_start), cpu = cpu_seconds() - cpu_start;
  std::printf("total: %.1f s wall, %.1f s CPU\n", wall, cpu);
  result.report["provenance"] = provenance("bench accuracy", wall, cpu);
  if (!output.empty()) save_json(output, result.report);
  if (!plots.empty()) {
    const std::filesystem::path script = find_python_script("plot_accuracy.py", "HARDPACK_PLOT_ACCURACY");
    std::filesystem::create_directories(plots);
    if (run_python_script(script, result.report, {plots}) != 0)
      throw std::runtime_error("the plotting script failed: " + python_interpreter() + " " + script.string());
  }
  if (!result.event_queues_identical) {
    std::fprintf(stderr, "hardpack bench accuracy: the calendar and Boost.Heap queues gave different packings\n");
    return 1;
  }
  return 0;
}

}  // namespace hardpack::cli
