#include "core/box_fit.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hardpack {

std::optional<BoxMisfit> find_box_misfit(const Packing& packing) {
  const auto largest = std::max_element(packing.radii.begin(), packing.radii.end());
  const auto shortest = std::min_element(packing.box.begin(), packing.box.end());
  if (largest == packing.radii.end() || shortest == packing.box.end()) return std::nullopt;
  const double diameter = 2 * *largest;
  // Written so that NaN diameters and lengths fail too.
  if (diameter <= *shortest * (1 + box_fit_round_off)) return std::nullopt;
  return BoxMisfit{.particle = static_cast<std::size_t>(largest - packing.radii.begin()),
                   .diameter = diameter,
                   .axis = static_cast<int>(shortest - packing.box.begin()),
                   .length = *shortest};
}

std::string describe_box_misfit(const BoxMisfit& misfit, const std::string& where) {
  std::ostringstream text;
  text.precision(6);
  text << "particle " << misfit.particle << (where.empty() ? "" : " (" + where + ")") << ", diameter "
       << misfit.diameter << ", is wider than the box along " << "xyz"[misfit.axis] << " (length " << misfit.length
       << "): it would overlap its own periodic image";
  return text.str();
}

double largest_reachable_diameter(double initial_diameter, double initial_packing_fraction, int dimension) {
  return initial_diameter * std::pow(1 / initial_packing_fraction, 1.0 / dimension);
}

}  // namespace hardpack
