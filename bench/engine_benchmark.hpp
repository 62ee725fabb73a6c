#pragma once
#include <cstddef>

// The event engine's speed table on stdout (3D hard spheres, one thread, CPU time): NVE collisions/s
// against N, both event queues, the growth policy compiled in and out, memory per particle, the
// machine's cache and memory latency, and jamming times. Every figure is measured in this run.
namespace hardpack::bench {

// quick: N = 1e3 and 1e4, one round; otherwise up to 1e5 in 3 alternating rounds. large: also jam
// N = 1e6 (about 2 CPU hours).
void print_engine_benchmark(bool quick, bool large);

// The table's periodic NVE row at one size: a phi = 0.5 fluid of n spheres (LS growth, seed 7), the
// calendar queue, no effects, 50 collisions per particle (10 when quick) and at least 1e6 (2e5):
// collisions per CPU second. Other benchmarks print it as their same-run baseline.
double periodic_nve_collisions_per_second(std::size_t n, bool quick);

}  // namespace hardpack::bench
