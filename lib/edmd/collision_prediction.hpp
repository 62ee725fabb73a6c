#pragma once
// When do two growing spheres touch, and when does a particle leave its neighbour-list ball?
//
// Two particles with separation dx, relative velocity dv and contact distance sigma(t) = sigma + a t
// (a = d sigma / dt, 0 without growth) touch when |dx + dv t|^2 = (sigma + a t)^2, i.e.
//   A t^2 + 2 B t + C = 0,  A = dv.dv - a^2,  B = dx.dv - sigma a,  C = dx.dx - sigma^2.
// The roots are taken in the form that never subtracts nearly equal numbers (C / (-B + sqrt(D)) when
// B < 0), so near-contact pairs at reduced pressure 1e12, with C ~ 1e-12, keep full relative precision.
#include <cmath>
#include <limits>

#include "core/vector.hpp"

namespace hardpack {

inline constexpr double never = std::numeric_limits<double>::infinity();

// `horizon` (a time from now, >= 0) is the earliest event already known for the particle: a pair that
// cannot meet before it returns never without a square root. With A >= 0 and C > 0, sqrt(D) <= |B|,
// so the root is at least C / (-2B) (Smallenburg's EDMD code uses the same bound).
template <int Dim>
inline double predict_collision(const Vec<Dim>& dx, const Vec<Dim>& dv, double sigma, double sigma_rate,
                                double horizon = never) {
  const double b = dx.dot(dv) - sigma * sigma_rate;
  const double a = dv.squaredNorm() - sigma_rate * sigma_rate;
  const double c = dx.squaredNorm() - sigma * sigma;
  // One test decides most pairs: receding and not outgrown (B >= 0, A >= 0, C > 0), or meeting only
  // after the horizon. It is mostly true, so well predicted; "receding" alone is a coin toss that the
  // branch predictor lost (a third of the prediction time; collisions/s +30-40 % with this test).
  if (a >= 0 && c + 2.0 * b * horizon > 0) return never;
  if (b >= 0 && a >= 0) return never;  // receding from contact (C <= 0)
  if (c <= 0) {
    // Touching, or overlapping by round-off: collide now if the surfaces approach. If they separate
    // but growth outpaces them (a < 0), they meet again at the far root.
    if (b < 0) return 0.0;
    const double d = b * b - a * c;
    return (b + std::sqrt(d > 0 ? d : 0.0)) / -a;
  }
  if (a < 0) {
    // Growth outpaces the relative motion: the pair always meets; D = B^2 - A C > B^2 here.
    const double root_d = std::sqrt(b * b - a * c);
    return b < 0 ? c / (root_d - b) : (b + root_d) / -a;
  }
  const double d = b * b - a * c;  // here b < 0
  if (d < 0) return never;
  return c / (std::sqrt(d) - b);
}

// The first positive root of a t^2 + 2 b t + c = 0 for a point inside (c < 0) when one exists, i.e. a > 0
// or b > 0: -c / (b + sqrt(D)) for b > 0 (no cancellation; also the smaller root when a < 0, both then
// positive), (sqrt(D) - b) / a otherwise, D = b^2 - a c clamped at 0 against round-off.
inline double first_root_from_inside(double a, double b, double c) {
  const double d = b * b - a * c;
  const double root_d = std::sqrt(d > 0 ? d : 0.0);
  return b > 0 ? -c / (b + root_d) : (root_d - b) / a;
}

// Time until a particle at `offset` from its ball centre, moving at `velocity` with its radius growing
// at `radius_rate`, first touches the surface of the ball, whose radius exceeds the particle's current
// radius by `headroom`: |offset + v t| = headroom - radius_rate t, a quadratic with C <= 0 whose
// positive root is taken in its stable form. When growth outpaces the motion (A <= 0) the bound
// |offset + v t| <= |offset| + |v| t gives a time that is early, which only costs an earlier rebuild.
template <int Dim>
inline double predict_shell_exit(const Vec<Dim>& offset, const Vec<Dim>& velocity, double headroom, double radius_rate) {
  const double a = velocity.squaredNorm() - radius_rate * radius_rate;
  const double b = offset.dot(velocity) + headroom * radius_rate;
  const double c = offset.squaredNorm() - headroom * headroom;
  if (c >= 0) return 0.0;
  if (a > 0) return first_root_from_inside(a, b, c);
  const double speed = velocity.norm() + radius_rate;
  return speed > 0 ? (headroom - offset.norm()) / speed : never;
}

// The same exit under a constant acceleration g (gravity, lib/edmd/motion.hpp), where the exact
// condition |offset + v t + g t^2/2| = headroom - radius_rate t is a quartic. Any earlier time is a valid
// exit, and |offset + v t + g t^2 / 2| <= |offset| + |v| t + |g| t^2 / 2 gives one: the root of
// (|g| / 2) t^2 + (|v| + radius_rate) t - (headroom - |offset|) = 0, in the stable form 2 h / (b + sqrt(b^2 + 2 |g| h)).
template <int Dim>
inline double predict_shell_exit_accelerated(const Vec<Dim>& offset, const Vec<Dim>& velocity, double acceleration,
                                             double headroom, double radius_rate) {
  const double room = headroom - offset.norm();
  if (room <= 0) return 0.0;
  const double b = velocity.norm() + radius_rate;
  const double d = b * b + 2.0 * acceleration * room;
  return d > 0 ? 2.0 * room / (b + std::sqrt(d)) : never;
}

}  // namespace hardpack
