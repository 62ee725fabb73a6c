#include "protocols/soft_run.hpp"

#include <cmath>

#include <boost/random/uniform_real_distribution.hpp>

#include "core/random.hpp"
#include "scene/initial_conditions.hpp"

namespace hardpack {

SoftResult run_soft(const Scene& scene, std::uint64_t trial_index,
                    const std::function<void(const soft::OnsetStep&)>& on_step) {
  check_box_holds_growth(scene);
  Packing start;
  start.dimension = scene.dimension;
  start.radii = make_relative_radii(scene);
  start.box = box_lengths(scene, start.radii, box_packing_fraction(scene));
  RandomEngine random = make_engine(scene.seed, RandomStream::positions, trial_index);
  start.positions.resize(start.radii.size() * scene.dimension);
  for (std::size_t k = 0; k < start.positions.size(); ++k)
    start.positions[k] = boost::random::uniform_real_distribution<double>(0.0, start.box[k % scene.dimension])(random);

  soft::JammingOnsetOptions options;
  options.energy_threshold = scene.soft.energy_threshold;
  options.initial_step = scene.soft.initial_step;
  options.minimisation.force_tolerance = scene.soft.force_tolerance;
  options.minimisation.max_iterations = scene.soft.max_iterations;
  const soft::JammingOnset onset =
      soft::find_jamming_onset(start, {scene.soft.epsilon, scene.soft.alpha}, options, on_step);

  SoftResult result;
  result.packing = onset.packing;
  result.unjammed_packing_fraction = onset.unjammed_packing_fraction;
  result.jammed_packing_fraction = onset.jammed_packing_fraction;
  result.energy_per_particle = onset.energy_per_particle;
  result.within_energy_window = onset.within_energy_window;
  result.pressure = onset.pressure * std::pow(onset.packing.mean_diameter(), scene.dimension);
  result.minimisations = onset.steps.size();
  result.iterations = onset.iterations;
  result.seconds = onset.seconds;
  return result;
}

}  // namespace hardpack
