#pragma once
// Spherocylinders (3D): all points within r of a segment of half-length h = r (aspect - 1) along the
// long axis (core/particle_shape.hpp). With D(t) the distance between segment i and segment j
// translated to t d (d = x_j - x_i), particle j scaled by s touches particle i scaled by s when
// D(1/s) = r_i + r_j. D is the distance from t d to the parallelogram segment_i - segment_j, which
// contains the origin: D is convex in t, zero at 0, so it crosses R = r_i + r_j exactly once.
//   contact_scale: 1 / t* with D(t*) = R, by Newton's method from t0 = (R + h_i + h_j) / |d| (where
//     D >= R): on a convex increasing function the iterates decrease monotonically to t*, so the
//     result never exceeds the true scale by more than the round-off of D.
//   overlap:      D(1) < R (exact).
//   surface_gap:  D(1) - R: exact when apart; when overlapping, minus the overlap along the segments'
//                 shortest connection (the penetration depth while the segments do not cross).
#include <cmath>
#include <limits>

#include "core/particle_shape.hpp"
#include "shapes/orientation.hpp"
#include "shapes/segment_distance.hpp"

namespace hardpack::shapes {

class Spherocylinder {
 public:
  static constexpr int dimension = 3;

  explicit Spherocylinder(double aspect) : aspect_(aspect) {}

  double aspect() const { return aspect_; }
  double bounding_radius(double r) const { return r * aspect_; }

  double contact_scale(const Vec<3>& separation, double r_i, const Orientation<3>& o_i, double r_j,
                       const Orientation<3>& o_j) const {
    const double distance = separation.norm();
    if (distance == 0) return 0;
    const Vec<3> half_i = half_segment(r_i, o_i), half_j = half_segment(r_j, o_j);
    const double contact = r_i + r_j;
    constexpr double kConverged = 4 * std::numeric_limits<double>::epsilon();
    double t = (contact + half_i.norm() + half_j.norm()) / distance;
    for (int iteration = 0; iteration < 100; ++iteration) {
      const Vec<3> offset = segment_closest_offset(Vec<3>::Zero(), half_i, t * separation, half_j);
      const double gap_distance = offset.norm(), excess = gap_distance - contact;
      if (excess <= kConverged * contact) break;
      // dD/dt = d . (unit shortest offset), the envelope theorem; >= D / t > 0 by convexity.
      const double next = t - excess * gap_distance / offset.dot(separation);
      if (!(next < t)) break;
      t = next;
    }
    return 1 / t;
  }
  bool overlap(const Vec<3>& separation, double r_i, const Orientation<3>& o_i, double r_j,
               const Orientation<3>& o_j) const {
    return segment_offset(separation, r_i, o_i, r_j, o_j).squaredNorm() < (r_i + r_j) * (r_i + r_j);
  }
  double surface_gap(const Vec<3>& separation, double r_i, const Orientation<3>& o_i, double r_j,
                     const Orientation<3>& o_j) const {
    return segment_offset(separation, r_i, o_i, r_j, o_j).norm() - (r_i + r_j);
  }
  Vec<3> axis(const Orientation<3>& o) const { return long_axis<3>(o); }
  double volume(double r) const { return particle_volume({ShapeKind::spherocylinder, aspect_}, 3, r); }

 private:
  Vec<3> half_segment(double r, const Orientation<3>& o) const { return r * (aspect_ - 1) * long_axis<3>(o); }
  Vec<3> segment_offset(const Vec<3>& separation, double r_i, const Orientation<3>& o_i, double r_j,
                        const Orientation<3>& o_j) const {
    return segment_closest_offset(Vec<3>::Zero(), half_segment(r_i, o_i), separation, half_segment(r_j, o_j));
  }

  double aspect_;
};

}  // namespace hardpack::shapes
