#include "soft/jamming_onset.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/cpu_time.hpp"

namespace hardpack::soft {

namespace {

// Above jamming E / N grows as (phi - phi_J)^alpha, so (E / N)^(1 / alpha) is linear in phi: the phi
// where the line through the last two jammed states reaches the given energy (NaN without two
// jammed states at different phi, or with a slope that is not positive).
double secant_packing_fraction(const std::vector<OnsetStep>& steps, double energy, double alpha) {
  const OnsetStep* last[2] = {nullptr, nullptr};
  for (auto it = steps.rbegin(); it != steps.rend() && !last[1]; ++it)
    if (it->jammed) (last[0] ? last[1] : last[0]) = &*it;
  const double none = std::numeric_limits<double>::quiet_NaN();
  if (!last[1] || last[0]->packing_fraction == last[1]->packing_fraction) return none;
  const auto root = [&](const OnsetStep* step) { return std::pow(step->minimisation.energy_per_particle, 1 / alpha); };
  const double slope = (root(last[0]) - root(last[1])) / (last[0]->packing_fraction - last[1]->packing_fraction);
  if (!(slope > 0)) return none;
  return last[0]->packing_fraction + (std::pow(energy, 1 / alpha) - root(last[0])) / slope;
}

// Where to minimise next inside the bracket (low, high): the secant phi of the target energy, or of a
// hundredth of the last jammed state's if that is higher (small steps stay on that state's branch: a
// step past its phi_J makes the packing rearrange, ~10x more iterations near onset, measured 3D
// N = 256), when it falls strictly inside the bracket; else the middle. After a secant step that
// unjams, the same two states give the same step, now the bracket's end: the middle follows.
double next_packing_fraction(const std::vector<OnsetStep>& steps, double low, double high, double target_energy,
                             double alpha) {
  double energy = target_energy;
  for (auto it = steps.rbegin(); it != steps.rend(); ++it)
    if (it->jammed) {
      energy = std::max(energy, it->minimisation.energy_per_particle / 100);
      break;
    }
  const double secant = secant_packing_fraction(steps, energy, alpha);
  return secant > low && secant < high ? secant : 0.5 * (low + high);
}

}  // namespace

void set_packing_fraction(Packing& packing, double phi) {
  if (!(phi > 0) || !std::isfinite(phi))
    throw std::invalid_argument("set_packing_fraction: phi must be finite and > 0, got " + std::to_string(phi));
  const double scale = std::pow(phi / packing.packing_fraction(), 1.0 / packing.dimension);
  for (double& r : packing.radii) r *= scale;
}

JammingOnset find_jamming_onset(const Packing& start, const SoftPotential& potential, const JammingOnsetOptions& options,
                                const std::function<void(const OnsetStep&)>& on_step) {
  check_soft_potential(potential);
  if (!(options.energy_threshold > 0) || !std::isfinite(options.energy_threshold))
    throw std::invalid_argument("jamming onset: energy_threshold must be finite and > 0");
  if (!(options.initial_step > 0) || !(options.initial_step < 1))
    throw std::invalid_argument("jamming onset: initial_step must be in (0, 1)");
  if (!(options.relative_bracket > 0) || options.max_minimisations < 2)
    throw std::invalid_argument("jamming onset: relative_bracket must be > 0 and max_minimisations >= 2");
  if (options.minimisation.gravity > 0)
    throw std::invalid_argument("jamming onset: not defined under gravity (the elastic energy never vanishes: the particles "
                                "rest on the floor)");
  const double started = thread_cpu_seconds();
  SoftMinimisationOptions minimisation = options.minimisation;
  minimisation.energy_floor_per_particle = options.energy_threshold;

  JammingOnset onset;
  // Minimises `packing` at phi; true when jammed.
  const auto minimise_at = [&](Packing& packing, double phi) {
    if (onset.steps.size() >= options.max_minimisations)
      throw std::runtime_error("jamming onset: " + std::to_string(options.max_minimisations) +
                               " minimisations without a bracket narrow enough (max_minimisations)");
    set_packing_fraction(packing, phi);
    OnsetStep step;
    step.packing_fraction = phi;
    step.minimisation = minimise_soft(packing, potential, minimisation);
    if (!step.minimisation.converged() && step.minimisation.outcome != FireOutcome::below_energy_floor) {
      std::ostringstream message;
      message.precision(10);
      message << "jamming onset: the minimisation at phi = " << phi << " did not converge ("
              << fire_outcome_name(step.minimisation.outcome) << " after " << step.minimisation.iterations
              << " iterations, largest force " << step.minimisation.max_force << " F_0 against a tolerance of "
              << minimisation.force_tolerance << ")";
      throw std::runtime_error(message.str());
    }
    step.jammed = step.minimisation.energy_per_particle > options.energy_threshold;
    onset.iterations += step.minimisation.iterations;
    onset.steps.push_back(step);
    if (on_step) on_step(step);
    return step.jammed;
  };

  // The last jammed state and its step; the bracket [low, high], high its packing fraction.
  Packing current = start, jammed_state;
  OnsetStep jammed_step;
  double phi = start.packing_fraction(), low = 0, high = 0;
  const auto keep_jammed = [&] {
    jammed_state = current;
    jammed_step = onset.steps.back();
    high = jammed_step.packing_fraction;
  };
  const bool start_jammed = minimise_at(current, phi);
  if (start_jammed) keep_jammed();
  // The bracket search moves away from the start's class, from the last state of that class.
  for (double step = options.initial_step;; step *= 2) {
    if (start_jammed) {
      phi = high * (1 - step);
      if (!minimise_at(current, phi)) break;
      keep_jammed();
    } else {
      phi = phi * (1 + step);
      if (minimise_at(current, phi)) break;
    }
  }
  if (start_jammed)
    low = phi;
  else {
    keep_jammed();
    low = onset.steps[onset.steps.size() - 2].packing_fraction;
  }
  while (!(jammed_step.minimisation.energy_per_particle < 2 * options.energy_threshold) &&
         !(high - low < options.relative_bracket * high)) {
    current = jammed_state;
    const double next = next_packing_fraction(onset.steps, low, high, 1.5 * options.energy_threshold, potential.alpha);
    if (minimise_at(current, next))
      keep_jammed();
    else
      low = next;
  }

  // The secant's phi_J (zero energy) through the last two jammed states: a probe twice as far below
  // the jammed end usually unjams and tightens the bracket from below (the secant steps approach
  // from above). One that stays jammed is the new jammed end.
  if (const double estimate = secant_packing_fraction(onset.steps, 0, potential.alpha);
      estimate > low && estimate < high) {
    const double probe = std::max(low, high - 2 * (high - estimate));
    current = jammed_state;
    if (probe > low && minimise_at(current, probe))
      keep_jammed();
    else if (probe > low)
      low = probe;
  }

  onset.packing = jammed_state;
  onset.unjammed_packing_fraction = low;
  onset.jammed_packing_fraction = high;
  onset.energy_per_particle = jammed_step.minimisation.energy_per_particle;
  onset.pressure = jammed_step.minimisation.pressure;
  onset.wall_pressures = jammed_step.minimisation.wall_pressures;
  onset.within_energy_window = onset.energy_per_particle < 2 * options.energy_threshold;
  ContactNetworkOptions overlapping;
  overlapping.gap_tolerance = 0;
  onset.network = compute_contact_network(onset.packing, overlapping);
  onset.seconds = thread_cpu_seconds() - started;
  return onset;
}

}  // namespace hardpack::soft
