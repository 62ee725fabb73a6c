#pragma once
// A packing as plain arrays: what generators produce, analyses consume and files hold.
#include <cstddef>
#include <vector>

#include "core/boundary.hpp"
#include "core/particle_shape.hpp"

namespace hardpack {

struct Packing {
  int dimension = 3;
  std::vector<double> box;        // box lengths, one per dimension
  std::vector<double> positions;  // size() * dimension, particle-major, wrapped into [0, L) along periodic axes
  std::vector<double> radii;      // final radii, one per particle
  Boundary boundary;              // periodic in every direction unless set (core/boundary.hpp)
  ParticleShape shape;            // spheres unless set (core/particle_shape.hpp)
  std::vector<double> orientations;  // size() * orientation_width(shape, dimension), particle-major; empty for spheres

  std::size_t size() const { return radii.size(); }
  const double* position(std::size_t i) const { return positions.data() + i * dimension; }
  double box_volume() const;
  double packing_fraction() const;  // sum of particle_volume(shape) / boundary.container_volume(box)
  double mean_diameter() const;  // number mean of 2 r_i
};

// Multiplies every length (box, positions, radii, the container's radius) by scale, each rounded
// once: the unit conversion of `convert --scale` and of a generated packing's length unit
// (io/output_units.hpp). A position along a periodic axis that rounds up to its scaled box length
// is the same periodic point as 0 and becomes 0. Exact, and exactly undone by 1 / scale, when scale is a power of two; else each
// length is within 1/2 ulp of the exact product, and scale then 1 / scale returns it within 2 ulp.
void scale_lengths(Packing& packing, double scale);

}  // namespace hardpack
