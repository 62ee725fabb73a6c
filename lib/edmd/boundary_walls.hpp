#pragma once
// The one dispatch from a Boundary (core/boundary.hpp) to the engine's wall policies (walls.hpp):
// with_boundary_walls<Dim>(boundary, box, run) returns run(walls...) called with exactly the walls
// the boundary declares, in this order:
//   the container: SphereWall<Dim>, or CylinderWall<axis> (3D), centred on the box centre;
//   PlanarWalls<Dim, Axes> with Axes the axes that have planar walls (Boundary::has_planar_walls),
//   absent when there are none.
// A fully periodic boundary calls run() with no wall at all, so its engine is the periodic one,
// unchanged. Every run that builds an engine from a scene's boundary (LS, NVE, deposition) calls it.
#include <utility>

#include "core/boundary.hpp"
#include "core/vector.hpp"
#include "edmd/effects.hpp"
#include "edmd/walls.hpp"

namespace hardpack {

namespace detail {

// run(prefix..., PlanarWalls<Dim, mask>(box)) with the mask known at compile time; run(prefix...) for 0.
template <int Dim, unsigned Mask = 0, class Run, class... Prefix>
decltype(auto) with_planar_walls(unsigned mask, const Vec<Dim>& box, Run&& run, const Prefix&... prefix) {
  if constexpr (Mask < every_axis(Dim)) {
    if (mask != Mask) return with_planar_walls<Dim, Mask + 1>(mask, box, std::forward<Run>(run), prefix...);
  }
  if constexpr (Mask == 0) return run(prefix...);
  else return run(prefix..., PlanarWalls<Dim, Mask>(box));
}

// A cylinder along Axis, periodic along it (an infinite tube) or closed by the planes across it (a can).
template <int Axis, class Run>
decltype(auto) with_cylinder(const Boundary& boundary, const Vec<3>& box, Run&& run) {
  const CylinderWall<Axis> cylinder(box / 2, boundary.container->radius, box[Axis]);
  if (boundary.has_planar_walls(Axis)) return run(cylinder, PlanarWalls<3, 1u << Axis>(box));
  return run(cylinder);
}

}  // namespace detail

template <int Dim, class Run>
decltype(auto) with_boundary_walls(const Boundary& boundary, const Vec<Dim>& box, Run&& run) {
  if (const auto& container = boundary.container) {
    // A container bounds the axes across it: only a cylinder's own axis can have planar walls.
    if (container->shape == Container::Shape::sphere) return run(SphereWall<Dim>(box / 2, container->radius));
    if constexpr (Dim == 3) {
      if (container->axis == 0) return detail::with_cylinder<0>(boundary, box, std::forward<Run>(run));
      if (container->axis == 1) return detail::with_cylinder<1>(boundary, box, std::forward<Run>(run));
      return detail::with_cylinder<2>(boundary, box, std::forward<Run>(run));
    }
  }
  unsigned planar = 0;
  for (int a = 0; a < Dim; ++a)
    if (boundary.has_planar_walls(a)) planar |= 1u << a;
  return detail::with_planar_walls<Dim>(planar, box, std::forward<Run>(run));
}

}  // namespace hardpack
