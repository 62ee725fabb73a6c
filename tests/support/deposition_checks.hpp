#pragma once
// Independent checks of deposits in walled boxes, with their own arithmetic (nothing from lib/ but the
// Packing struct): pair gaps through the nearest image along the periodic axes only, penetration of
// the planar walls, support from below, and the balance of every weight by given contact forces.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/packing.hpp"

namespace hardpack::testing {

// Separation x_j - x_i along axis a, folded to the nearest image only along periodic axes.
inline double walled_separation(const Packing& p, std::size_t i, std::size_t j, int a) {
  double d = p.position(j)[a] - p.position(i)[a];
  if (p.boundary.periodic[a]) d -= p.box[a] * std::round(d / p.box[a]);
  return d;
}

inline double walled_relative_gap(const Packing& p, std::size_t i, std::size_t j) {
  double squared = 0;
  for (int a = 0; a < p.dimension; ++a) squared += std::pow(walled_separation(p, i, j, a), 2);
  return std::sqrt(squared) / (p.radii[i] + p.radii[j]) - 1;
}

// Smallest relative gap over all pairs.
inline double smallest_pair_gap(const Packing& p) {
  double smallest = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) smallest = std::min(smallest, walled_relative_gap(p, i, j));
  return smallest;
}

// Largest penetration of a planar wall, relative to the radius (positive: through it).
inline double deepest_wall_penetration(const Packing& p) {
  double deepest = -1e300;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int a = 0; a < p.dimension; ++a) {
      if (p.boundary.periodic[a]) continue;
      const double x = p.position(i)[a], r = p.radii[i];
      deepest = std::max({deepest, (r - x) / r, (x + r - p.box[a]) / r});
    }
  return deepest;
}

// Whether particle i touches (relative gap below tolerance) the floor or a particle whose centre is lower.
inline bool supported_from_below(const Packing& p, std::size_t i, double tolerance) {
  const int down = p.dimension - 1;
  if (p.position(i)[down] / p.radii[i] - 1 < tolerance) return true;
  for (std::size_t j = 0; j < p.size(); ++j)
    if (j != i && p.position(j)[down] < p.position(i)[down] && walled_relative_gap(p, i, j) < tolerance) return true;
  return false;
}

// Forces on particle i: pairs (i, j, f) push i away from j, a planar wall (id 2a: x_a = 0, 2a + 1:
// x_a = L_a) pushes it into the box, and its weight m_i g pulls along minus the last axis. Returns the
// net force of each particle, dimension components.
struct PairForce {
  std::size_t i, j;
  double force;
};
struct WallForce {
  std::size_t i;
  int wall;
  double force;
};
inline std::vector<std::array<double, 3>> net_forces(const Packing& p, const std::vector<PairForce>& pairs,
                                                     const std::vector<WallForce>& walls, const std::vector<double>& weights) {
  std::vector<std::array<double, 3>> net(p.size(), {0, 0, 0});
  for (const PairForce& c : pairs) {
    std::array<double, 3> s{0, 0, 0};
    double length = 0;
    for (int a = 0; a < p.dimension; ++a) length += std::pow(s[a] = walled_separation(p, c.i, c.j, a), 2);
    length = std::sqrt(length);
    for (int a = 0; a < p.dimension; ++a) {
      net[c.i][a] -= c.force * s[a] / length;
      net[c.j][a] += c.force * s[a] / length;
    }
  }
  for (const WallForce& w : walls) net[w.i][w.wall / 2] += w.wall % 2 == 0 ? w.force : -w.force;
  for (std::size_t i = 0; i < p.size(); ++i) net[i][p.dimension - 1] -= weights[i];
  return net;
}

}  // namespace hardpack::testing
