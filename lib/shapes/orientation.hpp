#pragma once
// A particle's orientation, as core/particle_shape.hpp defines it: an angle (radians, the body x
// axis from the lab x axis) in 2D, a unit quaternion body -> lab in 3D; and the body long axis in
// the lab frame: the body x axis in 2D (ellipse, dimer), the body z axis in 3D (spherocylinder, dimer).
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <Eigen/Geometry>

#include "core/packing.hpp"
#include "core/vector.hpp"

namespace hardpack::shapes {

template <int Dim>
using Orientation = std::conditional_t<Dim == 2, double, Eigen::Quaterniond>;

template <int Dim>
Vec<Dim> long_axis(const Orientation<Dim>& orientation) {
  if constexpr (Dim == 2)
    return Vec<2>(std::cos(orientation), std::sin(orientation));
  else
    return orientation * Vec<3>::UnitZ();
}

// Particle i's orientation from Packing::orientations (w, x, y, z in 3D, normalised: a file's rounded
// digits leave it a few ulp off unit length); identity for spheres, which store none.
template <int Dim>
Orientation<Dim> orientation_of(const Packing& packing, std::size_t i) {
  const bool stored = !packing.orientations.empty();
  if constexpr (Dim == 2) {
    return stored ? packing.orientations[i] : 0.0;
  } else {
    if (!stored) return Eigen::Quaterniond::Identity();
    const double* q = packing.orientations.data() + 4 * i;
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  }
}

// Throws std::invalid_argument, naming the caller, unless the packing holds orientation_width values
// per particle (core/particle_shape.hpp).
inline void check_orientations(const Packing& packing, const char* caller) {
  const std::size_t width = static_cast<std::size_t>(orientation_width(packing.shape, packing.dimension));
  if (packing.orientations.size() != width * packing.size())
    throw std::invalid_argument(std::string(caller) + ": " + std::to_string(packing.orientations.size()) +
                                " orientation values for " + std::to_string(packing.size()) + " particles of shape \"" +
                                shape_kind_name(packing.shape.kind) + "\" (expected " + std::to_string(width) + " each)");
}

}  // namespace hardpack::shapes
