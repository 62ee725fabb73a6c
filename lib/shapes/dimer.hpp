#pragma once
// Rigid dimers: two spheres of radius r with centres at -/+ aspect r along the long axis
// (core/particle_shape.hpp). Every rule is over the four sphere pairs (p of i, q of j):
//   contact_scale: with both particles scaled by s about their centres, sphere pair (p, q) overlaps
//     while |d + s w| < s R (d = x_j - x_i, w = c_q - c_p the pair's centre offsets at s = 1,
//     R = r_i + r_j), i.e. while (R^2 - |w|^2) s^2 - 2 (d.w) s - |d|^2 > 0: from its entering root s_in
//     on, and for |w| > R only up to its leaving root s_out. The contact scale is the smallest s_in
//     below 1 of a pair overlapping at s = 1, else the smallest s_in >= 1 (the growth to the next
//     touching; pairs whose window lies below 1 are passed). For aspect <= 1 every |w| <= R, so s_out
//     is infinite and this is the one touching scale, with s(c d) = c s(d). For aspect > 1 (separated
//     spheres) a pair can touch, overlap and come apart again as s grows: the answer then depends on
//     the radii passed being the current ones, and it is infinite when no pair ever touches again
//     (two dumbbells crossing through each other's gap).
//   overlap:      some pair's centre distance < R (exact).
//   surface_gap:  min over pairs of (centre distance - R): exact when apart; when overlapping, minus
//                 the deepest pair's overlap along its centre line.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/particle_shape.hpp"
#include "shapes/orientation.hpp"

namespace hardpack::shapes {

// The scales between which one sphere pair overlaps, with A = R^2 - |w|^2, B = d.w, C = |d|^2: the
// roots (B -+ sqrt(B^2 + A C)) / A, the entering one as C / (sqrt(B^2 + A C) - B) when B <= 0 (no
// cancellation). Empty (both infinite) when the pair never overlaps.
struct OverlapWindow {
  double enter = std::numeric_limits<double>::infinity(), leave = std::numeric_limits<double>::infinity();
};

inline OverlapWindow sphere_pair_overlap_window(const double squared_distance, const double offset_dot,
                                               const double offset_squared, const double contact) {
  const double a = contact * contact - offset_squared, b = offset_dot, c = squared_distance;
  OverlapWindow window;
  if (c == 0) {  // coincident centres: overlapping at every scale, or at none
    if (a > 0) window.enter = 0;
    return window;
  }
  const double discriminant = b * b + a * c;
  if (discriminant < 0) return window;
  const double root = std::sqrt(discriminant);
  if (b > 0) {
    if (a > 0) window.enter = (b + root) / a;
  } else if (root - b > 0) {
    window.enter = c / (root - b);
    if (a < 0) window.leave = (b - root) / a;
  }
  return window;
}

template <int Dim>
class Dimer {
 public:
  static constexpr int dimension = Dim;

  explicit Dimer(double aspect) : aspect_(aspect) {}

  double aspect() const { return aspect_; }
  double bounding_radius(double r) const { return r * (1 + aspect_); }

  double contact_scale(const Vec<Dim>& separation, double r_i, const Orientation<Dim>& o_i, double r_j,
                       const Orientation<Dim>& o_j) const {
    const double contact = r_i + r_j, squared_distance = separation.squaredNorm();
    double smallest = std::numeric_limits<double>::infinity();
    for_each_offset(r_i, o_i, r_j, o_j, [&](const Vec<Dim>& offset) {
      const OverlapWindow window =
          sphere_pair_overlap_window(squared_distance, separation.dot(offset), offset.squaredNorm(), contact);
      if (window.leave > 1) smallest = std::min(smallest, window.enter);
    });
    return smallest;
  }
  bool overlap(const Vec<Dim>& separation, double r_i, const Orientation<Dim>& o_i, double r_j,
               const Orientation<Dim>& o_j) const {
    const double contact_squared = (r_i + r_j) * (r_i + r_j);
    bool any = false;
    for_each_offset(r_i, o_i, r_j, o_j,
                    [&](const Vec<Dim>& offset) { any |= (separation + offset).squaredNorm() < contact_squared; });
    return any;
  }
  double surface_gap(const Vec<Dim>& separation, double r_i, const Orientation<Dim>& o_i, double r_j,
                     const Orientation<Dim>& o_j) const {
    double smallest = std::numeric_limits<double>::infinity();
    for_each_offset(r_i, o_i, r_j, o_j,
                    [&](const Vec<Dim>& offset) { smallest = std::min(smallest, (separation + offset).norm()); });
    return smallest - (r_i + r_j);
  }
  Vec<Dim> axis(const Orientation<Dim>& o) const { return long_axis<Dim>(o); }
  double volume(double r) const { return particle_volume({ShapeKind::dimer, aspect_}, Dim, r); }

 private:
  // Calls f with c_q - c_p for the four pairs, the sphere centres relative to their particles' centres.
  template <class F>
  void for_each_offset(double r_i, const Orientation<Dim>& o_i, double r_j, const Orientation<Dim>& o_j, F&& f) const {
    const Vec<Dim> half_i = aspect_ * r_i * long_axis<Dim>(o_i), half_j = aspect_ * r_j * long_axis<Dim>(o_j);
    f(half_j - half_i);
    f(half_j + half_i);
    f(-half_j - half_i);
    f(half_i - half_j);
  }

  double aspect_;
};

}  // namespace hardpack::shapes
