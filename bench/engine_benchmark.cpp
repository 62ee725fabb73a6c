// The engine benchmark (hardpack bench engine): the event engine's speed table (a benchmark, not a test). Every figure is
// measured in this run, baselines included, so ratios hold on a machine whose speed drifts.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <numeric>
#include <random>
#include <string>
#include <sys/resource.h>
#include <vector>

#include "core/build_revision.hpp"
#include "engine_benchmark.hpp"

#include "analysis/packing_metrics.hpp"
#include "core/cpu_time.hpp"
#include "core/number_format.hpp"
#include "edmd/calendar_queue.hpp"
#include "edmd/event_driven_md.hpp"
#include "edmd/heap_queue.hpp"
#include "protocols/make_packing.hpp"
#include "scene/scene.hpp"

namespace hardpack::bench {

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
  const LsResult result = std::get<LsResult>(make_packing(scene).result);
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

// NVE at the fluid's packing fraction for collisions_per_particle per particle, at least min_collisions
// (small systems then run long enough to time), with the engine's further effects `effects...`.
template <class Growth, class Queue, class... Effects>
Timing time_nve(const Fluid& f, double collisions_per_particle, double min_collisions, const Growth& growth, double shell,
                Effects... effects) {
  EventDrivenMD<3, Growth, Queue, Effects...> md(f.box, f.radii, shell, effects...);
  md.restart(f.x, f.v, growth);
  md.run(f.x.size());  // warm-up: one collision per particle
  md.reset_measurements();
  const std::uint64_t before = md.collisions();
  const double start = cpu_seconds();
  md.run(static_cast<std::uint64_t>(std::max(min_collisions, collisions_per_particle * static_cast<double>(f.x.size()))));
  const double seconds = cpu_seconds() - start;
  Timing t;
  t.collisions_per_second = static_cast<double>(md.collisions() - before) / seconds;
  t.bytes_per_particle = static_cast<double>(md.bytes()) / static_cast<double>(f.x.size());
  t.reduced_pressure = md.reduced_pressure();
  return t;
}

// Median and range of repeated measurements (an odd count: 1 or 3 rounds).
struct Spread {
  double median = 0, low = 0, high = 0;
  std::size_t count = 0;
};
Spread spread_of(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return {values[values.size() / 2], values.front(), values.back(), values.size()};
}
std::string range_note(const Spread& s, const char* format) {
  if (s.count < 2) return "one run";
  return "median of " + std::to_string(s.count) + " alternating runs, " + format_number(format, s.low) + "-" +
         format_number(format, s.high);
}

volatile std::uint64_t end_of_chain = 0;

// Nanoseconds per load when every load depends on the previous one and lands on a random cache line
// of a `bytes` working set: the machine's cache or memory latency at that size. At N = 1e5 the
// engine's 19 MB exceed this machine's last-level cache, and its speed follows the memory's.
double random_load_latency_ns(std::size_t bytes) {
  constexpr std::size_t words_per_line = 64 / sizeof(std::uint64_t);
  const std::size_t lines = bytes / 64;
  std::vector<std::uint64_t> order(lines);
  std::iota(order.begin(), order.end(), std::uint64_t{0});
  std::shuffle(order.begin(), order.end(), std::mt19937_64(1));  // any order will do: std is enough
  std::vector<std::uint64_t> next(lines * words_per_line);  // one cycle through every line
  for (std::size_t k = 0; k < lines; ++k) next[order[k] * words_per_line] = order[(k + 1) % lines] * words_per_line;
  constexpr std::size_t loads = 4'000'000;
  std::uint64_t at = 0;
  const double start = cpu_seconds();  // CPU time, as the engine's figures
  for (std::size_t k = 0; k < loads; ++k) {
    at = next[at];
    asm volatile("" : "+r"(at));  // keeps every load inside the timed loop
  }
  const double seconds = cpu_seconds() - start;
  end_of_chain = at;
  return seconds / loads * 1e9;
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

double collisions_per_particle(bool quick) { return quick ? 10 : 50; }
double minimum_collisions(bool quick) { return quick ? 2e5 : 1e6; }

}  // namespace

double periodic_nve_collisions_per_second(std::size_t n, bool quick) {
  return time_nve<FixedSize, CalendarQueue>(make_fluid(n, 0.5, 7), collisions_per_particle(quick), minimum_collisions(quick),
                                            FixedSize{1.0}, EngineOptions{}.shell)
      .collisions_per_second;
}

void print_engine_benchmark(bool quick, bool million) {
  const double shell = EngineOptions{}.shell;
  const double per_particle = collisions_per_particle(quick);
  std::printf("hardpack %s (%s) bench engine%s: 3D hard spheres, one thread, CPU time\n\n", HARDPACK_VERSION,
              build_git_revision(), quick ? " --quick" : "");
  print_row("measurement", "value", "note");
  std::printf("|%s|%s|%s|\n", std::string(60, '-').c_str(), std::string(20, '-').c_str(), std::string(36, '-').c_str());

  // The smallest and largest systems, both queues, the growth policy and the memory latency are measured
  // in alternating rounds, each ratio taken within its round: at N = 1e5 the engine waits on memory, whose
  // speed on a shared machine drifts by 2x over minutes.
  const std::vector<std::size_t> sizes = quick ? std::vector<std::size_t>{1000, 10000} : std::vector<std::size_t>{1000, 10000, 100000};
  const std::size_t rounds = quick ? 1 : 3;
  const double min_collisions = minimum_collisions(quick);
  std::vector<Fluid> fluids;
  for (std::size_t n : sizes) fluids.push_back(make_fluid(n, 0.5, 7));
  const Fluid& small = fluids.front();
  const Fluid& large = fluids.back();
  std::vector<double> small_rates, large_rates, heap_rates, growth_rates, size_ratios, queue_ratios, growth_ratios;
  std::vector<double> effects_rates, effects_ratios;
  std::vector<double> cache_latencies, memory_latencies;
  Timing small_timing, large_timing, heap, growth_off, effects_unused;
  // Walls, gravity and restitution compiled in, none acting: walls on no axis (the box stays periodic),
  // g = 0, e = 1. The same physics, so the ratio is the effects' cost to a scene that does not use them.
  using UnusedWalls = PlanarWalls<3, 0u>;
  const std::vector<std::function<void()>> measurements = {
      [&] { small_timing = time_nve<FixedSize, CalendarQueue>(small, per_particle, min_collisions, FixedSize{1.0}, shell); },
      [&] { large_timing = time_nve<FixedSize, CalendarQueue>(large, per_particle, min_collisions, FixedSize{1.0}, shell); },
      [&] { heap = time_nve<FixedSize, HeapQueue>(large, per_particle, min_collisions, FixedSize{1.0}, shell); },
      [&] { growth_off = time_nve<LinearGrowth, CalendarQueue>(large, per_particle, min_collisions, LinearGrowth{1.0, 0.0}, shell); },
      [&] {
        effects_unused = time_nve<FixedSize, CalendarQueue>(large, per_particle, min_collisions, FixedSize{1.0}, shell,
                                                           UnusedWalls(large.box), Gravity<3>{Vector::Zero()},
                                                           Restitution(1.0, 0.0, large.x.size()));
      },
      [&] {
        cache_latencies.push_back(random_load_latency_ns(std::size_t{2} << 20));
        memory_latencies.push_back(random_load_latency_ns(std::size_t{32} << 20));
      }};
  for (std::size_t round = 0; round < rounds; ++round) {
    // Forward, then backward: a steady drift then biases no ratio in one direction.
    if (round % 2 == 0) for (const auto& measure : measurements) measure();
    else for (auto measure = measurements.rbegin(); measure != measurements.rend(); ++measure) (*measure)();
    small_rates.push_back(small_timing.collisions_per_second);
    large_rates.push_back(large_timing.collisions_per_second);
    heap_rates.push_back(heap.collisions_per_second);
    growth_rates.push_back(growth_off.collisions_per_second);
    size_ratios.push_back(large_rates.back() / small_rates.back());
    queue_ratios.push_back(large_rates.back() / heap_rates.back());
    growth_ratios.push_back(large_rates.back() / growth_rates.back());
    effects_rates.push_back(effects_unused.collisions_per_second);
    effects_ratios.push_back(large_rates.back() / effects_rates.back());
  }
  auto print_rate = [&](std::size_t n, const std::string& queue, const std::vector<double>& rates, double pressure) {
    const Spread s = spread_of(rates);
    std::string note = range_note(s, "%.3g");
    if (pressure > 0) note = "p = " + format_number("%.3f", pressure) + " (Carnahan-Starling 13.000); " + note;
    print_row("NVE phi=0.5 N=" + std::to_string(n) + ", " + queue + ": collisions/s", format_number("%.3g", s.median), note);
  };
  print_rate(small.x.size(), "calendar queue", small_rates, small_timing.reduced_pressure);
  for (std::size_t k = 1; k + 1 < fluids.size(); ++k) {
    const Timing middle = time_nve<FixedSize, CalendarQueue>(fluids[k], per_particle, min_collisions, FixedSize{1.0}, shell);
    print_rate(fluids[k].x.size(), "calendar queue", {middle.collisions_per_second}, middle.reduced_pressure);
  }
  const std::string at_large = "N=" + std::to_string(large.x.size());
  print_rate(large.x.size(), "calendar queue", large_rates, large_timing.reduced_pressure);
  print_rate(large.x.size(), "Boost.Heap queue", heap_rates, 0);
  const Spread queue = spread_of(queue_ratios);
  print_row("  calendar / heap at " + at_large, format_number("%.3f", queue.median),
            range_note(queue, "%.2f") + "; target >= 1.3 at N=1e5");
  print_rate(large.x.size(), "growth compiled in, rate 0", growth_rates, 0);
  const Spread growth = spread_of(growth_ratios);
  print_row("  growth compiled out / compiled in at rate 0", format_number("%.3f", growth.median),
            range_note(growth, "%.2f") + "; scenes without growth run the former");
  print_rate(large.x.size(), "walls, g, e compiled in, unused", effects_rates, effects_unused.reduced_pressure);
  const Spread effects = spread_of(effects_ratios);
  print_row("  effects compiled out / compiled in and unused", format_number("%.3f", effects.median),
            range_note(effects, "%.2f") + "; periodic scenes run the former");
  print_row("  engine memory per particle (bytes)", format_number("%.0f", large_timing.bytes_per_particle), "target <= 200");
  const Spread cache = spread_of(cache_latencies), memory = spread_of(memory_latencies);
  print_row("  random-load latency, 2 MB working set (ns)", format_number("%.0f", cache.median),
            range_note(cache, "%.0f") + "; the N=1e3-1e4 regime (cache)");
  print_row("  random-load latency, 32 MB working set (ns)", format_number("%.0f", memory.median),
            range_note(memory, "%.0f") + "; the N=1e5 regime (memory)");
  const Spread size = spread_of(size_ratios);
  print_row("collisions/s at " + at_large + " / at N=" + std::to_string(small.x.size()), format_number("%.3f", size.median),
            range_note(size, "%.2f") + "; O(1) per event: target >= 0.75");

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
  if (million) jams.push_back({1000000, 0.03, JammingFinish::none});
  for (const JamCase& jam : jams) {
    Scene scene;
    scene.dimension = 3;
    scene.count = jam.n;
    scene.seed = 3;
    scene.ls.growth_rate = jam.growth_rate;
    scene.ls.finish = jam.finish;
    const double start = cpu_seconds();
    const LsResult result = std::get<LsResult>(make_packing(scene).result);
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
}

}  // namespace hardpack::bench
