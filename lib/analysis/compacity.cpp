#include "analysis/compacity.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hardpack {

double shielded_solid_angle(double x) {
  const double sine = 1 / (x + 1);
  // 1 - cos alpha = sin^2 alpha / (1 + cos alpha), without the cancellation for large x.
  return 2 * std::numbers::pi * sine * sine / (1 + std::sqrt(1 - sine * sine));
}

ShieldingConstants shielding_constants() {
  const double a_2 = 0.5 * (1 - std::sqrt(3.0) / 2), b_2 = std::sqrt(3.0) / (24 * a_2);
  return {a_2, b_2, b_2 * (b_2 - 5.0 / 6)};
}

double compacity(double coordination, const std::vector<double>& radii) {
  if (radii.empty()) throw std::invalid_argument("compacity: needs at least one radius");
  double mean = 0, square = 0;
  for (double r : radii) mean += r / radii.size(), square += r * r / radii.size();
  const ShieldingConstants k = shielding_constants();
  return k.a_2 * coordination / (1 - k.c_2 + k.c_2 * square / (mean * mean));
}

double predicted_coordination(double compacity, double x) {
  return 4 * std::numbers::pi * compacity / shielded_solid_angle(x);
}

double particle_compacity(int contacts, double x) { return contacts * shielded_solid_angle(x) / (4 * std::numbers::pi); }

}  // namespace hardpack
