#pragma once
// When does a particle (radius r + a t) touch a fixed wall? Exact roots, in the forms that never
// subtract nearly equal numbers, as for pairs (collision_prediction.hpp).
#include <cmath>

#include "core/vector.hpp"
#include "edmd/collision_prediction.hpp"

namespace hardpack {

// A plane: the gap between the surface and the wall is gap + rate t + accel t^2 / 2 (rate = the normal
// velocity away from the wall minus a, accel = the normal acceleration away from it, 0 without
// gravity). Returns the first t >= 0 at which the gap closes, never if it does not:
// - gap <= 0 (touching, or through by round-off): now if closing (rate < 0); else, pulled back
//   (accel < 0), at the far root (rate + sqrt(rate^2 - 2 accel gap)) / -accel: the next bounce;
// - gap > 0: with D = rate^2 - 2 accel gap, no contact when D < 0 (turns before the wall: a grazing
//   apex whose D is negative by round-off misses by at most a round-off of the gap, as pairs do);
//   the root 2 gap / (sqrt(D) - rate) when closing (rate <= 0), (rate + sqrt(D)) / -accel when
//   receding but pulled back, never when receding and pushed away.
inline double predict_gap_closing(double gap, double rate, double accel) {
  if (gap <= 0) {
    if (rate < 0) return 0.0;
    if (accel >= 0) return never;
    const double d = rate * rate - 2.0 * accel * gap;
    return (rate + std::sqrt(d > 0 ? d : 0.0)) / -accel;
  }
  if (accel == 0) return rate < 0 ? gap / -rate : never;
  const double d = rate * rate - 2.0 * accel * gap;
  if (d < 0) return never;
  const double root_d = std::sqrt(d);
  if (rate <= 0) return 2.0 * gap / (root_d - rate);
  return accel < 0 ? (rate + root_d) / -accel : never;
}

// The inside of a sphere (circle in 2D, or a cylinder's cross-section): a particle at `offset` from
// the centre, moving at `velocity` (no acceleration across the wall), touches a wall of radius
// R = r + headroom when |offset + v t| = headroom - a t:
//   A t^2 + 2 B t + C = 0,  A = v.v - a^2,  B = offset.v + headroom a,  C = offset.offset - headroom^2.
// Inside (C < 0) the first root is first_root_from_inside (which exists when A > 0 or B > 0; A < 0
// forces B > 0, since then |v| < a). Touching or through by round-off (C >= 0): now if the surface
// approaches the wall (B > 0), else the far root (sqrt(D) - B) / A across the container.
template <int Dim>
inline double predict_inner_contact(const Vec<Dim>& offset, const Vec<Dim>& velocity, double headroom, double radius_rate) {
  const double a = velocity.squaredNorm() - radius_rate * radius_rate;
  const double b = offset.dot(velocity) + headroom * radius_rate;
  const double c = offset.squaredNorm() - headroom * headroom;
  if (c >= 0) {
    if (b > 0) return 0.0;
    if (a <= 0) return never;
    const double d = b * b - a * c;
    return (std::sqrt(d > 0 ? d : 0.0) - b) / a;
  }
  if (a <= 0 && b <= 0) return never;
  return first_root_from_inside(a, b, c);
}

}  // namespace hardpack
