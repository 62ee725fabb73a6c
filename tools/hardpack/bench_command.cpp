// hardpack bench engine: the event engine's speed table (a benchmark, not a test). Every figure is
// measured in this run, baselines included, so ratios hold on a machine whose speed drifts.
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <sys/resource.h>
#include <vector>

#include "analysis/packing_metrics.hpp"
#include "commands.hpp"
#include "edmd/calendar_queue.hpp"
#include "edmd/event_driven_md.hpp"
#include "edmd/heap_queue.hpp"
#include "ls/ls_protocol.hpp"
#include "number_format.hpp"
#include "provenance.hpp"
#include "scene/scene.hpp"

namespace hardpack::cli {

namespace {

using Vector = Vec<3>;

// An equilibrated-from-compression 3D fluid at packing fraction phi: LS growth to phi, no finish.
struct Fluid {
  Vector box;
  std::vector<double> radii;  // relative radii (scale 1 = phi)
  std::vector<Vector> x, v;
  double scale = 1;
};

Fluid make_fluid(std::size_t n, double phi, std::uint64_t seed) {
  Scene scene;
  scene.dimension = 3;
  scene.count = n;
  scene.seed = seed;
  scene.ls.initial_packing_fraction = 0.4;
  scene.ls.growth_rate = 0.05;
  scene.ls.finish = JammingFinish::none;
  scene.ls.stop.packing_fraction = phi;
  const LsResult result = run_ls(scene);
  Fluid f;
  for (int k = 0; k < 3; ++k) f.box[k] = result.packing.box[k];
  f.radii = result.packing.radii;
  f.x.resize(n);
  f.v.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      f.x[i][k] = result.checkpoint.positions[i * 3 + k];
      f.v[i][k] = result.checkpoint.velocities[i * 3 + k];
    }
  return f;
}

struct Timing {
  double collisions_per_second = 0;
  double bytes_per_particle = 0;
  double reduced_pressure = 0;
};

template <class Growth, class Queue>
Timing time_nve(const Fluid& f, double collisions_per_particle, const Growth& growth, double shell) {
  EventDrivenMD<3, Growth, Queue> md(f.box, f.radii, shell);
  md.restart(f.x, f.v, growth);
  md.run(f.x.size());  // warm-up: one collision per particle
  md.reset_measurements();
  const std::uint64_t before = md.collisions();
  const double start = cpu_seconds();
  md.run(static_cast<std::uint64_t>(collisions_per_particle * static_cast<double>(f.x.size())));
  const double seconds = cpu_seconds() - start;
  Timing t;
  t.collisions_per_second = static_cast<double>(md.collisions() - before) / seconds;
  t.bytes_per_particle = static_cast<double>(md.bytes()) / static_cast<double>(f.x.size());
  t.reduced_pressure = 1.0 + md.virial_sum() / (2.0 * md.kinetic_energy_integral());
  return t;
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

void print_row(const std::string& name, const std::string& value, const std::string& note = "") {
  std::printf("| %-58s | %18s | %-34s |\n", name.c_str(), value.c_str(), note.c_str());
  std::fflush(stdout);  // rows appear as they are measured
}

}  // namespace

int bench(const Arguments& args) {
  if (!args.empty() && args[0] == "accuracy") return bench_accuracy(args);
  if (!args.empty() && args[0] == "enumeration") return bench_enumeration(args);
  if (!args.empty() && args[0] == "certify") return bench_certify(args);
  if (args.empty() || args[0] != "engine")
    throw ValidationError("bench: expected 'bench engine|enumeration|accuracy|certify [options]'");
  bool quick = false, large = false;
  for (std::size_t k = 1; k < args.size(); ++k) {
    if (args[k] == "--quick") quick = true;
    else if (args[k] == "--large") large = true;
    else throw ValidationError("bench engine: unknown option " + args[k]);
  }
  const double shell = EngineOptions{}.shell;
  const double per_particle = quick ? 10 : 50;
  std::printf("hardpack %s (%s) bench engine%s: 3D hard spheres, one thread, CPU time\n\n", HARDPACK_VERSION,
              HARDPACK_GIT, quick ? " --quick" : "");
  print_row("measurement", "value", "note");
  std::printf("|%s|%s|%s|\n", std::string(60, '-').c_str(), std::string(20, '-').c_str(), std::string(36, '-').c_str());

  const std::vector<std::size_t> sizes = quick ? std::vector<std::size_t>{1000, 10000} : std::vector<std::size_t>{1000, 10000, 100000};
  double rate_small = 0, rate_large = 0;
  for (std::size_t n : sizes) {
    const Fluid f = make_fluid(n, 0.5, 7);
    const Timing calendar = time_nve<FixedSize, CalendarQueue>(f, per_particle, FixedSize{1.0}, shell);
    print_row("NVE phi=0.5 N=" + std::to_string(n) + ", calendar queue: collisions/s",
              format_number("%.3g", calendar.collisions_per_second),
              "p = " + format_number("%.3f", calendar.reduced_pressure) + " (Carnahan-Starling 13.000)");
    if (n == sizes.front()) rate_small = calendar.collisions_per_second;
    if (n == sizes.back()) {
      rate_large = calendar.collisions_per_second;
      const Timing heap = time_nve<FixedSize, HeapQueue>(f, per_particle, FixedSize{1.0}, shell);
      print_row("NVE phi=0.5 N=" + std::to_string(n) + ", Boost.Heap queue: collisions/s",
                format_number("%.3g", heap.collisions_per_second), "");
      print_row("  calendar / heap at N=" + std::to_string(n), format_number("%.3f", calendar.collisions_per_second / heap.collisions_per_second),
                "target >= 1.3 at N=1e5");
      const Timing growth_off = time_nve<LinearGrowth, CalendarQueue>(f, per_particle, LinearGrowth{1.0, 0.0}, shell);
      print_row("  growth compiled in, rate 0: collisions/s", format_number("%.3g", growth_off.collisions_per_second), "");
      print_row("  growth compiled out / compiled in at rate 0",
                format_number("%.3f", calendar.collisions_per_second / growth_off.collisions_per_second),
                "scenes without growth run the former");
      print_row("  engine memory per particle (bytes)", format_number("%.0f", calendar.bytes_per_particle), "target <= 200");
    }
  }
  print_row("collisions/s at N=" + std::to_string(sizes.back()) + " / at N=" + std::to_string(sizes.front()),
            format_number("%.3f", rate_large / rate_small), "O(1) per event: target >= 0.75");

  // Jamming: the fast setting without finish, and both finishes, at the sizes that fit.
  // gamma = 0.03 without finish is the reference codes' fast setting (phi_J ~ 0.637, hypostatic
  // backbones); gamma = 0.01 with the linear-programming finish is the default scene (exactly jammed),
  // with the slow-compression finish the default above N = 2000 (nearly isostatic).
  struct JamCase {
    std::size_t n;
    double growth_rate;
    JammingFinish finish;
  };
  std::vector<JamCase> jams = {{1000, 0.03, JammingFinish::none},
                               {1000, 0.01, JammingFinish::linear_programming},
                               {1000, 0.01, JammingFinish::slow_compression}};
  if (!quick) jams.push_back({10000, 0.03, JammingFinish::none});
  if (large) jams.push_back({1000000, 0.03, JammingFinish::none});
  for (const JamCase& jam : jams) {
    Scene scene;
    scene.dimension = 3;
    scene.count = jam.n;
    scene.seed = 3;
    scene.ls.growth_rate = jam.growth_rate;
    scene.ls.finish = jam.finish;
    const double start = cpu_seconds();
    const LsResult result = run_ls(scene);
    const double seconds = cpu_seconds() - start;
    const PackingReport report = report_packing(result.packing, result.contact_tolerance);
    const std::string label = "jam N=" + std::to_string(jam.n) + " gamma=" + format_number("%g", jam.growth_rate) +
                              " to p=1e12, finish " + result.finish + ": CPU s";
    print_row(label, format_number("%.2f", seconds),
              "phi " + format_number("%.4f", result.packing_fraction) + " Z' " +
                  format_number("%.3f", report.network.backbone_coordination) + " " +
                  format_number("%.3g", static_cast<double>(result.collisions) / seconds) + " coll/s");
  }
  print_row("peak resident memory of this process (MB)", format_number("%.0f", peak_rss_mb()), "");
  return 0;
}

}  // namespace hardpack::cli
