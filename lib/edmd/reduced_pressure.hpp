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
