// hardpack bench accuracy: what each accuracy setting costs in time. Runs the sweeps, prints their
// Markdown tables as they finish, writes the JSON report (-o) and the plots (--plots, through
// tools/plot_accuracy.py). Exits 1 when the two event queues give different packings.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "accuracy_sweeps.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "io/output_claim.hpp"
#include "io/packing_json.hpp"
#include "provenance.hpp"
#include "python_scripts.hpp"
#include "scene/scene.hpp"

namespace hardpack::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct AccuracyCommand {
  AccuracySettings settings;
  std::string output, plots;
};

AccuracyCommand parse(const Arguments& args) {
  AccuracyCommand o;
  o.settings.threads = std::clamp(std::thread::hardware_concurrency(), 1u, 2u);
  CommandLine line("bench accuracy");
  line.describe("Sweeps of the LS stop pressure and growth rate, MC iterations, event queue, Voronoi kernel and contact "
                "tolerance; Markdown tables on stdout as they finish. Exits 1 when the two event queues give different "
                "packings.");
  line.option({.name = "--quick", .help = "two seeds instead of three, and the sweeps' quick sizes", .set = set_to(o.settings.quick, true)});
  line.option({.name = "--output", .alias = "-o", .value = "FILE", .help = "the JSON report", .set = store(o.output)});
  line.option({.name = "--plots", .value = "DIR", .help = "PNG plots (needs python3-matplotlib)", .set = store(o.plots)});
  line.option({.name = "--threads", .value = "T", .help = "worker threads",
               .default_shown = "the cores, at most 2 (here " + std::to_string(o.settings.threads) + ")",
               .set = [&](const std::string& v) { o.settings.threads = static_cast<unsigned>(integer_value(v, 1, 256)); }});
  line.parse(args);
  o.settings.seeds.resize(o.settings.quick ? 2 : 3);
  std::iota(o.settings.seeds.begin(), o.settings.seeds.end(), 1);
  return o;
}

void draw_plots(const json& report, const std::string& directory) {
  const fs::path script = find_python_script("plot_accuracy.py", "HARDPACK_PLOT_ACCURACY");
  fs::create_directories(directory);
  if (run_python_script(script, report, {directory}) != 0)
    throw std::runtime_error("the plotting script failed: " + python_interpreter() + " " + script.string());
}

}  // namespace

int bench_accuracy(const Arguments& args) {
  const AccuracyCommand command = parse(args);
  const OutputClaim claim({}, {command.output}, {command.plots});
  const AccuracySettings& settings = command.settings;
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  std::printf("## hardpack %s (%s) bench accuracy%s: 3D monodisperse, %zu seeds, %u threads\n\n", HARDPACK_VERSION,
              HARDPACK_GIT, settings.quick ? " --quick" : "", settings.seeds.size(), settings.threads);
  std::fflush(stdout);

  json sweeps = json::object();
  auto publish = [&](const SweepTable& table) {
    sweeps[table.name] = table_to_json(table);
    std::fputs(markdown(table).c_str(), stdout);
    std::fflush(stdout);  // tables appear as they are measured
  };
  LsRunCache cache;
  const StopPressureSweep stop_pressure = sweep_stop_pressure(settings, cache);
  publish(stop_pressure.table);
  for (const SweepTable& t : sweep_contact_tolerance(stop_pressure.packings)) publish(t);
  // The Voronoi kernels on the most jammed packings without finish (p_max = 1e12).
  publish(sweep_voronoi_kernel(stop_pressure.packings[3], settings.threads));
  publish(sweep_growth_rate(settings, cache));
  publish(sweep_mc_iterations(settings, cache));
  const EventQueueSweep queues = sweep_event_queue(settings, cache);
  publish(queues.table);

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  std::printf("total: %.1f s wall, %.1f s CPU\n", wall, cpu_seconds() - cpu_start);
  const json report = {{"format", "hardpack-bench-accuracy"},
                       {"version", 1},
                       {"quick", settings.quick},
                       {"seeds", settings.seeds},
                       {"threads", settings.threads},
                       {"sweeps", sweeps},
                       {"checks", {{"event_queue_bit_identical", queues.bit_identical}}},
                       {"provenance", provenance("bench accuracy", wall, cpu_seconds() - cpu_start)}};
  if (!command.output.empty()) save_json(command.output, report);
  if (!command.plots.empty()) draw_plots(report, command.plots);
  if (!queues.bit_identical) {
    std::fprintf(stderr, "hardpack bench accuracy: the calendar and Boost.Heap queues gave different packings\n");
    return 1;
  }
  return 0;
}

}  // namespace hardpack::cli
