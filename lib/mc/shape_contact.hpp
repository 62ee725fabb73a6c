#pragma once
// The MC growth engine's pair rule for a non-spherical shape of lib/shapes (mc/growth_engine.hpp's
// Contact): the level of a pair is the scale s' at which it next touches as the scale grows from the
// current s, s' = s Shape::contact_scale(r, s rho_i, o_i, s rho_j, o_j) (the factor by which both
// particles, scaled about their centres, touch, taken from the current radii: dimers of aspect > 1 can
// touch, overlap and come apart again as they grow, so only the current radii say which touching is
// next; for the other shapes s' does not depend on s). So the engine's s = min over pairs of s', and a
// pair overlaps when its level is below s. Pairs whose bounding spheres are apart at the scale asked
// about are settled without the shape test: s' >= |r| / (b_i + b_j) with b the bounding radii.
#include "core/vector.hpp"
#include "mc/growth_margins.hpp"
#include "shapes/orientation.hpp"

namespace hardpack::mc {

template <int Dim, class Shape>
struct ShapeContact {
  using Orientation = shapes::Orientation<Dim>;
  static constexpr bool oriented = true;

  Shape shape;

  double bounding_radius(double rho) const { return shape.bounding_radius(rho); }
  double volume(double rho) const { return shape.volume(rho); }
  double scale_of_level(double level) const { return level; }
  double level_of_scale(double scale) const { return scale; }

  // Whether c >= level certainly, from the bounding spheres alone (the round-off margin as for spheres).
  bool at_least(const Vec<Dim>& separation, double rho_i, double rho_j, double level) const {
    const double bounding = bounding_radius(rho_i) + bounding_radius(rho_j);
    return separation.squaredNorm() >= level * level * kRoundOffMargin * (bounding * bounding);
  }
  double level(const Vec<Dim>& separation, double rho_i, const Orientation& o_i, double rho_j, const Orientation& o_j,
               double scale) const {
    return scale * shape.contact_scale(separation, scale * rho_i, o_i, scale * rho_j, o_j);
  }
};

}  // namespace hardpack::mc
