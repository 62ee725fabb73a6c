#pragma once
// The orientation and body axes of a shaped packing's particle as other programs' files give them
// (interop's writers): the unit quaternion body -> lab (2D: the rotation about z by the angle), and
// where a dimer's two spheres are.
#include <array>
#include <cstddef>

#include "core/packing.hpp"

namespace hardpack {

// (w, x, y, z); the identity for spheres.
std::array<double, 4> orientation_quaternion(const Packing& packing, std::size_t i);

// The centres of a dimer's two spheres, at -/+ aspect r along its body axis (x in 2D, z in 3D),
// wrapped into the box along periodic axes.
std::array<std::array<double, 3>, 2> dimer_sphere_centres(const Packing& packing, std::size_t i);

}  // namespace hardpack
