#pragma once
// Runs of the accuracy benchmark: the scenes it sweeps, each LS or MC run measured with the CPU time of
// the thread that ran it (independent runs go side by side, core/parallel_jobs.hpp).
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "analysis/contact_network.hpp"
#include "core/packing.hpp"
#include "scene/scene.hpp"

namespace hardpack::bench {

struct RunTime {
  double cpu_seconds = 0;
  double wall_seconds = 0;
};

RunTime time_of(const std::function<void()>& work);

// 3D monodisperse LS scene of n particles.
Scene ls_scene(std::size_t n, std::uint64_t seed, double growth_rate, JammingFinish finish, double stop_pressure);

// One LS run and what the sweeps read off its packing. The contact network is taken at the tolerance
// generate uses for the run (LsResult::contact_tolerance).
struct LsRun {
  Packing packing;
  RunTime time;
  std::uint64_t collisions = 0;
  double packing_fraction = 0;
  double reduced_pressure = 0;
  // Free-volume estimate phi_J = phi p / (p - d), from p = d phi_J / (phi_J - phi) near jamming.
  double jamming_fraction_estimate = 0;
  ContactNetwork network;
  double largest_backbone_gap = 0;  // largest relative gap of a contact between backbone particles (NaN: no backbone)
  double smallest_gap = 0;          // smallest_pair_gap of the packing
};

LsRun measure_ls(const Scene& scene);

// Smallest relative gap of a pair, among the pairs closer than 1.05 contact distances (NaN if none
// is): negative means an overlap.
double smallest_pair_gap(const Packing& packing);

// LS runs by scene (its JSON): sweeps that share a setting share its runs, and time it once.
class LsRunCache {
 public:
  // The runs of these scenes in order; those not yet made are made on `threads` threads, the highest
  // `cost` first, so that the threads finish together.
  std::vector<LsRun> runs(const std::vector<Scene>& scenes, const std::vector<double>& cost, unsigned threads);

 private:
  std::map<std::string, LsRun> runs_;
};

}  // namespace hardpack::bench
