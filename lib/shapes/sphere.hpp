#pragma once
// Disks (2D) and spheres (3D) of radius r: the reference every other shape reduces to at aspect 1.
//   contact_scale = |x_j - x_i| / (r_i + r_j),  surface_gap = |x_j - x_i| - (r_i + r_j)  (exact, signed).
#include "core/particle_shape.hpp"
#include "shapes/orientation.hpp"

namespace hardpack::shapes {

template <int Dim>
struct Sphere {
  static constexpr int dimension = Dim;

  double bounding_radius(double r) const { return r; }

  double contact_scale(const Vec<Dim>& separation, double r_i, const Orientation<Dim>&, double r_j,
                       const Orientation<Dim>&) const {
    return separation.norm() / (r_i + r_j);
  }
  bool overlap(const Vec<Dim>& separation, double r_i, const Orientation<Dim>&, double r_j,
               const Orientation<Dim>&) const {
    return separation.squaredNorm() < (r_i + r_j) * (r_i + r_j);
  }
  double surface_gap(const Vec<Dim>& separation, double r_i, const Orientation<Dim>&, double r_j,
                     const Orientation<Dim>&) const {
    return separation.norm() - (r_i + r_j);
  }
  Vec<Dim> axis(const Orientation<Dim>& o) const { return long_axis<Dim>(o); }
  double volume(double r) const { return particle_volume(ParticleShape{}, Dim, r); }
};

}  // namespace hardpack::shapes
