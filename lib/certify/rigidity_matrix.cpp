#include "certify/rigidity_matrix.hpp"

#include <cmath>
#include <stdexcept>

namespace hardpack {
namespace {

double dot(const std::array<double, 3>& a, const std::array<double, 3>& b, int d) {
  double s = 0;
  for (int k = 0; k < d; ++k) s += a[k] * b[k];
  return s;
}

// An orthonormal basis of the complement of the held directions: Gram-Schmidt on the held ones, then
// on the axes, each time the axis with the largest part outside the span so far.
std::vector<std::array<double, 3>> free_directions(const std::vector<std::array<double, 3>>& held, int d) {
  std::vector<std::array<double, 3>> span;
  const auto remainder = [&](std::array<double, 3> v) {
    for (const auto& u : span) {
      const double along = dot(u, v, d);
      for (int k = 0; k < d; ++k) v[k] -= along * u[k];
    }
    return v;
  };
  const auto add = [&](const std::array<double, 3>& v) {
    std::array<double, 3> r = remainder(v);
    const double length = std::sqrt(dot(r, r, d));
    if (!(length > 1e-8)) return false;
    for (int k = 0; k < d; ++k) r[k] /= length;
    span.push_back(r);
    return true;
  };
  for (const auto& v : held) add(v);
  const std::size_t held_rank = span.size();
  while (span.size() < static_cast<std::size_t>(d)) {
    std::array<double, 3> best{}, axis{};
    double best_length = -1;
    for (int a = 0; a < d; ++a) {
      axis = {0, 0, 0};
      axis[a] = 1;
      const std::array<double, 3> r = remainder(axis);
      if (dot(r, r, d) > best_length) best_length = dot(r, r, d), best = axis;
    }
    if (!add(best)) break;
  }
  return {span.begin() + static_cast<std::ptrdiff_t>(held_rank), span.end()};
}

}  // namespace

std::array<double, 3> RigidityMatrix::displacement(const Eigen::VectorXd& z, std::uint32_t i, int dimension) const {
  std::array<double, 3> dx{0, 0, 0};
  if (first_column[i] < 0) return dx;
  for (int k = 0; k < column_count[i]; ++k)
    for (int a = 0; a < dimension; ++a) {
      const double component = basis[i].empty() ? (a == k ? 1.0 : 0.0) : basis[i][k][a];
      dx[a] += z[first_column[i] + k] * component;
    }
  return dx;
}

RigidityMatrix assemble_rigidity_matrix(int dimension, const std::vector<BackbonePair>& pairs,
                                        const std::vector<std::uint8_t>& member, const RigidMotionGauge& gauge) {
  std::vector<std::vector<std::array<double, 3>>> held(member.size());
  for (const FixedComponent& fixed : gauge.fixed) {
    if (fixed.particle >= member.size() || !member[fixed.particle])
      throw std::invalid_argument("rigidity matrix: the gauge's particles must be members");
    held[fixed.particle].push_back(fixed.direction);
  }
  RigidityMatrix r;
  r.first_column.assign(member.size(), -1);
  r.column_count.assign(member.size(), 0);
  r.basis.resize(member.size());
  int columns = 0;
  for (std::uint32_t i = 0; i < member.size(); ++i) {
    if (!member[i]) continue;
    if (!held[i].empty()) r.basis[i] = free_directions(held[i], dimension);
    r.column_count[i] = held[i].empty() ? dimension : static_cast<int>(r.basis[i].size());
    if (r.column_count[i] == 0) continue;
    r.first_column[i] = columns;
    columns += r.column_count[i];
  }
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(pairs.size() * 2 * static_cast<std::size_t>(dimension));
  // The entries of particle i's columns in a row with normal n and sign +-1.
  const auto add_block = [&](int row, std::uint32_t i, const std::array<double, 3>& normal, double sign) {
    if (r.first_column[i] < 0) return;
    for (int k = 0; k < r.column_count[i]; ++k)
      entries.emplace_back(row, r.first_column[i] + k,
                           sign * (r.basis[i].empty() ? normal[k] : dot(normal, r.basis[i][k], dimension)));
  };
  for (std::size_t c = 0; c < pairs.size(); ++c) {
    const BackbonePair& pair = pairs[c];
    if (!member[pair.i] || (!pair.is_wall() && !member[pair.j]))
      throw std::invalid_argument("rigidity matrix: a pair's particles must be members");
    const int row = static_cast<int>(c);
    add_block(row, pair.i, pair.normal, -1);
    if (!pair.is_wall()) add_block(row, pair.j, pair.normal, 1);
  }
  r.matrix.resize(static_cast<Eigen::Index>(pairs.size()), columns);
  r.matrix.setFromTriplets(entries.begin(), entries.end());
  return r;
}

}  // namespace hardpack
