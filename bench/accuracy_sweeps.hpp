#pragma once
// The sweeps of `hardpack bench accuracy`: what each setting that trades accuracy for time costs and
// buys, on 3D monodisperse packings, as mean and standard error over seeds.
#include <cstdint>
#include <string>
#include <vector>

#include "accuracy_runs.hpp"
#include "accuracy_table.hpp"
#include "core/packing.hpp"

namespace hardpack::bench {

struct AccuracySettings {
  bool quick = false;
  std::vector<std::uint64_t> seeds;
  unsigned threads = 2;  // independent runs side by side; each is charged its own thread's CPU time
};

// The LS sweeps take their runs from a cache they share: a setting in several sweeps (the fast LS
// setting is the stop-pressure sweep's 1e12 row, the MC reference and the calendar queue) runs once.

// The packings of one LS setting, one per seed.
struct SeededPackings {
  std::string label;
  std::vector<Packing> packings;
};

// LS stop pressure p_max in {1e3, 1e6, 1e9, 1e12} at gamma = 0.03 without finish, N = 1000 (and 1e4 in
// full mode), and with the default finish at 1e12 (N = 1000; 250 in --quick). `packings` holds the
// first five settings (the four N = 1000 ones in order of p_max, then the finish), for the
// contact-tolerance and Voronoi sweeps.
struct StopPressureSweep {
  SweepTable table;
  std::vector<SeededPackings> packings;
};
StopPressureSweep sweep_stop_pressure(const AccuracySettings& settings, LsRunCache& cache);

// LS growth rate at p_max = 1e12 without finish: rattlers, backbone coordination and bond order.
SweepTable sweep_growth_rate(const AccuracySettings& settings, LsRunCache& cache);

// MC growth iterations N_I, against the fast LS packing of the same scene and seed.
SweepTable sweep_mc_iterations(const AccuracySettings& settings, LsRunCache& cache);

// Calendar against Boost.Heap event queue: time, and whether the packings are bit for bit the same.
struct EventQueueSweep {
  SweepTable table;
  bool bit_identical = false;
};
EventQueueSweep sweep_event_queue(const AccuracySettings& settings, LsRunCache& cache);

// Radical Voronoi with CGAL Epick against Epeck on the same packings: time and the largest relative
// difference of a cell volume.
SweepTable sweep_voronoi_kernel(const SeededPackings& packings, unsigned threads);

// Backbone coordination and rattler fraction of each setting's packings at gap tolerances
// 1e-12 ... 1e-2: two tables, one row per setting, one column per tolerance.
std::vector<SweepTable> sweep_contact_tolerance(const std::vector<SeededPackings>& settings);

}  // namespace hardpack::bench
