#include "core/packing.hpp"

namespace hardpack {

double Packing::box_volume() const {
  double v = 1.0;
  for (double l : box) v *= l;
  return v;
}

double Packing::packing_fraction() const {
  double occupied = 0.0;
  for (double r : radii) occupied += particle_volume(shape, dimension, r);
  return occupied / boundary.container_volume(box);
}

double Packing::mean_diameter() const {
  double sum = 0.0;
  for (double r : radii) sum += 2 * r;
  return sum / static_cast<double>(radii.size());
}

void scale_lengths(Packing& packing, double scale) {
  for (double& length : packing.box) length *= scale;
  for (std::size_t k = 0; k < packing.positions.size(); ++k) {
    double& coordinate = packing.positions[k];
    coordinate *= scale;
    const std::size_t axis = k % packing.dimension;
    if (packing.boundary.periodic[axis] && coordinate == packing.box[axis]) coordinate = 0;
  }
  for (double& radius : packing.radii) radius *= scale;
  if (packing.boundary.container) packing.boundary.container->radius *= scale;
}

}  // namespace hardpack
