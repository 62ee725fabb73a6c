#pragma once
// The shape benchmark (hardpack bench shapes): packing fraction phi and mean contact number <z>
// against the aspect ratio alpha = length / width, from 1 to 3, for MC growth packings
// (mc/growth_engine.hpp) of 2D bidisperse 1:1.4 ellipses (alpha = aspect), 3D spherocylinders
// (alpha = (L + D) / D = aspect) and 3D dimers (alpha = 1 + aspect, the centre distance over the
// diameter; alpha = 1 is aspect 1e-6), a few seeds per point. One Markdown row per point on stdout as
// it is measured: phi and <z> (contacts along the true surfaces within the MC contact tolerance 1e-4,
// and within 1e-2, rattlers included) as mean +- standard error over the seeds, 2 d_f beside <z>, and
// the CPU seconds of the point (its MC runs; the contact analysis is not counted).
#include <nlohmann/json.hpp>

namespace hardpack::bench {

struct ShapeBenchmarkSettings {
  bool quick = false;  // N = 100, alpha 1, 1.5, 2, 3, two seeds, 5000 iterations; else N = 500, seven alphas, three seeds, 3e4
};

// The rows as a report: {"series": [{"shape", "dimension", "count", "iterations", "points": [{"alpha",
// "aspect", "phi": {mean, standard_error}, "z": {...}, "z_loose": {...}, "isostatic_z", "cpu_seconds"}, ...]}, ...]},
// what tools/plot_shapes.py draws.
nlohmann::json run_shape_benchmark(const ShapeBenchmarkSettings& settings);

}  // namespace hardpack::bench
