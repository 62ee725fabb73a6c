#include "interop/particle_orientation.hpp"

#include <cmath>

#include "core/geometry.hpp"

namespace hardpack {

std::array<double, 4> orientation_quaternion(const Packing& packing, std::size_t i) {
  if (packing.shape.is_sphere()) return {1, 0, 0, 0};
  if (packing.dimension == 2) {
    const double half = packing.orientations[i] / 2;
    return {std::cos(half), 0, 0, std::sin(half)};
  }
  const double* q = packing.orientations.data() + 4 * i;
  return {q[0], q[1], q[2], q[3]};
}

std::array<std::array<double, 3>, 2> dimer_sphere_centres(const Packing& packing, std::size_t i) {
  const auto [w, x, y, z] = orientation_quaternion(packing, i);
  // The body axis in the lab frame: x (2D) or z (3D) rotated by the quaternion.
  const std::array<double, 3> axis = packing.dimension == 2
                                         ? std::array<double, 3>{1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 0}
                                         : std::array<double, 3>{2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
  const double offset = packing.shape.aspect * packing.radii[i];
  std::array<std::array<double, 3>, 2> centres{};
  for (int end = 0; end < 2; ++end)
    for (int k = 0; k < packing.dimension; ++k) {
      const double c = packing.position(i)[k] + (end ? offset : -offset) * axis[k];
      centres[end][k] = packing.boundary.periodic[k] ? wrap_into_box(c, packing.box[k]) : c;
    }
  return centres;
}

}  // namespace hardpack
