#include "soft/fire_minimiser.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/interrupt.hpp"

namespace hardpack::soft {
namespace {

void check_settings(const FireSettings& s) {
  const auto positive = [](double value, const char* name) {
    if (!(value > 0) || !std::isfinite(value))
      throw std::invalid_argument(std::string("FIRE: ") + name + " must be finite and > 0, got " + std::to_string(value));
  };
  positive(s.force_tolerance, "force_tolerance");
  positive(s.time_step, "time_step");
  positive(s.max_time_step, "max_time_step");
  positive(s.min_time_step, "min_time_step");
  positive(s.max_displacement, "max_displacement");
  if (!(s.min_time_step <= s.time_step && s.time_step <= s.max_time_step))
    throw std::invalid_argument("FIRE: need min_time_step <= time_step <= max_time_step");
  if (s.delay < 0 || !(s.time_step_growth > 1) || !(s.time_step_shrink > 0 && s.time_step_shrink < 1) ||
      !(s.mixing_start > 0 && s.mixing_start < 1) || !(s.mixing_shrink > 0 && s.mixing_shrink <= 1))
    throw std::invalid_argument("FIRE: delay >= 0, f_inc > 1, 0 < f_dec < 1, 0 < a_start < 1, 0 < f_a <= 1 required");
  if (s.max_iterations == 0) throw std::invalid_argument("FIRE: max_iterations must be > 0");
}

// The sums one pass over forces and velocities gives: F . v, |v|^2, |F|^2 and the largest block
// norms (squared) of F and v.
struct Sums {
  double power = 0, velocity_squared = 0, force_squared = 0, max_force_squared = 0, max_velocity_squared = 0;
};

template <int Block>
Sums sums_of(const std::vector<double>& forces, const std::vector<double>& velocities) {
  Sums sums;
  for (std::size_t first = 0; first < forces.size(); first += Block) {
    double f2 = 0, v2 = 0;
    for (int a = 0; a < Block; ++a) {
      const double f = forces[first + a], v = velocities[first + a];
      sums.power += f * v;
      f2 += f * f;
      v2 += v * v;
    }
    sums.force_squared += f2;
    sums.velocity_squared += v2;
    sums.max_force_squared = std::max(sums.max_force_squared, f2);
    sums.max_velocity_squared = std::max(sums.max_velocity_squared, v2);
  }
  return sums;
}

Sums sums_of(int block_size, const std::vector<double>& forces, const std::vector<double>& velocities) {
  switch (block_size) {
    case 1: return sums_of<1>(forces, velocities);
    case 2: return sums_of<2>(forces, velocities);
    case 3: return sums_of<3>(forces, velocities);
  }
  throw std::invalid_argument("FIRE: blocks of 1, 2 or 3 coordinates, got " + std::to_string(block_size));
}

}  // namespace

const char* fire_outcome_name(FireOutcome outcome) {
  switch (outcome) {
    case FireOutcome::converged: return "converged";
    case FireOutcome::below_energy_floor: return "below energy floor";
    case FireOutcome::iteration_limit: return "iteration limit";
    case FireOutcome::uphill_limit: return "uphill limit";
  }
  return "?";
}

FireResult fire_minimise(std::vector<double>& x, int block_size, const EnergyAndForces& energy_and_forces,
                         const FireSettings& settings, const std::function<void(const FireStep&)>& on_step) {
  check_settings(settings);
  if (block_size < 1 || block_size > 3 || x.size() % block_size != 0)
    throw std::invalid_argument("FIRE: the coordinates do not divide into blocks of " + std::to_string(block_size) + " (1 to 3)");
  std::vector<double> forces, velocities(x.size(), 0.0);
  FireResult result;
  Sums sums;
  // Evaluates at x; true when that ends the minimisation (result.outcome set).
  const auto evaluate_and_stop = [&] {
    result.energy = energy_and_forces(x, forces);
    sums = sums_of(block_size, forces, velocities);
    result.max_force = std::sqrt(sums.max_force_squared);
    if (result.max_force < settings.force_tolerance)
      result.outcome = FireOutcome::converged;
    else if (result.energy < settings.energy_floor)
      result.outcome = FireOutcome::below_energy_floor;
    else
      return false;
    return true;
  };
  if (evaluate_and_stop()) return result;

  double dt = settings.time_step, mixing = settings.mixing_start;
  std::size_t downhill_run = 0, uphill_run = 0;
  for (std::size_t iteration = 1; iteration <= settings.max_iterations; ++iteration) {
    if (iteration % 256 == 0) throw_if_interrupted("the soft-sphere minimisation");
    const bool downhill = sums.power > 0;  // v = 0 at the start: uphill
    double keep = 1, steer = 0;            // the mixing v <- keep v + steer F of a downhill step
    if (downhill) {
      ++downhill_run;
      uphill_run = 0;
      keep = 1 - mixing;
      steer = sums.force_squared > 0 ? mixing * std::sqrt(sums.velocity_squared / sums.force_squared) : 0;
      if (downhill_run > static_cast<std::size_t>(settings.delay)) {
        dt = std::min(dt * settings.time_step_growth, settings.max_time_step);
        mixing *= settings.mixing_shrink;
      }
    } else {
      downhill_run = 0;
      if (++uphill_run > settings.max_uphill) {
        result.outcome = FireOutcome::uphill_limit;
        return result;
      }
      if (iteration >= static_cast<std::size_t>(settings.delay)) {
        if (dt * settings.time_step_shrink >= settings.min_time_step) dt *= settings.time_step_shrink;
        mixing = settings.mixing_start;
      }
      // Half a step back, v = 0, and the forces there (the first iteration is already at rest).
      if (sums.velocity_squared > 0) {
        for (std::size_t k = 0; k < x.size(); ++k) {
          x[k] -= 0.5 * dt * velocities[k];
          velocities[k] = 0;
        }
        result.energy = energy_and_forces(x, forces);
        sums = sums_of(block_size, forces, velocities);
      }
    }
    // The step's dt is cut so that the velocity before the kick (dt F after a reset) moves no block
    // farther than max_displacement.
    const double fastest = downhill ? std::sqrt(sums.max_velocity_squared) : dt * std::sqrt(sums.max_force_squared);
    const double step = fastest * dt > settings.max_displacement ? settings.max_displacement / fastest : dt;
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double kicked = velocities[k] + step * forces[k];
      velocities[k] = keep * kicked + steer * forces[k];
      x[k] += step * velocities[k];
    }

    const bool stop = evaluate_and_stop();
    result.iterations = iteration;
    if (on_step) on_step({iteration, result.energy, result.max_force, step, sums.power});
    if (stop) return result;
  }
  result.outcome = FireOutcome::iteration_limit;
  return result;
}

}  // namespace hardpack::soft
