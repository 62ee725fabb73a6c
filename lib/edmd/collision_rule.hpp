#pragma once
// Collisions of equal masses whose contact distance grows at rate a, with normal restitution e
// (restitution.hpp; e = 1 elastic): in the frame of the growing surface the normal relative velocity
// u (positive when separating) turns into u' - a = -e (u - a), so a growing pair always separates
// faster than it grows. Each particle's velocity changes by the normal impulse per unit mass
// J = (1 + e) (a - u) / 2, which is also the collision's contribution to the virial (times sigma).
// The kinetic energy changes by J (u + J) = J a - J^2 (1 - e) / (1 + e): J a for e = 1.
// For e = 1 the factor (1 + e) / 2 is exactly 1, so the elastic rule's arithmetic is unchanged.
#include "core/vector.hpp"

namespace hardpack {

template <int Dim>
inline double resolve_collision(const Vec<Dim>& unit_normal, Vec<Dim>& velocity_i, Vec<Dim>& velocity_j, double sigma_rate,
                                double restitution = 1.0) {
  // unit_normal points from i to j.
  const double approach = (velocity_j - velocity_i).dot(unit_normal);
  const double impulse = 0.5 * (1.0 + restitution) * (sigma_rate - approach);
  if (impulse <= 0) return 0.0;  // already separating (possible only through round-off)
  velocity_i -= impulse * unit_normal;
  velocity_j += impulse * unit_normal;
  return impulse;
}

// A particle against a fixed wall (infinite mass), its radius growing at rate a: with w = v.n + a the
// speed at which its surface approaches the wall (n the unit normal towards the wall), w' = -e w, so
// v changes by -J n with J = (1 + e) w. Returns J, the impulse per unit mass the wall gives.
template <int Dim>
inline double resolve_wall_contact(const Vec<Dim>& unit_normal, Vec<Dim>& velocity, double radius_rate, double restitution) {
  const double impulse = (1.0 + restitution) * (velocity.dot(unit_normal) + radius_rate);
  if (impulse <= 0) return 0.0;  // already leaving (round-off)
  velocity -= impulse * unit_normal;
  return impulse;
}

}  // namespace hardpack
