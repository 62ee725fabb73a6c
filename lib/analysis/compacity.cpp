#include "analysis/compacity.hpp"

#include <cmath>
#include <numbers>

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

}  // namespace hardpack
