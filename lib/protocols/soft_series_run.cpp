#include "protocols/soft_series_run.hpp"

#include <algorithm>

#include "core/validation_error.hpp"

namespace hardpack {

std::vector<double> soft_series_values(const SoftSeries& series) {
  if (series.kind == SoftSeries::Kind::excess_packing_fractions)
    return soft::logarithmic_grid(series.first, series.last, static_cast<int>(series.per_decade));
  return soft::linear_schedule(series.first, series.turn, series.last, series.step);
}

void check_soft_series(const SoftSeries& series) {
  const std::size_t count = soft_series_values(series).size();
  for (std::size_t i = 0; i < series.packings_at.size(); ++i)
    if (series.packings_at[i] >= count)
      throw ValidationError("protocol.series.packings_at[" + std::to_string(i) + "]: must be a step index below " +
                            std::to_string(count) + " (the series has " + std::to_string(count) + " steps), got " +
                            std::to_string(series.packings_at[i]));
}

SoftSeriesRun run_soft_series(const Scene& scene, const SoftResult& onset, std::uint64_t trial_index,
                              const std::function<void(const soft::CompressionStep&, std::size_t index)>& on_step) {
  const SoftSeries& series = scene.soft.series.value();
  check_soft_series(series);
  const std::vector<double> values = soft_series_values(series);
  const soft::SoftPotential potential{scene.soft.epsilon, scene.soft.alpha};
  soft::SoftMinimisationOptions minimisation;
  minimisation.force_tolerance = scene.soft.force_tolerance;
  minimisation.max_iterations = scene.soft.max_iterations;

  SoftSeriesRun run;
  std::size_t index = 0;
  const auto each_step = [&](const soft::CompressionStep& step, const Packing& packing) {
    if (std::find(series.packings_at.begin(), series.packings_at.end(), index) != series.packings_at.end())
      run.packings.push_back(packing);
    if (on_step) on_step(step, index);
    ++index;
  };
  const bool grid = series.kind == SoftSeries::Kind::excess_packing_fractions;
  if (grid) {
    soft::JammingOnset start;
    start.packing = onset.packing;
    start.jammed_packing_fraction = onset.jammed_packing_fraction;
    run.steps = soft::compress_above_jamming(start, potential, values, minimisation, each_step);
  } else {
    run.steps = soft::minimise_along(soft_start_packing(scene, trial_index), potential, values, onset.jammed_packing_fraction,
                                     minimisation, each_step);
  }
  // The packings in the order packings_at names them (each_step met them in step order).
  std::vector<std::uint64_t> met = series.packings_at;
  std::sort(met.begin(), met.end());
  met.erase(std::unique(met.begin(), met.end()), met.end());
  std::vector<Packing> in_order;
  for (const std::uint64_t k : series.packings_at)
    in_order.push_back(run.packings[static_cast<std::size_t>(std::lower_bound(met.begin(), met.end(), k) - met.begin())]);
  run.packings = std::move(in_order);

  const std::size_t turn = grid ? 0 : static_cast<std::size_t>(std::max_element(values.begin(), values.end()) - values.begin());
  run.turn_step = grid ? values.size() - 1 : turn;
  const bool decompresses = !grid && turn + 1 < values.size();
  std::vector<std::size_t> fitted;
  for (std::size_t k = decompresses ? turn : 0; k < run.steps.size(); ++k)
    if (run.steps[k].energy_per_particle > scene.soft.energy_threshold) fitted.push_back(k);
  run.fits = soft::fit_series(run.steps, fitted, scene.dimension, onset.jammed_packing_fraction);
  return run;
}

}  // namespace hardpack
