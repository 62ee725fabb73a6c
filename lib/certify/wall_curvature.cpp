#include "certify/wall_curvature.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hardpack {

void add_container_curvature(SparseLp& lp, int row, const BackbonePair& wall, int first_column, const Boundary& boundary,
                             int dimension, double bound) {
  int bounded = 0;
  for (int a = 0; a < dimension; ++a) bounded += boundary.container_bounds(a);
  if (!(1 / wall.curvature >= std::sqrt(static_cast<double>(bounded)) * bound))
    throw std::invalid_argument("particle " + std::to_string(wall.i) + " touches the container within " +
                                std::to_string(std::sqrt(static_cast<double>(bounded)) * bound) +
                                " of its centre: the container's linearised constraint needs a particle narrower than it");
  for (int a = 0; a < dimension; ++a) {
    if (!boundary.container_bounds(a)) continue;
    const int t = lp.add_column(0, 1, 0);
    const int above = lp.add_row(0, lp_infinity);  // t - y >= 0
    lp.add_entry(above, t, 1);
    lp.add_entry(above, first_column + a, -1);
    const int below = lp.add_row(0, lp_infinity);  // t + y >= 0
    lp.add_entry(below, t, 1);
    lp.add_entry(below, first_column + a, 1);
    lp.add_entry(row, t, -wall.curvature * bound / 2);
  }
}

double container_second_order_closing(const BackbonePair& wall, const std::array<double, 3>& dx_i,
                                      const Boundary& boundary, int dimension) {
  if (wall.curvature == 0) return 0;
  double squared = 0;
  for (int a = 0; a < dimension; ++a)
    if (boundary.container_bounds(a)) squared += dx_i[a] * dx_i[a];
  return wall.curvature * squared / 2;
}

}  // namespace hardpack
