#include "certify/backbone_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace hardpack {

namespace {

// The member pairs that `search` visits, sorted.
// The walls of each member with relative gap below max_wall_gap(r_i).
template <class WallGap>
void add_walls(const Packing& packing, const std::vector<std::uint8_t>& member, WallGap max_wall_gap,
               std::vector<BackbonePair>& pairs) {
  const int d = packing.dimension;
  const Boundary& boundary = packing.boundary;
  for (std::uint32_t i = 0; i < packing.size(); ++i) {
    if (!member[i]) continue;
    const double r = packing.radii[i];
    const double* x = packing.position(i);
    for (const WallContact& wall : boundary.wall_contacts(packing.box, x, r, max_wall_gap(r))) {
      BackbonePair pair{i, wall_partner, {0, 0, 0}, wall.relative_gap * r, wall.relative_gap, wall.wall, 0};
      for (int a = 0; a < d; ++a) pair.normal[a] = -wall.normal[a];
      if (wall.wall == container_wall) pair.curvature = 1 / (boundary.container->radius - (1 + wall.relative_gap) * r);
      pairs.push_back(pair);
    }
  }
}

// The member pairs that `search` visits and the members' walls below max_wall_gap, sorted.
template <class Search, class WallGap>
std::vector<BackbonePair> member_pairs(const Packing& packing, const std::vector<std::uint8_t>& member, Search search,
                                       WallGap max_wall_gap) {
  std::vector<BackbonePair> pairs;
  const int d = packing.dimension;
  search([&](std::uint32_t i, std::uint32_t j, const double* s) {
    if (i == j || !member[i] || !member[j]) return;
    double length = 0;
    for (int a = 0; a < d; ++a) length += s[a] * s[a];
    length = std::sqrt(length);
    BackbonePair pair{i, j, {0, 0, 0}, 0, 0};
    for (int a = 0; a < d; ++a) pair.normal[a] = s[a] / length;
    const double contact = packing.radii[i] + packing.radii[j];
    pair.surface_gap = length - contact;
    pair.relative_gap = pair.surface_gap / contact;
    pairs.push_back(pair);
  });
  if (!packing.boundary.fully_periodic(d)) add_walls(packing, member, max_wall_gap, pairs);
  std::sort(pairs.begin(), pairs.end(), [](const BackbonePair& a, const BackbonePair& b) {
    return std::tie(a.i, a.j, a.surface_gap) < std::tie(b.i, b.j, b.surface_gap);
  });
  return pairs;
}

}  // namespace

std::vector<BackbonePair> backbone_pairs(const Packing& packing, const std::vector<std::uint8_t>& member,
                                         double max_relative_gap) {
  return member_pairs(packing, member,
                      [&](const PairVisitor& visit) { for_each_pair_below_gap(packing, max_relative_gap, visit); },
                      [&](double) { return max_relative_gap; });
}

std::vector<BackbonePair> backbone_pairs(const Packing& packing, const std::vector<std::uint8_t>& member,
                                         const SurfaceGapBound& bound) {
  return member_pairs(packing, member,
                      [&](const PairVisitor& visit) { for_each_pair_below_surface_gap(packing, bound, visit); },
                      [&](double r) { return bound.absolute / r + bound.relative; });
}

}  // namespace hardpack
