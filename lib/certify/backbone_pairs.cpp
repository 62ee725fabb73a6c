#include "certify/backbone_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace hardpack {

namespace {

// The member pairs that `search` visits, sorted.
template <class Search>
std::vector<BackbonePair> member_pairs(const Packing& packing, const std::vector<std::uint8_t>& member, Search search) {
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
  std::sort(pairs.begin(), pairs.end(), [](const BackbonePair& a, const BackbonePair& b) {
    return std::tie(a.i, a.j, a.surface_gap) < std::tie(b.i, b.j, b.surface_gap);
  });
  return pairs;
}

}  // namespace

std::vector<BackbonePair> backbone_pairs(const Packing& packing, const std::vector<std::uint8_t>& member,
                                         double max_relative_gap) {
  return member_pairs(packing, member,
                      [&](const PairVisitor& visit) { for_each_pair_below_gap(packing, max_relative_gap, visit); });
}

std::vector<BackbonePair> backbone_pairs(const Packing& packing, const std::vector<std::uint8_t>& member,
                                         const SurfaceGapBound& bound) {
  return member_pairs(packing, member,
                      [&](const PairVisitor& visit) { for_each_pair_below_surface_gap(packing, bound, visit); });
}

}  // namespace hardpack
