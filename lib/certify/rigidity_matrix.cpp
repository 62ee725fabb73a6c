#include "certify/rigidity_matrix.hpp"

#include <stdexcept>

namespace hardpack {

RigidityMatrix assemble_rigidity_matrix(int dimension, const std::vector<BackbonePair>& pairs,
                                        const std::vector<std::uint8_t>& member, std::uint32_t pinned) {
  if (pinned >= member.size() || !member[pinned])
    throw std::invalid_argument("rigidity matrix: the pinned particle must be a member");
  RigidityMatrix r;
  r.first_column.assign(member.size(), -1);
  int columns = 0;
  for (std::uint32_t i = 0; i < member.size(); ++i)
    if (member[i] && i != pinned) {
      r.first_column[i] = columns;
      columns += dimension;
    }
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(pairs.size() * 2 * static_cast<std::size_t>(dimension));
  for (std::size_t c = 0; c < pairs.size(); ++c) {
    const BackbonePair& pair = pairs[c];
    if (!member[pair.i] || !member[pair.j])
      throw std::invalid_argument("rigidity matrix: a pair's particles must be members");
    const int row = static_cast<int>(c);
    for (int a = 0; a < dimension; ++a) {
      if (r.first_column[pair.i] >= 0) entries.emplace_back(row, r.first_column[pair.i] + a, -pair.normal[a]);
      if (r.first_column[pair.j] >= 0) entries.emplace_back(row, r.first_column[pair.j] + a, pair.normal[a]);
    }
  }
  r.matrix.resize(static_cast<Eigen::Index>(pairs.size()), columns);
  r.matrix.setFromTriplets(entries.begin(), entries.end());
  return r;
}

}  // namespace hardpack
