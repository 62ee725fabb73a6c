#pragma once
// The rigidity matrix of a set of pairs: (R dx)_c = n_c . (dx_j - dx_i), the first-order change of
// pair c's length under displacements dx; a wall's row (j = wall_partner) has particle i's block
// only, -n_c . dx_i (the wall is fixed). Columns: per member particle, in particle order, the
// components of its displacement that the gauge (certify/rigid_motion_gauge.hpp) leaves free: all d
// axes of a particle the gauge does not name, none of a pinned particle, and otherwise an
// orthonormal basis of the complement of the held directions.
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/SparseCore>

#include "certify/backbone_pairs.hpp"
#include "certify/rigid_motion_gauge.hpp"

namespace hardpack {

struct RigidityMatrix {
  Eigen::SparseMatrix<double> matrix;  // pairs x columns
  std::vector<int> first_column;       // per particle: its first column, -1 if it has none or is not a member
  std::vector<int> column_count;       // per particle: its columns (d unless the gauge holds some, 0 off the members)
  // Per particle the gauge names: the displacement direction of each of its columns (else the axes).
  std::vector<std::vector<std::array<double, 3>>> basis;
  // Particle i's displacement (d values) from a vector z over the columns.
  std::array<double, 3> displacement(const Eigen::VectorXd& z, std::uint32_t i, int dimension) const;
};

// Every pair's particles must be members, and so must every particle the gauge names.
RigidityMatrix assemble_rigidity_matrix(int dimension, const std::vector<BackbonePair>& pairs,
                                        const std::vector<std::uint8_t>& member, const RigidMotionGauge& gauge);

}  // namespace hardpack
