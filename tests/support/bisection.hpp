#pragma once
// Bisection in long double, the tests' independent root finder: 200 halvings of [low, high], where
// on_low_side(t) holds at low and not at high; returns the end of the final bracket past the crossing.
namespace hardpack::testing {

template <class LowSide>
long double bisect(const LowSide& on_low_side, long double low, long double high) {
  for (int k = 0; k < 200; ++k) {
    const long double middle = 0.5L * (low + high);
    (on_low_side(middle) ? low : high) = middle;
  }
  return high;
}

}  // namespace hardpack::testing
