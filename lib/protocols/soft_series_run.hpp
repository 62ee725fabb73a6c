#pragma once
// The series of a soft scene (Scene::SoftProtocol::series, docs/soft.md), after its jamming onset:
//   dphi grid:  phi = phi_J + dphi for dphi on logarithmic_grid(first, last, per_decade), from the
//               onset's packing (soft/compression_series.hpp: compress_above_jamming);
//   schedule:   nu on linear_schedule(first, turn, last, step), from the onset's random centres
//               (soft_start_packing), dphi = nu - phi_J.
// Each step is minimised from the last with the scene's force tolerance and iteration limit. The fits
// (soft/series_fits.hpp) take the jammed steps (energy per particle above the scene's threshold) of
// the grid, or of the schedule's decompression branch from the turn on (the whole schedule when it
// does not come back down): Göncü et al. fit the decompression branch; nu_c starts at phi_J.
#include <cstddef>
#include <functional>
#include <vector>

#include "core/packing.hpp"
#include "protocols/soft_run.hpp"
#include "scene/scene.hpp"
#include "soft/compression_series.hpp"
#include "soft/series_fits.hpp"

namespace hardpack {

// The series' steps, as lib/soft builds them: dphi values for a grid, packing fractions for a schedule.
std::vector<double> soft_series_values(const SoftSeries& series);

// Throws ValidationError naming protocol.series.packings_at[i] for an index past the last step.
void check_soft_series(const SoftSeries& series);

struct SoftSeriesRun {
  std::vector<soft::CompressionStep> steps;
  std::vector<Packing> packings;  // at series.packings_at, in that order (initial mean diameters)
  soft::SeriesFits fits;
  std::size_t turn_step = 0;      // index of the schedule's turn (the last step of a grid)
};

// on_step sees each finished step with its index. Throws ValidationError (check_soft_series), as
// minimise_along does, Interrupted.
SoftSeriesRun run_soft_series(const Scene& scene, const SoftResult& onset, std::uint64_t trial_index = 0,
                              const std::function<void(const soft::CompressionStep&, std::size_t index)>& on_step = {});

}  // namespace hardpack
