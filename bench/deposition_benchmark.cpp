// The deposition benchmark (hardpack bench deposition): one deposition between two runs of the periodic
// NVE baseline of the engine benchmark at the same N, all timed in this run (a benchmark, not a test).
#include "deposition_benchmark.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "core/build_revision.hpp"
#include "core/cpu_time.hpp"
#include "core/number_format.hpp"
#include "engine_benchmark.hpp"
#include "markdown_rows.hpp"
#include "protocols/deposition_run.hpp"
#include "scene/scene.hpp"

namespace hardpack::bench {

namespace {

constexpr double floor_per_particle = 0.05;  // <d>^2: the deposition test's 10 x 10 for N = 2000
constexpr double box_height = 70;            // <d>, as the test's
constexpr double restitution = 0.5;
constexpr double progress_every = 30;  // CPU seconds

Scene deposition_scene(std::size_t particles, double side) {
  nlohmann::json document = {{"dimension", 3},
                             {"seed", 1},
                             {"particles", {{"count", particles}}},
                             {"box", {{"lengths", {side, side, box_height}}, {"periodic", {true, true, false}}}},
                             {"protocol", {{"type", "deposition"}, {"restitution", restitution}}}};
  return parse_scene(document);
}

}  // namespace

void print_deposition_benchmark(std::size_t particles) {
  const double side = std::sqrt(floor_per_particle * static_cast<double>(particles));
  std::printf("hardpack %s (%s) bench deposition: 3D monodisperse spheres, e = %g, g = 1, one thread, CPU time\n\n",
              HARDPACK_VERSION, build_git_revision(), restitution);
  print_header({"N", "box (<d>)", "settled", "CPU s", "collisions", "wall contacts", "collisions/CPU s", "bulk phi",
                "periodic NVE phi=0.5 collisions/CPU s", "deposition / NVE", "NVE after / before"});
  // The NVE row before and after the deposition: their ratio says whether the machine's speed held
  // during the run (within 2 %: the deposition / NVE ratio is then this build's, not the machine's).
  const double baseline_before = periodic_nve_collisions_per_second(particles, false);
  const double started = thread_cpu_seconds();
  double next_report = started + progress_every;
  const DepositionResult d = run_deposition(deposition_scene(particles, side), [&](const DepositionProgress& p) {
    const double now = thread_cpu_seconds();
    if (now < next_report) return;
    next_report = now + progress_every;
    std::fprintf(stderr, "  t %.1f, %llu collisions, %.3g collisions/CPU s, KE/N %.3g, highest %.1f\n", p.time,
                 static_cast<unsigned long long>(p.collisions), static_cast<double>(p.collisions) / (now - started),
                 p.kinetic_energy_per_particle, p.highest);
  });
  const double rate = static_cast<double>(d.collisions) / d.seconds;
  const double baseline_after = periodic_nve_collisions_per_second(particles, false);
  const double baseline = std::sqrt(baseline_before * baseline_after);
  print_row({std::to_string(particles), format_number("%.2f", side) + " x " + format_number("%.2f", side) + " x " +
                                            format_number("%g", box_height),
             d.settled ? "yes" : "no", format_number("%.1f", d.seconds), std::to_string(d.collisions),
             std::to_string(d.wall_contacts), format_number("%.3g", rate),
             format_number("%.4f", d.bulk_packing_fraction) + " (" + std::to_string(d.bulk_particles) + ")",
             format_number("%.3g", baseline_before) + " / " + format_number("%.3g", baseline_after),
             format_number("%.3f", rate / baseline), format_number("%.3f", baseline_after / baseline_before)});
}

}  // namespace hardpack::bench
