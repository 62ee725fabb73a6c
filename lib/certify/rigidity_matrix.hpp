#pragma once
// The rigidity matrix of a set of pairs: (R dx)_c = n_c . (dx_j - dx_i), the first-order change of
// pair c's length under displacements dx. Columns: d per member particle, in particle order, the
// pinned particle left out (its displacement is zero: that removes the d translations).
#include <cstdint>
#include <vector>

#include <Eigen/SparseCore>

#include "certify/backbone_pairs.hpp"

namespace hardpack {

struct RigidityMatrix {
  Eigen::SparseMatrix<double> matrix;  // pairs x columns
  std::vector<int> first_column;       // per particle: its first column, -1 if pinned or not a member
};

// Every pair's particles must be members; `pinned` must be one.
RigidityMatrix assemble_rigidity_matrix(int dimension, const std::vector<BackbonePair>& pairs,
                                        const std::vector<std::uint8_t>& member, std::uint32_t pinned);

}  // namespace hardpack
