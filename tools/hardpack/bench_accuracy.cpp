// hardpack bench accuracy: what each accuracy setting costs in time. Runs the sweeps, prints their
// Markdown tables as they finish, writes the JSON report (-o) and the plots (--plots, through
// tools/plot_accuracy.py). Exits 1 when the two event queues give different packings.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "accuracy_sweeps.hpp"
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
  for (std::size_t k = 1; k < args.size(); ++k) {
    const std::string& a = args[k];
    if (a == "--quick") o.settings.quick = true;
    else if (a == "-o" || a == "--output") o.output = option_value(args, k, "-o");
    else if (a == "--plots") o.plots = option_value(args, k, "--plots");
    else if (a == "--threads") {
      const std::string text = option_value(args, k, "--threads");
      char* end = nullptr;
      const long threads = std::strtol(text.c_str(), &end, 10);
      if (end == text.c_str() || *end != '\0' || threads < 1 || threads > 256)
        throw ValidationError("--threads: must be an integer in [1, 256], got '" + text + "'");
      o.settings.threads = static_cast<unsigned>(threads);
    } else throw ValidationError("bench accuracy: unknown option " + a);
  }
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
