#pragma once
// Nematic order of the particles' long axes u (shapes/*.hpp axis: head and tail alike):
//   Q = < (d u u^T - I) / (d - 1) >,  S = the largest eigenvalue of Q, the director its eigenvector.
// S = 1 when every axis is parallel, ~ 1/sqrt(N) for N isotropic axes; in 2D, with u = (cos t, sin t),
// S = sqrt(<cos 2t>^2 + <sin 2t>^2). One compute(), array results (freud's pattern).
#include <vector>

#include "core/packing.hpp"

namespace hardpack {

class NematicOrder {
 public:
  // Every particle's long axis. Throws std::invalid_argument for spheres, which have no orientation,
  // and when the orientations do not match the shape.
  void compute(const Packing& packing);
  // Given axes, dimension (2 or 3) values each, of unit length.
  void compute(int dimension, const std::vector<double>& axes);

  double order() const { return order_; }                              // S; NaN for no axes
  const std::vector<double>& director() const { return director_; }    // unit; its largest component > 0
  const std::vector<double>& tensor() const { return tensor_; }        // Q, d x d, row-major
  const std::vector<double>& eigenvalues() const { return eigenvalues_; }  // of Q, ascending
  const std::vector<double>& axes() const { return axes_; }  // the long axes, dimension values per particle

 private:
  double order_ = 0;
  std::vector<double> director_, tensor_, eigenvalues_, axes_;
};

}  // namespace hardpack
