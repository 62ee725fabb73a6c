#pragma once
// The pairs the certificate's linear programs constrain: every pair image between two particles of a
// set (the backbone), closer than a surface-gap bound, with its unit normal. Shared by the force
// balance (pairs in contact) and the collective-jamming test (pairs that a bounded motion could close).
#include <array>
#include <cstdint>
#include <vector>

#include "analysis/pair_search.hpp"
#include "core/packing.hpp"

namespace hardpack {

struct BackbonePair {
  std::uint32_t i, j;            // particle indices, i < j
  std::array<double, 3> normal;  // unit vector from i to the image of j (first `dimension` entries)
  double surface_gap;            // |x_j - x_i| - (r_i + r_j), absolute length (< 0 on overlap)
  double relative_gap;           // surface_gap / (r_i + r_j)
};

// Pairs with relative gap below max_relative_gap whose two particles both have member[i] != 0,
// sorted by (i, j, surface_gap). A particle near its own image (a box narrower than a few diameters)
// is left out: its displacement moves the image alike, so that pair neither closes nor carries a net
// force.
std::vector<BackbonePair> backbone_pairs(const Packing& packing, const std::vector<std::uint8_t>& member,
                                         double max_relative_gap);
// The same with surface gap below a bound (analysis/pair_search.hpp): the pairs that a motion could
// close, whose gaps are bounded in length rather than relative to the pair's contact distance.
std::vector<BackbonePair> backbone_pairs(const Packing& packing, const std::vector<std::uint8_t>& member,
                                         const SurfaceGapBound& bound);

}  // namespace hardpack
