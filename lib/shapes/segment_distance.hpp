#pragma once
// The shortest vector between two segments c0 + a e0 and c1 + b e1, a, b in [-1, 1], in 3D.
// The squared distance is a convex quadratic in (a, b), so its minimum over the square is its
// stationary point when that lies inside, else on an edge, where it is a clamped projection: the
// smallest of these five candidates is exact, and parallel or zero-length segments need no special case
// (the stationary point is then skipped and an endpoint attains the minimum).
#include <algorithm>
#include <limits>

#include "core/vector.hpp"

namespace hardpack::shapes {

// Returns (c1 + b e1) - (c0 + a e0) at the closest pair of points.
inline Vec<3> segment_closest_offset(const Vec<3>& c0, const Vec<3>& e0, const Vec<3>& c1, const Vec<3>& e1) {
  const Vec<3> w = c1 - c0;
  const double aa = e0.squaredNorm(), bb = e1.squaredNorm(), ab = e0.dot(e1);
  const double wa = w.dot(e0), wb = w.dot(e1);
  const auto offset = [&](double a, double b) -> Vec<3> { return w + b * e1 - a * e0; };
  // The parameter on one segment closest to a point given relative to the segment's centre.
  const auto clamped = [](double along, double length_squared) {
    return length_squared > 0 ? std::clamp(along / length_squared, -1.0, 1.0) : 0.0;
  };
  Vec<3> best = offset(0, 0);
  double best_squared = std::numeric_limits<double>::infinity();
  const auto consider = [&](double a, double b) {
    const Vec<3> d = offset(a, b);
    const double squared = d.squaredNorm();
    if (squared < best_squared) best_squared = squared, best = d;
  };
  for (const double a : {-1.0, 1.0}) consider(a, clamped(-(wb - a * ab), bb));
  for (const double b : {-1.0, 1.0}) consider(clamped(wa + b * ab, aa), b);
  // Stationary point: a aa - b ab = wa, a ab - b bb = wb.
  const double determinant = aa * bb - ab * ab;
  if (determinant > 0) {
    const double a = (wa * bb - ab * wb) / determinant, b = (ab * wa - aa * wb) / determinant;
    if (std::abs(a) <= 1 && std::abs(b) <= 1) consider(a, b);
  }
  return best;
}

}  // namespace hardpack::shapes
