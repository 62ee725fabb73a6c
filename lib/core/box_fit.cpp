#include "core/box_fit.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hardpack {

std::optional<BoxMisfit> find_box_misfit(const Packing& packing) {
  const auto largest = std::max_element(packing.radii.begin(), packing.radii.end());
  if (largest == packing.radii.end()) return std::nullopt;
  int shortest = -1;
  for (int a = 0; a < static_cast<int>(packing.box.size()); ++a)
    if (packing.boundary.periodic[a] && (shortest < 0 || packing.box[a] < packing.box[shortest])) shortest = a;
  if (shortest < 0) return std::nullopt;
  const double diameter = 2 * *largest;
  // Written so that NaN diameters and lengths fail too.
  if (diameter <= packing.box[shortest] * (1 + box_fit_round_off)) return std::nullopt;
  return BoxMisfit{.particle = static_cast<std::size_t>(largest - packing.radii.begin()),
                   .diameter = diameter,
                   .axis = shortest,
                   .length = packing.box[shortest]};
}

std::string describe_box_misfit(const BoxMisfit& misfit, const std::string& where) {
  std::ostringstream text;
  text.precision(6);
  text << "particle " << misfit.particle << (where.empty() ? "" : " (" + where + ")") << ", diameter "
       << misfit.diameter << ", is wider than the box along " << "xyz"[misfit.axis] << " (length " << misfit.length
       << "): it would overlap its own periodic image";
  return text.str();
}

std::optional<WallCrossing> find_wall_crossing(const Packing& packing, double tolerance) {
  if (packing.boundary.fully_periodic(packing.dimension)) return std::nullopt;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const WallContacts crossed =
        packing.boundary.wall_contacts(packing.box, packing.position(i), packing.radii[i], -tolerance);
    if (!crossed.empty()) return WallCrossing{i, crossed.front()};
  }
  return std::nullopt;
}

double deepest_wall_overlap(const Packing& packing) {
  double deepest = 0;
  if (packing.boundary.fully_periodic(packing.dimension)) return deepest;
  for (std::size_t i = 0; i < packing.size(); ++i)
    for (const WallContact& wall : packing.boundary.wall_contacts(packing.box, packing.position(i), packing.radii[i], 0))
      deepest = std::max(deepest, -wall.relative_gap);
  return deepest;
}

std::string describe_wall_crossing(const Packing& packing, const WallCrossing& crossing, const std::string& where) {
  std::ostringstream text;
  text.precision(6);
  text << "particle " << crossing.particle << (where.empty() ? "" : " (" + where + ")") << ", radius "
       << packing.radii[crossing.particle] << ", crosses the wall " << wall_name(crossing.wall.wall) << " (relative gap "
       << crossing.wall.relative_gap << ")";
  return text.str();
}

double largest_reachable_diameter(double initial_diameter, double initial_packing_fraction, int dimension) {
  return initial_diameter * std::pow(1 / initial_packing_fraction, 1.0 / dimension);
}

}  // namespace hardpack
