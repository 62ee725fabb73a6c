#include "soft/shrunk_to_contact.hpp"

#include <algorithm>

#include "analysis/pair_search.hpp"

namespace hardpack::soft {

Packing shrunk_to_contact(const Packing& packing) {
  double deepest = 0;
  for_each_pair_below_gap(packing, 0.0, [&](std::uint32_t i, std::uint32_t j, const double* s) {
    deepest = std::min(deepest, relative_gap(packing, i, j, s));
  });
  Packing hard = packing;
  if (deepest < 0)
    for (double& r : hard.radii) r *= (1 + deepest) * (1 - 1e-15);
  return hard;
}

}  // namespace hardpack::soft
