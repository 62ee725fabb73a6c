#pragma once
// The pairs the certificate's linear programs constrain: every pair image between two particles of a
// set (the backbone), closer than a surface-gap bound, with its unit normal, and every wall of the
// packing's boundary (core/boundary.hpp) that a member is as close to. Shared by the force balance
// (pairs in contact), the collective-jamming test and the jamming finish (pairs that a bounded motion
// could close).
//
// A wall is a fixed body: its row is a pair (i, wall_partner) whose normal points from the particle
// to the wall (minus the wall's inward normal), with surface gap clearance - r and relative gap
// clearance / r - 1, so that every rule written for a pair holds for it with dx_j = 0: (R dx)_c =
// n . (0 - dx_i) is the first-order change of its gap, and a force f >= 0 on it pushes i along -n.
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "analysis/pair_search.hpp"
#include "core/packing.hpp"

namespace hardpack {

// The j of a wall's row: no particle.
inline constexpr std::uint32_t wall_partner = std::numeric_limits<std::uint32_t>::max();

struct BackbonePair {
  std::uint32_t i, j;            // particle indices, i < j; j = wall_partner for a wall
  std::array<double, 3> normal;  // unit vector from i to the image of j, or to the wall (first `dimension` entries)
  double surface_gap;            // |x_j - x_i| - (r_i + r_j), or clearance - r_i: absolute length (< 0 on overlap)
  double relative_gap;           // surface_gap / (r_i + r_j), or surface_gap / r_i
  int wall = -1;                 // the wall's id (core/boundary.hpp) for a wall, else -1
  // The container's curvature at a container contact: 1 / rho, rho the particle centre's distance
  // from the cylinder's axis or the sphere's centre; 0 for pairs and planes. A concave wall lies
  // inside its tangent plane, so the linearised gap must be made conservative by it
  // (certify/wall_curvature.hpp).
  double curvature = 0;
  bool is_wall() const { return j == wall_partner; }
  // r_i + r_j, or r_i for a wall: the length that the relative gap and a radius growth eps scale.
  double contact_distance(const std::vector<double>& radii) const { return radii[i] + (is_wall() ? 0.0 : radii[j]); }
};

// Pairs with relative gap below max_relative_gap whose two particles both have member[i] != 0, and
// walls with relative gap below it of members, sorted by (i, j, surface_gap), a particle's walls after
// its pairs. A particle near its own image (a box narrower than a few diameters)
// is left out: its displacement moves the image alike, so that pair neither closes nor carries a net
// force. A periodic box has no walls: its pairs are those of the pair search alone.
std::vector<BackbonePair> backbone_pairs(const Packing& packing, const std::vector<std::uint8_t>& member,
                                         double max_relative_gap);
// The same with surface gap below a bound (analysis/pair_search.hpp): the pairs that a motion could
// close, whose gaps are bounded in length rather than relative to the pair's contact distance; a wall
// enters when clearance - r_i < absolute + relative r_i.
std::vector<BackbonePair> backbone_pairs(const Packing& packing, const std::vector<std::uint8_t>& member,
                                         const SurfaceGapBound& bound);

}  // namespace hardpack
