#include "protocols/soft_run.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <boost/random/uniform_real_distribution.hpp>

#include "core/random.hpp"
#include "scene/initial_conditions.hpp"

namespace hardpack {

Packing soft_start_packing(const Scene& scene, std::uint64_t trial_index) {
  check_box_holds_growth(scene);
  Packing start;
  start.dimension = scene.dimension;
  start.boundary = scene.boundary;
  start.radii = make_relative_radii(scene);
  start.box = box_lengths(scene, start.radii, box_packing_fraction(scene));
  RandomEngine random = make_engine(scene.seed, RandomStream::positions, trial_index);
  const int d = scene.dimension;
  start.positions.resize(start.radii.size() * d);
  for (std::size_t i = 0; i < start.size(); ++i) {
    double* x = &start.positions[i * d];
    do
      for (int a = 0; a < d; ++a) x[a] = boost::random::uniform_real_distribution<double>(0.0, start.box[a])(random);
    while (!(start.boundary.clearance(start.box, x) > 0));
  }
  return start;
}

namespace {

soft::JammingOnsetOptions onset_options(const Scene& scene) {
  soft::JammingOnsetOptions options;
  options.energy_threshold = scene.soft.energy_threshold;
  options.initial_step = scene.soft.initial_step;
  options.minimisation.force_tolerance = scene.soft.force_tolerance;
  options.minimisation.max_iterations = scene.soft.max_iterations;
  return options;
}

// Wall pressures by wall name, scaled to epsilon / <sigma>^d of the packing.
std::map<std::string, double> named_wall_pressures(const Packing& packing,
                                                   const std::array<double, container_wall + 1>& pressures) {
  std::map<std::string, double> named;
  const double scale = std::pow(packing.mean_diameter(), packing.dimension);
  for (int a = 0; a < packing.dimension; ++a)
    if (packing.boundary.has_planar_walls(a))
      for (const int wall : {2 * a, 2 * a + 1}) named[wall_name(wall)] = pressures[wall] * scale;
  if (packing.boundary.container) named[wall_name(container_wall)] = pressures[container_wall] * scale;
  return named;
}

SoftResult settle_under_gravity(const Scene& scene, Packing packing) {
  soft::SoftMinimisationOptions options = onset_options(scene).minimisation;
  options.gravity = scene.soft.gravity;
  const soft::SoftMinimisation minimisation = soft::minimise_soft(packing, {scene.soft.epsilon, scene.soft.alpha}, options);
  if (!minimisation.converged()) {
    std::ostringstream message;
    message << "soft protocol: the minimisation under gravity did not converge (" << soft::fire_outcome_name(minimisation.outcome)
            << " after " << minimisation.iterations << " iterations, largest force " << minimisation.max_force
            << " F_0 against a tolerance of " << options.force_tolerance << ")";
    throw std::runtime_error(message.str());
  }
  SoftResult result;
  result.unjammed_packing_fraction = result.jammed_packing_fraction = packing.packing_fraction();
  result.energy_per_particle = minimisation.energy_per_particle;
  result.gravitational_energy_per_particle = minimisation.gravitational_energy_per_particle;
  result.pressure = minimisation.pressure * std::pow(packing.mean_diameter(), scene.dimension);
  result.wall_pressures = named_wall_pressures(packing, minimisation.wall_pressures);
  result.settled_under_gravity = true;
  result.minimisations = 1;
  result.iterations = minimisation.iterations;
  result.seconds = minimisation.seconds;
  result.packing = std::move(packing);
  return result;
}

}  // namespace

SoftResult run_soft(const Scene& scene, std::uint64_t trial_index,
                    const std::function<void(const soft::OnsetStep&)>& on_step) {
  const Packing start = soft_start_packing(scene, trial_index);
  if (scene.soft.gravity > 0) return settle_under_gravity(scene, start);

  const soft::JammingOnset onset =
      soft::find_jamming_onset(start, {scene.soft.epsilon, scene.soft.alpha}, onset_options(scene), on_step);

  SoftResult result;
  result.packing = onset.packing;
  result.unjammed_packing_fraction = onset.unjammed_packing_fraction;
  result.jammed_packing_fraction = onset.jammed_packing_fraction;
  result.energy_per_particle = onset.energy_per_particle;
  result.within_energy_window = onset.within_energy_window;
  result.pressure = onset.pressure * std::pow(onset.packing.mean_diameter(), scene.dimension);
  result.wall_pressures = named_wall_pressures(onset.packing, onset.wall_pressures);
  result.minimisations = onset.steps.size();
  result.iterations = onset.iterations;
  result.seconds = onset.seconds;
  return result;
}

}  // namespace hardpack
