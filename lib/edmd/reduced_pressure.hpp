#pragma once
// The reduced pressure p = PV/(NkT) of hard particles from the collision virial (equal masses m = 1):
//   p = 1 + sum_collisions sigma_ij J_ij / (2 integral KE dt)
// over a stretch of time, J_ij the normal impulse per unit mass (EventDrivenMD::virial_sum) and KE
// the kinetic energy (EventDrivenMD::kinetic_energy_integral). The ideal-gas value 1 before any time
// has passed. Sums over several windows give the pressure over all of them.

namespace hardpack {

inline double reduced_pressure(double virial_sum, double kinetic_energy_integral) {
  return kinetic_energy_integral > 0 ? 1.0 + virial_sum / (2.0 * kinetic_energy_integral) : 1.0;
}

}  // namespace hardpack

namespace hardpack {

// The walls' pressure in the same reduced units, P_wall V / (N kT) with P_wall the impulse the walls
// gave per unit wall area per unit time and kT = 2 integral KE dt / (d N T):
//   p_wall = d V sum_wall_contacts J / (2 A integral KE dt)
// over a stretch of time, J per unit mass (EventDrivenMD::wall_impulse), V the volume inside the
// walls and A their area (core/boundary.hpp: container_volume, wall_area). Without gravity the virial
// theorem makes its mean equal to reduced_pressure's (walls.hpp). 0 before any time has passed.
inline double reduced_wall_pressure(double wall_impulse, double kinetic_energy_integral, int dimension, double volume,
                                    double wall_area) {
  return kinetic_energy_integral > 0 ? dimension * volume * wall_impulse / (2.0 * wall_area * kinetic_energy_integral) : 0.0;
}

}  // namespace hardpack
