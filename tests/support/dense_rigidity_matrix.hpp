#pragma once
// The rigidity matrix written out densely for the certificate tests' references (dense eigenvalue
// and singular-value decompositions): (R dx)_c = n_c . (dx_j - dx_i), every particle's d columns
// kept, in particle order.
#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "certify/backbone_pairs.hpp"

namespace hardpack::testing {

inline Eigen::MatrixXd dense_rigidity_matrix(const std::vector<BackbonePair>& pairs, std::size_t particles, int d) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(pairs.size()), static_cast<Eigen::Index>(particles) * d);
  for (std::size_t c = 0; c < pairs.size(); ++c)
    for (int a = 0; a < d; ++a) {
      r(static_cast<Eigen::Index>(c), pairs[c].i * d + a) -= pairs[c].normal[a];
      r(static_cast<Eigen::Index>(c), pairs[c].j * d + a) += pairs[c].normal[a];
    }
  return r;
}

}  // namespace hardpack::testing
