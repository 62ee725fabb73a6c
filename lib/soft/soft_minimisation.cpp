#include "soft/soft_minimisation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/pair_search.hpp"
#include "core/cpu_time.hpp"
#include "core/geometry.hpp"
#include "soft/soft_system.hpp"

namespace hardpack::soft {
namespace {

// The particles in the order of a grid of cells about one mean diameter wide (the first axis
// fastest), so that the two particles of a listed pair lie close in memory (LAMMPS sorts its atoms
// likewise): at 3D N = 1e4 the pair loop's loads then mostly hit the first-level cache. Only the order
// of the sums changes.
std::vector<std::uint32_t> spatial_order(const Packing& packing) {
  const int d = packing.dimension;
  const double width = packing.mean_diameter();
  std::vector<std::uint64_t> key(packing.size(), 0);
  for (std::size_t i = 0; i < packing.size(); ++i) {
    double x[3] = {0, 0, 0};
    for (int a = 0; a < d; ++a) x[a] = packing.positions[i * d + a];
    packing.boundary.wrap(packing.box, x);
    std::uint64_t stride = 1;
    for (int a = 0; a < d; ++a) {
      const double cells = std::clamp(std::floor(packing.box[a] / width), 1.0, 1e5);
      const double cell = std::isfinite(x[a]) ? std::clamp(std::floor(x[a] / packing.box[a] * cells), 0.0, cells - 1) : 0.0;
      key[i] += static_cast<std::uint64_t>(cell) * stride;
      stride *= static_cast<std::uint64_t>(cells);
    }
  }
  std::vector<std::uint32_t> order(packing.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) { return key[i] < key[j]; });
  return order;
}

}  // namespace

SoftMinimisation minimise_soft(Packing& packing, const SoftPotential& potential, const SoftMinimisationOptions& options,
                               const std::function<void(const FireStep&)>& on_step) {
  const double started = thread_cpu_seconds();
  check_soft_potential(potential);
  if (!(options.force_tolerance > 0) || !(options.stable_fraction > 0 && options.stable_fraction < 1) || !(options.skin > 0) ||
      !(options.max_displacement > 0) || !(options.energy_floor_per_particle >= 0) || !(options.max_time_step >= 0))
    throw std::invalid_argument(
        "soft minimisation: force_tolerance, skin and max_displacement must be > 0, stable_fraction in (0, 1), "
        "energy_floor and max_time_step >= 0");
  if (packing.size() == 0) throw std::invalid_argument("soft minimisation: the packing has no particles");
  if (options.gravity > 0 && options.energy_floor_per_particle > 0)
    throw std::invalid_argument("soft minimisation: an energy floor (the onset's unjammed test) does not apply with gravity");
  const double mean_diameter = packing.mean_diameter();
  const double force_unit = potential.epsilon / mean_diameter;

  check_packing_arrays(packing, "soft minimisation");
  const int d = packing.dimension;
  const std::vector<std::uint32_t> order = spatial_order(packing);
  Packing sorted = packing;  // particle k of sorted is order[k] of packing
  for (std::size_t k = 0; k < packing.size(); ++k) {
    sorted.radii[k] = packing.radii[order[k]];
    for (int a = 0; a < d; ++a) sorted.positions[k * d + a] = packing.positions[order[k] * d + a];
  }
  SoftSystem system(sorted, potential, options.skin * mean_diameter, options.gravity);
  SoftEvaluation last;
  const EnergyAndForces energy_and_forces = [&](const std::vector<double>& x, std::vector<double>& forces) {
    last = system.evaluate(x, forces);
    return last.energy + last.gravitational_energy;
  };
  std::vector<double> x = sorted.positions;
  // Semi-implicit Euler is stable for dt < 2 / omega_max: dt_max is a fraction of that, omega_max^2
  // bounded at the start (later overlaps grow or shrink little within a minimisation). A start without
  // overlaps (a dilute one, e.g. under gravity) takes the bound of the contacts to come: a particle of
  // the smallest radius with the kissing number (6 in 2D, 12 in 3D) of equal partners at an overlap
  // u <= 1, where k_radial <= (alpha - 1) epsilon / sigma^2 for alpha >= 2 (u = 0.01 below that).
  double stiffness = system.stiffness_bound(x);
  if (!(stiffness > 0)) {
    const double smallest = 2 * *std::min_element(packing.radii.begin(), packing.radii.end());
    const double overlap = potential.alpha >= 2 ? 1.0 : 0.01;
    stiffness = 2 * (packing.dimension == 2 ? 6 : 12) * pair_radial_stiffness(potential, overlap, smallest);
  }
  FireSettings settings;
  settings.force_tolerance = options.force_tolerance * force_unit;
  if (options.max_time_step > 0)
    settings.max_time_step = options.max_time_step;
  else
    settings.max_time_step = options.stable_fraction * 2 / std::sqrt(stiffness);
  settings.time_step = settings.max_time_step / 10;
  settings.min_time_step = 0.02 * settings.time_step;
  settings.max_displacement = options.max_displacement * mean_diameter;
  settings.max_iterations = options.max_iterations;
  if (options.energy_floor_per_particle > 0)
    settings.energy_floor = options.energy_floor_per_particle * static_cast<double>(packing.size());

  const FireResult fire = fire_minimise(x, packing.dimension, energy_and_forces, settings, on_step);
  for (std::size_t k = 0; k < packing.size(); ++k)
    for (int a = 0; a < d; ++a) packing.positions[order[k] * d + a] = x[k * d + a];
  for (std::size_t i = 0; i < packing.size(); ++i) packing.boundary.wrap(packing.box, &packing.positions[i * packing.dimension]);

  SoftMinimisation result;
  result.outcome = fire.outcome;
  result.iterations = fire.iterations;
  const double n = static_cast<double>(packing.size());
  result.energy_per_particle = last.energy / n;
  result.gravitational_energy_per_particle = last.gravitational_energy / n;
  result.pressure = system.pressure(last);
  result.wall_forces = last.wall_forces;
  result.wall_pressures = system.wall_pressures(last);
  result.wall_contacts = last.wall_contacts;
  result.max_force = fire.max_force / force_unit;
  result.overlapping_pairs = last.overlapping_pairs;
  result.list_builds = system.list_builds();
  result.seconds = thread_cpu_seconds() - started;
  return result;
}

}  // namespace hardpack::soft
