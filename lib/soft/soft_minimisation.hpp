#pragma once
// A static soft-sphere packing: FIRE 2.0 (fire_minimiser.hpp) on the energy of soft_system.hpp (pairs,
// the packing's walls, optional gravity).
// Units: the force unit F_0 = epsilon / <sigma> (the force of a pair at full overlap, <sigma> the mean
// diameter); masses 1. Converged when every
// particle's net force is below force_tolerance F_0: 1e-14, as O'Hern's F_tot criterion.
#include <array>
#include <cstddef>
#include <functional>

#include "core/packing.hpp"
#include "soft/fire_minimiser.hpp"
#include "soft/soft_potential.hpp"

namespace hardpack::soft {

struct SoftMinimisationOptions {
  double force_tolerance = 1e-14;         // relative to F_0
  std::size_t max_iterations = 10000000;  // FIRE iterations
  // dt_max = stable_fraction 2 / omega_max, omega_max^2 the start's stiffness_bound (soft_system.hpp);
  // the initial dt = dt_max / 10 and dt_min = dt / 50, the paper's ratios. At 3D N = 256 near onset,
  // dt_max 0.5 (fraction 0.87) took 26 000 iterations, 0.6 (just above 2 / omega_max) 880 000.
  double stable_fraction = 0.8;
  // > 0: dt_max itself (time units sqrt(m / epsilon) <sigma>, m = 1) instead of the bound above, e.g.
  // LAMMPS's for a like-for-like comparison (bench soft); 0: the bound.
  double max_time_step = 0;
  // Verlet skin, in mean diameters. From a random start (3D N = 1000, bench soft) 0.1 rebuilt the list
  // every 15 iterations, 0.2 every 30: 25 % less CPU; near onset (no rebuilds) 0.2 costs 18 % more
  // per iteration than 0.1 (the listed pairs that do not overlap), 0.3 28 %.
  double skin = 0.2;
  double max_displacement = 0.1;          // per particle and step, in mean diameters
  // Stop once the energy per particle is below this, in epsilon (the onset's unjammed test); 0: never.
  // Refused with gravity (the floor is on the elastic energy, which gravity keeps from vanishing).
  double energy_floor_per_particle = 0;
  // The force on every particle along minus the last axis (soft_system.hpp), in epsilon per length
  // unit of the packing; 0: none.
  double gravity = 0;
};

struct SoftMinimisation {
  FireOutcome outcome = FireOutcome::iteration_limit;
  bool converged() const { return outcome == FireOutcome::converged; }
  std::size_t iterations = 0;
  double energy_per_particle = 0;  // elastic V / N (pairs and walls), in epsilon
  double gravitational_energy_per_particle = 0;  // sum of g x_last / N
  double pressure = 0;             // virial (pairs and walls), in epsilon / length^d
  std::array<double, container_wall + 1> wall_forces{};     // SoftEvaluation::wall_forces, in epsilon / length
  std::array<double, container_wall + 1> wall_pressures{};  // SoftSystem::wall_pressures, in epsilon / length^d
  std::size_t wall_contacts = 0;
  double max_force = 0;            // largest net force on a particle, in F_0
  std::size_t overlapping_pairs = 0;
  std::size_t list_builds = 0;
  double seconds = 0;              // CPU time
};

// Minimises the packing's energy at its box, boundary and radii; positions are updated and wrapped
// into the box along its periodic axes. Throws std::invalid_argument for a bad potential, options or packing, Interrupted on an
// interrupt; a minimisation that stops short of the tolerance is returned with its outcome.
SoftMinimisation minimise_soft(Packing& packing, const SoftPotential& potential, const SoftMinimisationOptions& options = {},
                               const std::function<void(const FireStep&)>& on_step = {});

}  // namespace hardpack::soft
