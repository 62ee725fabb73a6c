#pragma once
// Calls f with the shape object of a ParticleShape, so that callers instantiate their templates once
// per shape at start-up and the shape's rules inline into their loops (HOOMD-blue HPMC's pattern).
// Throws std::invalid_argument (core's validate_shape message) for a shape that does not exist in Dim.
#include <stdexcept>

#include "core/particle_shape.hpp"
#include "shapes/dimer.hpp"
#include "shapes/ellipse.hpp"
#include "shapes/sphere.hpp"
#include "shapes/spherocylinder.hpp"

namespace hardpack::shapes {

template <int Dim, class F>
decltype(auto) with_shape(const ParticleShape& shape, F&& f) {
  validate_shape(shape, Dim);
  switch (shape.kind) {
    case ShapeKind::ellipse:
      if constexpr (Dim == 2) return f(Ellipse(shape.aspect));
      break;
    case ShapeKind::spherocylinder:
      if constexpr (Dim == 3) return f(Spherocylinder(shape.aspect));
      break;
    case ShapeKind::dimer: return f(Dimer<Dim>(shape.aspect));
    case ShapeKind::sphere: break;
  }
  return f(Sphere<Dim>{});
}

}  // namespace hardpack::shapes
