#pragma once
// The soft-sphere pair potential of O'Hern, Silbert, Liu & Nagel (PRE 68, 011306, 2003): for a pair
// at distance r closer than its contact distance sigma_ij = r_i + r_j (the mean of the diameters),
// V = (epsilon / alpha) (1 - r / sigma_ij)^alpha, zero beyond. alpha = 2 is harmonic, 5/2 Hertzian.
// The repulsive force magnitude is -dV/dr = (epsilon / sigma_ij) (1 - r / sigma_ij)^(alpha - 1), the
// radial stiffness d2V/dr2 = (alpha - 1) (epsilon / sigma_ij^2) (1 - r / sigma_ij)^(alpha - 2).
#include <cmath>

namespace hardpack::soft {

struct SoftPotential {
  double epsilon = 1;  // energy scale, > 0
  double alpha = 2;    // exponent, > 1 (a force that vanishes at contact)
};

// Throws std::invalid_argument naming the field unless epsilon > 0 and alpha > 1, both finite.
void check_soft_potential(const SoftPotential& potential);

// Energy and force magnitude of one overlapping pair, from its overlap u = 1 - r / sigma_ij in (0, 1]
// and 1 / sigma_ij (the hot loop keeps it per pair: no division here).
struct PairInteraction {
  double energy;
  double force;
};

inline PairInteraction pair_interaction(const SoftPotential& potential, double overlap, double inverse_sigma) {
  // The two published exponents without pow: u^1 and u^(3/2).
  double power_minus_one;
  if (potential.alpha == 2)
    power_minus_one = overlap;
  else if (potential.alpha == 2.5)
    power_minus_one = overlap * std::sqrt(overlap);
  else
    power_minus_one = std::pow(overlap, potential.alpha - 1);
  return {potential.epsilon / potential.alpha * power_minus_one * overlap, potential.epsilon * inverse_sigma * power_minus_one};
}

// d2V/dr2 of one overlapping pair, from its overlap u in (0, 1].
inline double pair_radial_stiffness(const SoftPotential& potential, double overlap, double sigma) {
  return (potential.alpha - 1) * potential.epsilon / (sigma * sigma) * std::pow(overlap, potential.alpha - 2);
}

}  // namespace hardpack::soft
