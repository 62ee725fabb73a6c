// Benchmark (not a test: no wall-time assertions): radical Voronoi of a random 3D packing, hardpack
// (CGAL regular triangulation) against Voro++, computing the same cells (volumes, neighbours and face
// areas). Usage: bench_voronoi [N] [radius_ratio] [repeats]; prints the best time of each.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "test_voronoi_support.hpp"
#include "test_voronoi_voropp.hpp"
#include "voronoi/radical_voronoi.hpp"

namespace {

struct Timing {
  double wall = INFINITY, cpu = INFINITY;  // best over the repeats
};

template <class F>
void time_once(Timing& best, F&& run) {
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  run();
  best.cpu = std::min(best.cpu, double(std::clock() - cpu_start) / CLOCKS_PER_SEC);
  best.wall = std::min(best.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 100000;
  const double radius_ratio = argc > 2 ? std::atof(argv[2]) : 1.0;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 5;
  const hardpack::Packing packing = voronoi_test::random_sequential_addition(3, n, 0.33, radius_ratio, 1);

  // Interleaved, so that both see the same machine load.
  hardpack::RadicalVoronoi voronoi;
  voronoi_test::VoroppCells reference;
  Timing ours, theirs;
  for (int k = 0; k < repeats; ++k) {
    time_once(ours, [&] { voronoi.compute(packing); });
    time_once(theirs, [&] { reference = voronoi_test::voropp_cells(packing); });
  }

  const auto& result = voronoi.result();
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i)
    worst = std::max(worst, std::abs(result.volume[i] - reference.volume[i]) / reference.volume[i]);
  std::printf("N = %zu, radius ratio %.2f, phi %.4f\n", n, radius_ratio, packing.packing_fraction());
  std::printf("best of %d, wall / cpu seconds\n", repeats);
  std::printf("hardpack radical Voronoi (CGAL, inexact kernel): %.3f / %.3f\n", ours.wall, ours.cpu);
  std::printf("Voro++ container_poly:                          %.3f / %.3f\n", theirs.wall, theirs.cpu);
  std::printf("time ratio hardpack / Voro++: wall %.3f, cpu %.3f\n", ours.wall / theirs.wall, ours.cpu / theirs.cpu);
  std::printf("largest relative cell-volume difference: %.2e\n", worst);
  std::printf("sum of volumes / box volume - 1: %.2e\n", result.total_volume / packing.box_volume() - 1);
  return 0;
}
