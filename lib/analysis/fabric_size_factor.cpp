#include "analysis/fabric_size_factor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/compacity.hpp"

namespace hardpack {
namespace {

// Radii in units of their mean; empty when they are all equal (g_3 = 1 exactly, where the sums would
// leave round-off).
std::vector<double> relative_radii(const std::vector<double>& radii) {
  if (radii.empty()) throw std::invalid_argument("g_3: needs at least one radius");
  const auto [smallest, largest] = std::minmax_element(radii.begin(), radii.end());
  if (*smallest == *largest) return {};
  double mean = 0;
  for (double r : radii) mean += r / radii.size();
  std::vector<double> x;
  for (double r : radii) x.push_back(r / mean);
  return x;
}

}  // namespace

double g3_definition(const std::vector<double>& radii) {
  const std::vector<double> x = relative_radii(radii);
  if (x.empty()) return 1.0;
  double weighted = 0, weights = 0, cubes = 0;
  for (double xp : x) {
    const double weight = 1 / shielded_solid_angle(xp);
    weighted += xp * xp * xp * weight;
    weights += weight;
    cubes += xp * xp * xp;
  }
  return weighted * x.size() / (cubes * weights);
}

double g3_moments(const std::vector<double>& radii) {
  const std::vector<double> x = relative_radii(radii);
  if (x.empty()) return 1.0;
  double a_2 = 0, a_3 = 0, a_4 = 0, a_5 = 0;
  for (double xp : x) {
    const double square = xp * xp;
    a_2 += square / x.size();
    a_3 += square * xp / x.size();
    a_4 += square * square / x.size();
    a_5 += square * square * xp / x.size();
  }
  const ShieldingConstants k = shielding_constants();
  return (1 - k.b_2 + k.c_2 + (k.b_2 - 2 * k.c_2) * a_4 / a_3 + k.c_2 * a_5 / a_3) / (1 + k.c_2 * (a_2 - 1));
}

}  // namespace hardpack
